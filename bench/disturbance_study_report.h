#pragma once
// The disturbance study's tables for people: the detectors at their best threshold within the
// false-alarm limit and at their own gate, the winner, what gating buys the attitude core and
// the aided INS (beside the perfect detector), and BROAD's disturbed trials. The same tables
// as an HTML section (the study's report.html, and the main run's report) and as Markdown
// (study.md); both read study.json's content, so they say what the file says.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace navbench::bench {

struct StudyTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// A detector's threshold (an entry of study.json's "thresholds") with the best worst-board F1
// among those within the false-alarm limit (1/min); null where none is.
const nlohmann::ordered_json* best_threshold_within_limit(const nlohmann::ordered_json& detector, double limit_per_min);

// The tables, in the order the report shows them.
std::vector<StudyTable> disturbance_study_tables(const nlohmann::ordered_json& study);
// One line naming the winner and whether it meets the targets.
std::string disturbance_study_winner_line(const nlohmann::ordered_json& study);

// An HTML section (h2 and tables, then the precision-recall plot given as SVG).
std::string disturbance_study_html(const nlohmann::ordered_json& study, const std::string& svg);
std::string disturbance_study_markdown(const nlohmann::ordered_json& study);

}  // namespace navbench::bench
