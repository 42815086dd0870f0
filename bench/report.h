#pragma once
// report.html: self-contained (inline SVG, CSS and a few lines of script; opens from disk
// with no network). The scoreboard, and per scenario (its first seed): the paths from above,
// height, error against time (GNSS outages shaded where the scenario has them), and the
// calibration each estimator found against the answer key. A script checks on load that
// every plot rendered with visible content and records it on <body> (data-plots,
// data-plots-ok), which the report test reads through headless Chromium.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/gate.h"
#include "bench/suite_runner.h"

namespace navbench::bench {

// extra_sections: HTML appended after the scenarios (the real-data suites).
// regressions: the gate's verdict when the run was gated (--check), shown first.
std::string report_html(const SuiteResult& result, const std::filesystem::path& out_dir,
                        const std::vector<std::string>& extra_sections = {},
                        const std::optional<std::vector<Regression>>& regressions = std::nullopt);

}  // namespace navbench::bench
