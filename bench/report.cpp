#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/detection_metrics.h"
#include "bench/gate.h"
#include "bench/metrics.h"
#include "bench/pipeline.h"
#include "bench/scoreboard.h"
#include "bench/svg_plot.h"
#include "bench/html.h"
#include "bench/headline.h"
#include "common/board_datasheet.h"
#include "common/recording_io.h"
#include "bench/calibration_errors.h"
#include "common/track_io.h"
#include "estimator/estimate_io.h"
#include "common/truth_io.h"
#include "bench/scenario.h"
#include "bench/realism.h"
#include "common/data_paths.h"
#include "common/json_file.h"

namespace navbench::bench {
namespace {

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:24px;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:8px 0 16px}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px}
th{background:#f4f4f4}td.n{text-align:right;font-variant-numeric:tabular-nums}.plots{display:flex;flex-wrap:wrap;gap:12px}
.note{color:#666;font-size:13px}.verdict{font-weight:bold;padding:6px 10px;display:inline-block}.ok{background:#d8f0d8}
.bad{background:#f6d0d0}table.matrix td{min-width:54px})";

constexpr const char* kSelfCheck = R"(<script>
window.addEventListener('load', function () {
  var plots = document.querySelectorAll('svg.plot'), ok = 0;
  plots.forEach(function (svg) {
    var series = svg.querySelectorAll('.series'), visible = 0;
    series.forEach(function (e) { var b = e.getBBox(); if (b.width > 0 || b.height > 0) visible++; });
    if (series.length > 0 && visible === series.length) ok++;
  });
  document.body.setAttribute('data-plots', plots.length);
  document.body.setAttribute('data-plots-ok', ok);
});
</script>)";


nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

// Estimated calibration against the answer key (calibration_errors.h: a parallel board's
// accelerometer offsets are compared with the true zero plus the mean gravity projection).
std::string calibration_section(const std::vector<std::string>& estimators, const std::filesystem::path& dir, const Truth& truth) {
  const auto meta = read_json(dir / "answer" / "meta.json");
  std::vector<std::vector<std::string>> rows;
  for (const auto& name : estimators) {
    if (!std::filesystem::exists(dir / name / "estimate.json")) continue;
    estimator::EstimateFile file;
    try {
      file = estimator::read_estimate_json(dir / name / "estimate.json");
    } catch (const std::exception&) {
      continue;  // a malformed external estimate is reported on the scoreboard
    }
    for (const auto& e : calibration_errors(file.calibration, meta, truth))
      rows.push_back({name, e.triad + " " + e.axis, fmt::format("{:.6g} +- {:.2g}", e.estimated_scale, e.scale_sigma),
                      fmt::format("{:.6g}", e.true_scale),
                      e.scale_determined() ? fmt::format("{:+.2f} %", e.scale_err_pct()) : std::string("not determined (sigma >= 5 %)"),
                      fmt::format("{:.2f} +- {:.2f}", e.estimated_bias_counts, e.bias_sigma_counts), fmt::format("{:.2f}", e.true_bias_counts)});
  }
  if (rows.empty()) return "";
  return "<h3>Calibration against the answer key</h3>\n" +
         html_table({"estimator", "axis", "scale (SI/count) +- 1 sigma", "true scale", "scale error", "bias (counts) +- 1 sigma",
                     "true bias (at the estimator's datum)"},
                    rows);
}

// Where the scenario has magnetic disturbances: the timeline (true heading error, the
// disturbed intervals shaded, each detector's flags) and the precision/recall curve over
// the detector threshold (the disturbance study).
std::string disturbance_plots(const RunPlan& plan, const std::filesystem::path& dir) {
  const auto key_file = dir / "answer" / "disturbance.csv";
  if (!std::filesystem::exists(key_file)) return "";
  const auto labels = read_disturbance_key(key_file);
  if (std::none_of(labels.begin(), labels.end(), [](const auto& l) { return l.disturbed; })) return "";
  Plot timeline{"Magnetic disturbance timeline (disturbed shaded)", "time (s)", "heading error (deg)", {}, {}, false, 1300, 300};
  Series error{"true heading error", {}, {}, palette(0)};
  for (const auto& l : labels) {
    error.x.push_back(to_seconds(l.t_ns));
    error.y.push_back(l.heading_error_deg);
  }
  timeline.series.push_back(error);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i].disturbed && (i == 0 || !labels[i - 1].disturbed)) {
      std::size_t j = i;
      while (j + 1 < labels.size() && labels[j + 1].disturbed) ++j;
      timeline.shaded_x.emplace_back(to_seconds(labels[i].t_ns), to_seconds(labels[j].t_ns));
    }
  Plot curve{"Disturbance study: precision against recall over the threshold (0.25x to 4x the gate)", "recall", "precision", {}, {}};
  std::size_t colour = 1;
  double level = 0.0;
  for (const auto& name : plan.estimators) {
    const auto file = dir / name / "detections.csv";
    if (!std::filesystem::exists(file)) continue;
    const auto detections = read_detections(file);
    Series flags{name + " flags", {}, {}, palette(colour), false, true};
    level -= 1.0;
    for (const auto& d : detections)
      if (d.flagged) {
        flags.x.push_back(to_seconds(d.t_ns));
        flags.y.push_back(level);
      }
    if (!flags.x.empty()) timeline.series.push_back(flags);
    Series pr{name, {}, {}, palette(colour)};
    for (const auto& [recall, precision] : precision_recall_curve(labels, detections)) {
      pr.x.push_back(recall);
      pr.y.push_back(precision);
    }
    if (!pr.x.empty()) curve.series.push_back(pr);
    ++colour;
  }
  std::string html = "<div class=\"plots\">\n" + svg_plot(timeline);
  if (!curve.series.empty()) html += svg_plot(curve);
  return html + "</div>\n";
}

