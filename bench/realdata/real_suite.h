#pragma once
// The real-data suites: recordings made by others, scored with their own metrics beside the
// results their authors published.
//   broad  BROAD's trials (HDF5): the orientation estimators, BROAD's total, heading and
//          inclination RMSE per trial, beside the published Madgwick and Mahony values
//   xio    x-io's foot-mounted closed walks: the zero-velocity INS, final displacement and
//          path length, beside the publisher's own final displacements
// Each trial is imported into OUT/<trial>/{recording, answer}; the estimators read the
// recording only. Trials run in parallel; results are collected by index (deterministic).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace navbench::realdata {

struct RealRun {
  std::string trial, estimator;
  std::map<std::string, double> metrics;  // broad_total_rmse_deg, ... | final_displacement_m, path_length_m
  std::string error;                      // set when the estimator failed
};

struct PublishedValue {
  std::string method;                     // "Madgwick (TAGP)", "x-io ZUPT", ...
  std::map<std::string, double> metrics;  // same names as RealRun::metrics
};

struct RealSuiteResult {
  std::string suite, citation;
  std::vector<std::string> trials, estimators;
  std::vector<RealRun> runs;                                     // trial-major, then estimator
  std::map<std::string, std::vector<PublishedValue>> published;  // per trial
  std::vector<std::string> problems;  // self-checks that failed (the reference did not reproduce)
  std::vector<std::string> notes;     // published targets an estimator missed (reported, not a failure)
  std::string html;                   // the report section, plots included
};

struct RealSuiteOptions {
  std::filesystem::path data_dir;  // holds broad/ and xio-gait/ (../shared/data)
  std::filesystem::path out;
  std::vector<std::string> estimators;  // empty: the suite's defaults
  int threads = 0;
  bool quiet = false;
};

std::vector<std::string> real_suites();  // "broad", "xio"
// BROAD's authors' per-trial results with the parameters tuned over all 39 trials
// (results_*_average_rmse.json, "tagp_parameters"), as broad_*_rmse_deg metrics.
std::map<std::string, PublishedValue> read_published(const std::filesystem::path& file, const std::string& method);
bool is_real_suite(const std::string& name);
RealSuiteResult run_real_suite(const std::string& suite, const RealSuiteOptions& options);

// Text tables: every metric (table.md), or for the terminal only the suite's first metric
// when it has more than two (BROAD's total; heading and inclination go to the files).
std::string real_suite_table(const RealSuiteResult& result, bool terminal = false);
std::string real_results_json(const RealSuiteResult& result);
std::string real_report_page(const RealSuiteResult& result);

// Writes OUT/results.json, OUT/table.md, OUT/report.html.
void write_real_outputs(const RealSuiteResult& result, const std::filesystem::path& out);

}  // namespace navbench::realdata
