#include "bench/disturbance_study_report.h"

#include <fmt/format.h>

#include "bench/html.h"

namespace navbench::bench {
namespace {

using Json = nlohmann::ordered_json;

std::string num(const Json& j, const char* key, int decimals) {
  if (!j.contains(key) || !j.at(key).is_number()) return "-";
  return fmt::format("{:.{}f}", j.at(key).get<double>(), decimals);
}

// A detector's own gate (threshold 1); null where the sweep has none.
const Json* at_own_gate(const Json& detector) {
  for (const auto& t : detector.at("thresholds"))
    if (t.at("threshold").get<double>() == 1.0) return &t;
  return nullptr;
}

std::vector<std::string> detector_row(const std::string& name, const std::string& which, const Json* t) {
  if (!t) return {name, which, "-", "-", "-", "-", "-", "-", "-"};
  const auto& w = t->at("worst_board");
  return {name, which, fmt::format("{:g}", t->at("threshold").get<double>()), num(w, "precision", 2), num(w, "recall", 2),
          num(w, "f1", 2), num(w, "event_detection_rate", 2), num(w, "latency_s", 2), num(w, "false_alarms_per_min_max", 2)};
}

StudyTable detector_table(const Json& study) {
  const double limit = study.at("winner").at("false_alarms_per_min_limit").get<double>();
  StudyTable t{fmt::format("Detectors (worst of the boards; F1 and recall over events above {:g} deg of heading effect)",
                           study.at("major_deg").get<double>()),
               {"detector", "chosen as", "threshold (x gate)", "precision", "recall", "F1", "events found", "latency (s)",
                "false alarms per min, worst control"},
               {}};
  for (const auto& d : study.at("detectors")) {
    const std::string name = d.at("detector").get<std::string>();
    t.rows.push_back(detector_row(name, fmt::format("best within {:g}/min", limit), best_threshold_within_limit(d, limit)));
    t.rows.push_back(detector_row(name, "own gate", at_own_gate(d)));
  }
  return t;
}

StudyTable gating_table(const Json& study, const char* key, const std::string& title, const std::vector<std::pair<const char*, int>>& cells) {
  StudyTable t{title, {"board"}, {}};
  bool header_done = false;
  for (const auto& [board, gates] : study.at(key).items()) {
    std::vector<std::string> row{board};
    for (const auto& [gate, g] : gates.items()) {
      if (!header_done) t.header.push_back(gate);
      std::string cell;
      for (const auto& [field, decimals] : cells) cell += (cell.empty() ? "" : " / ") + num(g, field, decimals);
      row.push_back(cell);
    }
    header_done = true;
    t.rows.push_back(row);
  }
  return t;
}

// The winner on the walks of each place's own field (study.json's winner.by_environment).
StudyTable environment_table(const Json& study) {
  const auto& w = study.at("winner");
  StudyTable t{fmt::format("The winner ({} at {:g}) by the place's own field: precision / recall / F1", w.at("detector").get<std::string>(),
                           w.at("threshold").get<double>()),
               {"place's field", "walks"},
               {}};
  bool header_done = false;
  for (const auto& [environment, e] : w.at("by_environment").items()) {
    std::string walks;
    for (const auto& name : e.at("walks")) walks += (walks.empty() ? "" : ", ") + name.get<std::string>();
    std::vector<std::string> row{environment, walks};
    for (const auto& [board, b] : e.at("boards").items()) {
      if (!header_done) t.header.push_back(board);
      row.push_back(num(b, "precision", 2) + " / " + num(b, "recall", 2) + " / " + num(b, "f1", 2));
    }
    if (!header_done) t.header.insert(t.header.end(), {"worst board", "best on these walks alone (worst-board F1)"});
    row.push_back(num(e.at("worst_board"), "precision", 2) + " / " + num(e.at("worst_board"), "recall", 2) + " / " +
                  num(e.at("worst_board"), "f1", 2));
    row.push_back(e.contains("best_here") ? fmt::format("{} at {:g}: {}", e.at("best_here").at("detector").get<std::string>(),
                                                        e.at("best_here").at("threshold").get<double>(), num(e.at("best_here"), "f1", 2))
                                          : "-");
    header_done = true;
    t.rows.push_back(row);
  }
  return t;
}

// study.json's aided_ins_gating_by_environment: a row per place's field and board.
StudyTable gating_by_environment_table(const Json& study) {
  StudyTable t{"What gating buys the aided INS by the place's own field: causal heading RMSE while disturbed (deg, medians)",
               {"place's field", "board"},
               {}};
  bool header_done = false;
  for (const auto& [environment, boards] : study.at("aided_ins_gating_by_environment").items())
    for (const auto& [board, gates] : boards.items()) {
      std::vector<std::string> row{environment, board};
      for (const auto& [gate, x] : gates.items()) {
        if (!header_done) t.header.push_back(gate);
        row.push_back(x.is_number() ? fmt::format("{:.2f}", x.get<double>()) : "-");
      }
      header_done = true;
      t.rows.push_back(row);
    }
  return t;
}

StudyTable broad_table(const Json& study) {
  const auto& b = study.at("broad_disturbed");
  StudyTable t{"BROAD's disturbed trials: heading RMSE of the attitude core by gate (deg), the published Madgwick beside",
               {"trial", "Madgwick, published"},
               {}};
  bool header_done = false;
  for (const auto& [trial, v] : b.at("trials").items()) {
    std::vector<std::string> row{trial, num(v, "madgwick_published_heading_rmse_deg", 2)};
    for (const auto& [gate, x] : v.at("heading_rmse_deg").items()) {
      if (!header_done) t.header.push_back(gate);
      row.push_back(x.is_number() ? fmt::format("{:.2f}", x.get<double>()) : "-");
    }
    header_done = true;
    t.rows.push_back(row);
  }
  std::vector<std::string> below{"below the published Madgwick", ""};
  for (const auto& [gate, n] : b.at("below_published_madgwick").items())
    below.push_back(fmt::format("{} of {}", n.get<int>(), b.at("trial_count").get<int>()));
  t.rows.push_back(below);
  return t;
}

}  // namespace

const Json* best_threshold_within_limit(const Json& detector, double limit_per_min) {
  const Json* best = nullptr;
  for (const auto& t : detector.at("thresholds")) {
    const auto& w = t.at("worst_board");
    if (!w.at("f1").is_number() || !w.at("false_alarms_per_min_max").is_number()) continue;
    if (w.at("false_alarms_per_min_max").get<double>() > limit_per_min) continue;
    if (!best || w.at("f1").get<double>() > best->at("worst_board").at("f1").get<double>()) best = &t;
  }
  return best;
}

std::vector<StudyTable> disturbance_study_tables(const Json& study) {
  std::vector<StudyTable> tables{detector_table(study)};
  if (study.at("winner").contains("by_environment")) tables.push_back(environment_table(study));
  tables.push_back(gating_table(study, "gating",
                                "What gating buys the attitude core: heading RMSE (deg, medians) while disturbed and 10 s after / "
                                "whole walks with sources / control walks; oracle = the answer key's labels as the gate",
                                {{"heading_rmse_deg_while_disturbed", 1}, {"heading_rmse_deg_disturbed_walks", 1}, {"heading_rmse_deg_control_walks", 1}}));
  tables.push_back(gating_table(study, "aided_ins_gating",
                                "What gating buys the aided INS (eskf, causal): heading RMSE while disturbed (deg) / on the control "
                                "walks (deg) / largest position error on the walks with sources, causal and smoothed (m) / on the "
                                "control walks, causal (m)",
                                {{"heading_rmse_deg_while_disturbed", 2},
                                 {"heading_rmse_deg_control_walks", 2},
                                 {"causal_max_error_m_disturbed_walks", 1},
                                 {"smoothed_max_error_m_disturbed_walks", 2},
                                 {"causal_max_error_m_control_walks", 1}}));
  if (study.contains("aided_ins_gating_by_environment")) tables.push_back(gating_by_environment_table(study));
  if (study.contains("broad_disturbed")) tables.push_back(broad_table(study));
  return tables;
}

std::string disturbance_study_winner_line(const Json& study) {
  const auto& w = study.at("winner");
  return fmt::format("Winner: {} at {:g} x its gate (F1 {}, latency {} s, at most {} false alarms a minute on a control walk){}.",
                     w.at("detector").get<std::string>(), w.at("threshold").get<double>(), num(w, "f1", 2), num(w, "latency_s", 2),
                     num(w, "false_alarms_per_min_max", 2),
                     w.value("meets_targets", false) ? "; it meets issue 17's targets" : "; issue 17's targets (F1 0.9, latency 0.5 s) are missed");
}

std::string disturbance_study_html(const Json& study, const std::string& svg) {
  std::string html = fmt::format("<h2>Magnetic-disturbance study</h2>\n<p class=\"note\">{} seeds per walk and board; boards: {}.</p>\n",
                                 study.at("seeds").get<int>(), escape(study.at("boards").dump()));
  html += "<p><b>" + escape(disturbance_study_winner_line(study)) + "</b></p>\n";
  for (const auto& t : disturbance_study_tables(study)) html += "<h3>" + escape(t.title) + "</h3>\n" + html_table(t.header, t.rows);
  return html + "<div class=\"plots\">\n" + svg + "</div>\n";
}

std::string disturbance_study_markdown(const Json& study) {
  std::string md = "# navbench study disturbance\n\n" + disturbance_study_winner_line(study) + "\n";
  for (const auto& t : disturbance_study_tables(study)) {
    md += "\n## " + t.title + "\n\n|";
    for (const auto& h : t.header) md += " " + h + " |";
    md += "\n|";
    for (std::size_t i = 0; i < t.header.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& r : t.rows) {
      md += "|";
      for (const auto& c : r) md += " " + c + " |";
      md += "\n";
    }
  }
  return md;
}

}  // namespace navbench::bench