// Every metric's median over seeds for the scenario's estimators.
std::string all_metrics_table(const SuiteResult& result, const std::string& scenario) {
  const auto all = medians(result);
  std::vector<std::string> names;
  for (const auto& estimator : result.plan.estimators)
    if (const auto it = all.find(scenario + "/" + estimator); it != all.end())
      for (const auto& [name, value] : it->second)
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  if (names.empty()) return "";
  std::vector<std::vector<std::string>> rows;
  for (const auto& name : names) {
    std::vector<std::string> row = {name, ""};
    for (const auto& estimator : result.plan.estimators) {
      const auto it = all.find(scenario + "/" + estimator);
      const bool has = it != all.end() && it->second.count(name);
      row.push_back(has ? fmt::format("{:.4f}", it->second.at(name)) : "-");
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::string> header = {"metric (median over seeds)", ""};
  header.insert(header.end(), result.plan.estimators.begin(), result.plan.estimators.end());
  return "<h3>All metrics</h3>\n" + html_table(header, rows);
}

std::string scenario_section(const RunPlan& plan, const std::string& scenario_name, const std::filesystem::path& out_dir) {
  const auto scenario = bench::load_scenario(scenario_name);
  const auto dir = out_dir / "runs" / scenario.name / fmt::format("seed{}", scenario.seed);
  std::string html = fmt::format("<h2>{}</h2>\n<p class=\"note\">{} Seed {}.</p>\n", escape(scenario.name), escape(scenario.description),
                                 scenario.seed);
  if (!std::filesystem::exists(dir / "answer" / "truth.csv"))
    return html + "<p class=\"note\">The run files of this scenario are not in this directory (merged from shards run elsewhere).</p>\n";
  const Truth truth = read_truth_csv(dir / "answer" / "truth.csv");
  Plot top{"Path from above", "east (m)", "north (m)", {}, {}, true};
  Plot east{"East against time (the seed's x)", "time (s)", "east (m)", {}, {}, false};
  Plot height{"Height", "time (s)", "up (m)", {}, {}, false};
  Plot error{"Position error (no alignment)", "time (s)", "error (m)", {}, {}, false};
  Plot by_distance{"Position error against distance travelled", "distance travelled (m)", "error (m)", {}, {}, false};
  // the carrier's distance at a time: the truth sample at or just before it
  auto distance_at = [&truth](TimeNs t) {
    const auto it = std::upper_bound(truth.samples.begin(), truth.samples.end(), t, [](TimeNs v, const auto& s) { return v < s.t_ns; });
    return it == truth.samples.begin() ? truth.samples.front().distance_m : std::prev(it)->distance_m;
  };
  Series t_top{"truth", {}, {}, palette(0)}, t_up{"truth", {}, {}, palette(0)}, t_east{"truth", {}, {}, palette(0)};
  for (const auto& s : truth.samples) {
    t_east.x.push_back(to_seconds(s.t_ns));
    t_east.y.push_back(s.p_n.x());
    t_top.x.push_back(s.p_n.x());
    t_top.y.push_back(s.p_n.y());
    t_up.x.push_back(to_seconds(s.t_ns));
    t_up.y.push_back(s.p_n.z());
  }
  top.series.push_back(t_top);
  east.series.push_back(t_east);
  height.series.push_back(t_up);
  std::size_t colour = 1;
  for (const auto& name : plan.estimators) {
    const auto csv = dir / name / "estimate.csv", tum = dir / name / "estimate.tum";
    if (!std::filesystem::exists(csv) && !std::filesystem::exists(tum)) continue;
    Track track;
    try {
      track = read_track(std::filesystem::exists(csv) ? csv : tum);
    } catch (const std::exception&) {
      continue;  // a malformed external track is reported on the scoreboard
    }
    Series e_top{name, {}, {}, palette(colour), true}, e_up{name, {}, {}, palette(colour), true}, e_err{name, {}, {}, palette(colour)};
    Series e_east{name, {}, {}, palette(colour), true}, e_dist{name, {}, {}, palette(colour)};
    const PositionErrors errors = position_errors(track, truth);
    for (std::size_t i = 0; i < track.samples.size(); ++i) {
      const auto& s = track.samples[i];
      e_top.x.push_back(s.p_n.x());
      e_top.y.push_back(s.p_n.y());
      e_east.x.push_back(to_seconds(s.t_ns));
      e_east.y.push_back(s.p_n.x());
      e_up.x.push_back(to_seconds(s.t_ns));
      e_up.y.push_back(s.p_n.z());
      e_err.x.push_back(to_seconds(s.t_ns));
      e_err.y.push_back(errors.error_m[i]);
      if (!truth.samples.empty()) e_dist.x.push_back(distance_at(s.t_ns)), e_dist.y.push_back(errors.error_m[i]);
    }
    by_distance.series.push_back(e_dist);
    top.series.push_back(e_top);
    east.series.push_back(e_east);
    height.series.push_back(e_up);
    error.series.push_back(e_err);
    ++colour;
  }
  if (std::filesystem::exists(dir / "recording" / "reference_points.csv")) {
    Series refs{"reference points", {}, {}, "#ff7f0e", false, true};
    for (const auto& p : read_reference_points(dir / "recording" / "reference_points.csv")) {
      refs.x.push_back(p.p_n.x());
      refs.y.push_back(p.p_n.y());
    }
    top.series.push_back(refs);
  }
  const auto outages = read_outages(dir / "answer" / "meta.json");
  for (const auto& o : outages)
    for (Plot* p : {&east, &height, &error}) p->shaded_x.emplace_back(o.start_s, o.end_s);
  if (!error.shaded_x.empty()) error.title += " - GNSS outages shaded";
  // error growth against the time since the last fix before each outage
  Plot growth{"Error growth during GNSS outages", "time since the last fix (s)", "error (m)", {}, {}};
  for (const auto& e : error.series) {
    Series g{e.name, {}, {}, e.color};
    for (const auto& o : outages)
      for (std::size_t i = 0; i < e.x.size(); ++i)
        if (e.x[i] >= o.start_s && e.x[i] < o.end_s) {
          g.x.push_back(e.x[i] - o.start_s);
          g.y.push_back(e.y[i]);
        }
    if (!g.x.empty()) growth.series.push_back(g);
  }
  html += "<div class=\"plots\">\n" + svg_plot(top) + svg_plot(east) + svg_plot(height);
  if (!error.series.empty()) html += svg_plot(error) + svg_plot(by_distance);
  if (!growth.series.empty()) html += svg_plot(growth);
  html += "</div>\n" + disturbance_plots(plan, dir);
  return html + calibration_section(plan.estimators, dir, truth);
}


// How untidy each scenario's recording (its default seed) is, beside BROAD's undisturbed
// trials and the published ranges (bench/realism.h, docs/realism.md).
std::string realism_section(const RunPlan& plan, const std::filesystem::path& out_dir) {
  std::vector<std::vector<std::string>> rows;
  auto number = [](double x, const char* format) { return x > 0 ? fmt::format(fmt::runtime(format), x) : std::string("-"); };
  for (const auto& name : plan.scenarios) {
    const auto scenario = bench::load_scenario(name);
    const auto dir = out_dir / "runs" / scenario.name / fmt::format("seed{}", scenario.seed);
    if (!std::filesystem::exists(dir / "answer" / "truth.csv") || !std::filesystem::exists(dir / "recording" / "imu.csv")) continue;
    const RealismStats r = realism_stats(dir);
    const auto meta = read_json_file(dir / "answer" / "meta.json");
    const std::string environment = meta.contains("magnetic_environment") ? meta["magnetic_environment"].value("kind", "") : "";
    const auto checks = realism_json(r, {}, environment)["checks"];
    long inside = 0;
    std::string outside;
    for (const auto& c : checks) {
      if (c["inside"].get<bool>()) ++inside;
      else outside += (outside.empty() ? "" : "; ") + c["statistic"].get<std::string>() + " " + c["value"].get<std::string>();
    }
    rows.push_back({scenario.name, number(r.cadence_hz, "{:.2f}"), number(r.harmonic_share, "{:.2f}"), number(r.above_5hz_share, "{:.3f}"),
                    number(r.peak_g, "{:.2f}"), number(r.stair_step_rate_hz, "{:.2f}"), fmt::format("{:.1f}", r.field_p99_uT - r.field_p1_uT),
                    fmt::format("{} {:.2f}", environment, r.environment_std_uT), fmt::format("{:.2f}", r.stationary_fraction),
                    fmt::format("{}/{}", inside, checks.size()), outside});
  }
  if (rows.empty()) return "";
  std::string broad;
  for (const auto& b : broad_undisturbed_field_ranges(project_root().parent_path() / "shared" / "data" / "broad"))
    broad += fmt::format("{}{} {:.1f} uT", broad.empty() ? "" : ", ", b.trial.substr(0, 2), b.p99_uT - b.p1_uT);
  return "<h2>Realism: the simulated recordings beside real data</h2>\n<p class=\"note\">Each scenario's default seed (navbench realism, "
         "docs/realism.md). Cadence: walking 1.6-2.2 Hz at 0.8-1.6 m/s; stairs 1.5-2 steps/s; the place's own field indoors 1.2-2.6 uT per "
         "component (55 UK homes). |B| range: 1st to 99th percentile at the board" +
         (broad.empty() ? std::string(".") : "; BROAD's undisturbed trials: " + broad + ".") + "</p>\n" +
         html_table({"scenario", "cadence (Hz)", "power at 2f, 3f", "above 5 Hz", "peak |f| (g)", "stair steps/s", "|B| range (uT)",
                     "place's field (uT)", "stationary", "inside", "outside its range"},
                    rows);
}

// The summary's matrix: scenarios against estimators on each scenario's headline metric, each
// cell coloured by its rank in the row (green best, red worst, grey where the estimator failed
// on more than half the seeds or has no such metric).
std::string summary_matrix(const SuiteResult& result, const std::vector<HeadlineRow>& headline) {
  const auto med = medians(result);
  std::vector<std::string> labels;
  for (const auto& r : result.runs)
    if (std::find(labels.begin(), labels.end(), r.label()) == labels.end()) labels.push_back(r.label());
  std::string html = "<table class=\"matrix\"><tr><th>scenario</th><th>judged on</th>";
  for (const auto& l : labels) html += "<th>" + escape(l) + "</th>";
  html += "</tr>\n";
  for (const auto& row : headline) {
    std::vector<std::pair<double, std::size_t>> ranked;
    std::vector<std::string> cell(labels.size(), "<td class=\"n\" style=\"background:#eee\">-</td>");
    for (std::size_t i = 0; i < labels.size(); ++i) {
      int runs = 0, failed = 0;
      for (const auto& r : result.runs)
        if (r.scenario == row.scenario && r.label() == labels[i]) ++runs, failed += !r.error.empty();
      if (runs > 0 && 2 * failed > runs) {
        cell[i] = fmt::format("<td class=\"n\" style=\"background:#ddd\" title=\"{} of {} seeds failed\">failed</td>", failed, runs);
        continue;
      }
      const auto it = med.find(row.scenario + "/" + labels[i]);
      if (it == med.end() || !it->second.count(row.metric)) continue;
      ranked.emplace_back(it->second.at(row.metric), i);
    }
    const bool higher = higher_is_better(row.metric);
    std::sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) { return higher ? a.first > b.first : a.first < b.first; });
    for (std::size_t r = 0; r < ranked.size(); ++r) {
      const double f = ranked.size() > 1 ? static_cast<double>(r) / static_cast<double>(ranked.size() - 1) : 0.0;
      const int red = static_cast<int>(120 + 135 * f), green = static_cast<int>(220 - 100 * f);
      cell[ranked[r].second] = fmt::format("<td class=\"n\" style=\"background:rgb({},{},140)\">{:.3g}</td>", red, green, ranked[r].first);
    }
    html += "<tr><td>" + escape(row.scenario) + "</td><td>" + escape(row.metric) + "</td>";
    for (const auto& c : cell) html += c;
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string gate_verdict(const std::optional<std::vector<Regression>>& regressions) {
  if (!regressions) return "<p class=\"note\">Not gated: this run was made without --check.</p>\n";
  if (regressions->empty()) return "<p class=\"verdict ok\">Gate: passed, no regressions against the baseline and the expect: limits.</p>\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : *regressions)
    rows.push_back({r.scenario + " / " + r.estimator, r.metric, fmt::format("{:.4g}", r.reference), fmt::format("{:.4g}", r.now),
                    fmt::format("{:.4g}", r.allowed), r.source});
  return fmt::format("<p class=\"verdict bad\">Gate: {} regression(s).</p>\n", regressions->size()) +
         html_table({"run", "metric", "reference", "now", "allowed", "source"}, rows);
}

// The scenario's headline metric over seeds, per estimator, as a cumulative distribution.
std::string headline_distribution(const SuiteResult& result, const HeadlineRow& row) {
  Plot cdf{fmt::format("{} over seeds (cumulative)", row.metric), row.metric, "fraction of seeds", {}, {}, false, 480, 300};
  std::vector<std::string> labels;
  for (const auto& r : result.runs)
    if (r.scenario == row.scenario && std::find(labels.begin(), labels.end(), r.label()) == labels.end()) labels.push_back(r.label());
  std::size_t colour = 1;
  for (const auto& label : labels) {
    std::vector<double> v;
    for (const auto& r : result.runs)
      if (r.scenario == row.scenario && r.label() == label)
        for (const auto& [name, value] : r.metrics)
          if (name == row.metric && std::isfinite(value)) v.push_back(value);
    if (v.size() < 2) continue;
    std::sort(v.begin(), v.end());
    Series s{label, {}, {}, palette(colour++)};
    for (std::size_t i = 0; i < v.size(); ++i) {
      s.x.push_back(v[i]), s.y.push_back(static_cast<double>(i) / static_cast<double>(v.size()));
      s.x.push_back(v[i]), s.y.push_back(static_cast<double>(i + 1) / static_cast<double>(v.size()));
    }
    cdf.series.push_back(s);
  }
  return cdf.series.empty() ? "" : "<div class=\"plots\">\n" + svg_plot(cdf) + "</div>\n";
}

}  // namespace

std::string report_html(const SuiteResult& result, const std::filesystem::path& out_dir, const std::vector<std::string>& extra_sections,
                        const std::optional<std::vector<Regression>>& regressions) {
  const auto headline = headline_rows(result);
  std::string html = std::string("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>navbench report</title>\n<style>") +
                     kStyle + "</style></head>\n<body>\n<h1>navbench report</h1>\n";
  html += fmt::format("<p class=\"note\">{} scenarios, {} estimators, {} seed(s) each. Medians over seeds; position errors in the ENU "
                      "frame without alignment unless named aligned. Every table and failure: scoreboard.md; every number: "
                      "results.json.</p>\n",
                      result.plan.scenarios.size(), result.plan.estimators.size(), result.plan.seeds);
  html += gate_verdict(regressions);
  html += "<h2>Summary</h2>\n" + summary_matrix(result, headline);
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : headline)
    rows.push_back({r.scenario, r.metric, r.best.empty() ? "-" : fmt::format("{} {:.3g}", r.best, r.best_value),
                    r.seed_best.empty() ? "-" : fmt::format("{} {:.3g}", r.seed_best, r.seed_value), fmt::format("{}/{}", r.failed, r.runs),
                    r.failed ? fmt::format("{} x: {}", r.common_failure_count, r.common_failure) : ""});
  html += html_table({"scenario", "judged on", "best", "seed's best method", "failed", "most common failure"}, rows);
  for (std::size_t i = 0; i < result.plan.scenarios.size(); ++i) {
    const auto& scenario = result.plan.scenarios[i];
    const std::string name = bench::load_scenario(scenario).name;
    html += scenario_section(result.plan, scenario, out_dir);
    for (const auto& r : headline)
      if (r.scenario == name) html += headline_distribution(result, r);
    html += all_metrics_table(result, name);
  }
  html += realism_section(result.plan, out_dir);
  for (const auto& section : extra_sections) html += section;
  return html + kSelfCheck + "\n</body></html>\n";
}

}  // namespace navbench::bench
