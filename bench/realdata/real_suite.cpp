#include "bench/realdata/real_suite.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "bench/html.h"
#include "bench/realdata/broad_import.h"
#include "bench/realdata/orientation_metrics.h"
#include "bench/realdata/xio_import.h"
#include "bench/svg_plot.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/imu_io.h"
#include "common/json_file.h"
#include "estimator/imu_registry.h"

namespace navbench::realdata {
namespace {

namespace fs = std::filesystem;
using bench::escape;
using bench::html_table;
using bench::palette;
using bench::Plot;
using bench::Series;
using bench::svg_plot;

constexpr const char* kTotal = "broad_total_rmse_deg";
constexpr const char* kHeading = "broad_heading_rmse_deg";
constexpr const char* kInclination = "broad_inclination_rmse_deg";
// The reference must reproduce the published TAGP totals to this (deg): an independent run
// of the original code matched them to three decimals.
constexpr double kReproductionTolerance_deg = 0.05;
// What the best open orientation filters reach on these trials (the figure, after the
// VQF paper's results on BROAD) (deg).
constexpr double kBestOpenFilters_deg = 2.6;

std::vector<fs::path> files_with_extension(const fs::path& dir, const std::string& ext) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such directory (the real data; see --real-data)");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string() + ": holds no " + ext + " file");
  return files;
}

}  // namespace

std::map<std::string, PublishedValue> read_published(const fs::path& file, const std::string& method) {
  const nlohmann::json j = read_json_file(file);
  std::map<std::string, PublishedValue> out;
  if (!j.contains("trials") || !j["trials"].is_object()) throw InputError(file.string() + ": field 'trials' missing");
  for (const auto& [trial, v] : j["trials"].items()) {
    if (!v.contains("tagp_parameters")) throw InputError(file.string() + ": trial '" + trial + "' has no 'tagp_parameters'");
    const auto& t = v["tagp_parameters"];
    PublishedValue p{method, {}};
    for (const auto& [ours, theirs] : {std::pair{kTotal, "total_rmse_deg"}, std::pair{kHeading, "heading_rmse_deg"},
                                       std::pair{kInclination, "inclination_rmse_deg"}}) {
      if (!t.contains(theirs) || !t[theirs].is_number())
        throw InputError(file.string() + ": trial '" + trial + "' field 'tagp_parameters." + theirs + "' is not a number");
      p.metrics[ours] = t[theirs].get<double>();
    }
    out[trial] = p;
  }
  return out;
}

namespace {

// Every n-th point so a plot holds about `points` points.
template <class F>
Series thinned(const std::string& name, std::size_t n, std::size_t points, F&& xy, const std::string& color) {
  Series s{name, {}, {}, color};
  const std::size_t step = std::max<std::size_t>(1, n / points);
  for (std::size_t i = 0; i < n; i += step) {
    const auto [x, y] = xy(i);
    if (std::isfinite(x) && std::isfinite(y)) s.x.push_back(x), s.y.push_back(y);
  }
  return s;
}

struct TrialOutput {
  std::vector<RealRun> runs;
  std::string plots;
};

TrialOutput run_broad_trial(const fs::path& file, const fs::path& out, const std::vector<std::string>& estimators) {
  const std::string name = file.stem().string();
  const BroadTrial trial = read_broad_trial(file);
  write_imported(out / name, trial.recording, &trial.answer);
  // the estimators read what was written, as any user's would
  const ImuRecording recording = read_imu_recording(out / name / "recording");
  TrialOutput result;
  Plot plot{name + ": total error", "t (s)", "error (deg)", {}, {}, false, 640, 300};
  for (std::size_t e = 0; e < estimators.size(); ++e) {
    RealRun run{name, estimators[e], {}, {}};
    try {
      auto estimator = estimator::make_imu_estimator(estimators[e]);
      const estimator::Estimate estimate = estimator::run_imu_estimator(*estimator, recording);
      const BroadScores s = broad_scores(*estimate.causal, trial.answer);
      run.metrics = {{kTotal, s.total_rmse_deg}, {kHeading, s.heading_rmse_deg}, {kInclination, s.inclination_rmse_deg}};
      const auto errors = error_series(*estimate.causal, trial.answer);
      plot.series.push_back(thinned(
          estimators[e], errors.size(), 600,
          [&](std::size_t i) { return std::pair{to_seconds(trial.answer.samples[i].t_ns), errors[i].total_deg}; }, palette(e)));
    } catch (const SolveError& ex) {
      run.error = ex.what();
    }
    result.runs.push_back(std::move(run));
  }
  // shade what the data set does not score
  const auto& a = trial.answer.samples;
  for (std::size_t i = 0; i < a.size();) {
    if (a[i].scored) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < a.size() && !a[j].scored) ++j;
    plot.shaded_x.push_back({to_seconds(a[i].t_ns), to_seconds(a[j - 1].t_ns)});
    i = j;
  }
  if (!plot.series.empty()) result.plots = svg_plot(plot);
  return result;
}

std::string format_metric(const std::map<std::string, double>& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? "-" : fmt::format("{:.2f}", it->second);
}

RealSuiteResult run_broad(const RealSuiteOptions& options) {
  const fs::path dir = options.data_dir / "broad";
  const auto files = files_with_extension(dir, ".hdf5");
  RealSuiteResult result;
  result.suite = "broad";
  result.citation = kBroadCitation;
  result.estimators = options.estimators.empty()
                          ? std::vector<std::string>{"madgwick-reference", "madgwick-corrected", "attitude-9d", "attitude-6d"}
                          : options.estimators;
  for (const auto& e : result.estimators) estimator::make_imu_estimator(e);  // unknown names fail first
  const auto madgwick = read_published(dir / "results_madgwick_average_rmse.json", "Madgwick, published (TAGP)");
  const auto mahony = read_published(dir / "results_mahony_average_rmse.json", "Mahony, published (TAGP)");
  std::vector<TrialOutput> outputs(files.size());
  std::vector<std::string> errors(files.size());
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(tbb::info::default_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::parallel_for(std::size_t{0}, files.size(), [&](std::size_t i) {
    try {
      outputs[i] = run_broad_trial(files[i], options.out, result.estimators);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    if (!options.quiet) std::cerr << fmt::format("  broad: {} done\n", files[i].stem().string());
  });
  for (const auto& e : errors)
    if (!e.empty()) throw InputError(e);
  std::string sections;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string trial = files[i].stem().string();
    result.trials.push_back(trial);
    for (auto& run : outputs[i].runs) result.runs.push_back(std::move(run));
    if (madgwick.count(trial)) result.published[trial].push_back(madgwick.at(trial));
    if (mahony.count(trial)) result.published[trial].push_back(mahony.at(trial));
    sections += outputs[i].plots;
  }
  // self-check: the reference reproduces the published Madgwick values
  for (const auto& run : result.runs) {
    if (run.estimator != "madgwick-reference" || !result.published.count(run.trial)) continue;
    const double published = result.published[run.trial].front().metrics.at(kTotal);
    const double ours = run.metrics.count(kTotal) ? run.metrics.at(kTotal) : std::nan("");
    if (!(std::abs(ours - published) <= kReproductionTolerance_deg))
      result.problems.push_back(fmt::format("{}: madgwick-reference total {:.3f} deg, published {:.3f} deg (tolerance {} deg)", run.trial,
                                            ours, published, kReproductionTolerance_deg));
  }
  // the targets of navbench's own filter: below the published Madgwick on every trial, and a
  // mean total within what the best open filters reach (about 2.6 deg)
  double sum = 0;
  int count = 0;
  for (const auto& run : result.runs) {
    if (run.estimator != "attitude-9d" || !run.metrics.count(kTotal)) continue;
    sum += run.metrics.at(kTotal), ++count;
    const double published = result.published.count(run.trial) ? result.published[run.trial].front().metrics.at(kTotal) : 1e9;
    if (run.metrics.at(kTotal) >= published)
      result.notes.push_back(fmt::format("{}: attitude-9d total {:.2f} deg, not below the published Madgwick's {:.2f} deg", run.trial,
                                         run.metrics.at(kTotal), published));
  }
  if (count > 0 && sum / count > kBestOpenFilters_deg)
    result.notes.push_back(fmt::format("attitude-9d mean total {:.2f} deg, above {:.1f} deg", sum / count, kBestOpenFilters_deg));
  result.html = "<div class=\"plots\">\n" + sections + "</div>\n";
  return result;
}

// The publishers' own final displacements (../shared/data/README.md) and the loops'
// approximate lengths they state (~25 m, ~60 m).
struct XioPublished {
  const char* trial;
  double final_displacement_m, loop_length_m;
};
constexpr XioPublished kXioPublished[] = {{"short_walk", 0.082, 25.0}, {"long_walk", 0.421, 60.0}};
constexpr double kPathLengthTolerance = 0.05;  // path length within 5 % of the loop's

// Path length from the track at 10 Hz (finer steps add the foot's swing jitter) (m).
double path_length_m(const Track& track) {
  double length = 0;
  std::optional<Vec3> last;
  TimeNs last_t = 0;
  for (const auto& s : track.samples) {
    if (last && s.t_ns - last_t < 100'000'000) continue;
    if (last) length += (s.p_n - *last).norm();
    last = s.p_n;
    last_t = s.t_ns;
  }
  if (last) length += (track.samples.back().p_n - *last).norm();
  return length;
}

TrialOutput run_xio_walk(const fs::path& file, const fs::path& out, const std::vector<std::string>& estimators) {
  const std::string name = file.stem().string();
  const XioWalk walk = read_xio_walk(file);
  write_imported(out / name, walk.recording, nullptr);
  const ImuRecording recording = read_imu_recording(out / name / "recording");
  TrialOutput result;
  Plot top{name + ": the walk from above", "x (m)", "y (m)", {}, {}, true, 480, 420};
  Plot height{name + ": height", "t (s)", "z (m)", {}, {}, false, 480, 300};
  std::size_t colour = 0;
  for (const auto& name_e : estimators) {
    std::optional<estimator::Estimate> estimate;
    std::string error;
    try {
      auto estimator = estimator::make_imu_estimator(name_e);
      estimate = estimator::run_imu_estimator(*estimator, recording);
    } catch (const SolveError& ex) {
      error = ex.what();
    }
    // every track the estimator gives is scored: smoothed under its name, causal as NAME:causal
    for (const auto& [label, track] : {std::pair<std::string, const Track*>{name_e, estimate ? estimate->primary_track() : nullptr},
                                       std::pair<std::string, const Track*>{name_e + ":causal", estimate && estimate->smoothed && estimate->causal ? &*estimate->causal : nullptr}}) {
      if (estimate && !track) continue;
      RealRun run{name, label, {}, error};
      if (track && track->samples.size() >= 2) {
        run.metrics = {{"final_displacement_m", (track->samples.back().p_n - track->samples.front().p_n).norm()},
                       {"path_length_m", path_length_m(*track)}};
        const auto& t = track->samples;
        top.series.push_back(thinned(label, t.size(), 1500, [&](std::size_t i) { return std::pair{t[i].p_n.x(), t[i].p_n.y()}; }, palette(colour)));
        height.series.push_back(
            thinned(label, t.size(), 800, [&](std::size_t i) { return std::pair{to_seconds(t[i].t_ns), t[i].p_n.z()}; }, palette(colour)));
        ++colour;
      } else if (track) {
        run.error = "the track has fewer than two samples";
      }
      result.runs.push_back(std::move(run));
      if (!estimate) break;
    }
  }
  if (!top.series.empty()) result.plots = svg_plot(top) + svg_plot(height);
  return result;
}

RealSuiteResult run_xio(const RealSuiteOptions& options) {
  const auto files = files_with_extension(options.data_dir / "xio-gait", ".csv");
  RealSuiteResult result;
  result.suite = "xio";
  result.citation = kXioCitation;
  const std::vector<std::string> names = options.estimators.empty() ? std::vector<std::string>{"zupt-ins"} : options.estimators;
  for (const auto& e : names) estimator::make_imu_estimator(e);
  std::string sections;
  for (const auto& file : files) {
    const std::string trial = file.stem().string();
    result.trials.push_back(trial);
    TrialOutput o = run_xio_walk(file, options.out, names);
    if (!options.quiet) std::cerr << fmt::format("  xio: {} done\n", trial);
    for (auto& run : o.runs) {
      if (std::find(result.estimators.begin(), result.estimators.end(), run.estimator) == result.estimators.end())
        result.estimators.push_back(run.estimator);
      result.runs.push_back(std::move(run));
    }
    sections += o.plots;
    for (const auto& p : kXioPublished)
      if (trial == p.trial) {
        result.published[trial].push_back({"x-io ZUPT, published", {{"final_displacement_m", p.final_displacement_m}}});
        result.published[trial].push_back({"loop length, stated", {{"path_length_m", p.loop_length_m}}});
      }
  }
  // the targets: displacement at most the publisher's, path length within 5 % of the loop's
  for (const auto& run : result.runs) {
    for (const auto& p : kXioPublished) {
      if (run.trial != p.trial || !run.error.empty()) continue;
      const double d = run.metrics.at("final_displacement_m"), l = run.metrics.at("path_length_m");
      if (d > p.final_displacement_m)
        result.notes.push_back(fmt::format("{} {}: final displacement {:.3f} m, above the publisher's {:.3f} m", run.trial, run.estimator, d,
                                           p.final_displacement_m));
      if (std::abs(l / p.loop_length_m - 1.0) > kPathLengthTolerance)
        result.notes.push_back(fmt::format("{} {}: path length {:.2f} m, not within {:.0f} % of the stated loop's {:.0f} m", run.trial,
                                           run.estimator, l, 100 * kPathLengthTolerance, p.loop_length_m));
    }
  }
  result.html = "<div class=\"plots\">\n" + sections + "</div>\n";
  return result;
}

const RealRun* find_run(const RealSuiteResult& r, const std::string& trial, const std::string& estimator) {
  for (const auto& run : r.runs)
    if (run.trial == trial && run.estimator == estimator) return &run;
  return nullptr;
}

// The table's rows: per trial one cell per estimator and per published method; a mean row.
std::pair<std::vector<std::string>, std::vector<std::vector<std::string>>> table_rows(const RealSuiteResult& r, const char* metric) {
  std::vector<std::string> header{"trial"};
  for (const auto& e : r.estimators) header.push_back(e);
  std::vector<std::string> methods;
  for (const auto& [trial, values] : r.published)
    for (const auto& v : values)
      if (std::find(methods.begin(), methods.end(), v.method) == methods.end()) methods.push_back(v.method);
  for (const auto& m : methods) header.push_back(m);
  std::vector<std::vector<std::string>> rows;
  std::vector<double> sums(r.estimators.size() + methods.size(), 0.0);
  std::vector<int> counts(sums.size(), 0);
  for (const auto& trial : r.trials) {
    std::vector<std::string> row{trial};
    for (std::size_t e = 0; e < r.estimators.size(); ++e) {
      const RealRun* run = find_run(r, trial, r.estimators[e]);
      row.push_back(run && run->error.empty() ? format_metric(run->metrics, metric) : "failed");
      if (run && run->metrics.count(metric)) sums[e] += run->metrics.at(metric), ++counts[e];
    }
    for (std::size_t m = 0; m < methods.size(); ++m) {
      std::string cell = "-";
      if (r.published.count(trial))
        for (const auto& v : r.published.at(trial))
          if (v.method == methods[m] && v.metrics.count(metric)) {
            cell = format_metric(v.metrics, metric);
            sums[r.estimators.size() + m] += v.metrics.at(metric), ++counts[r.estimators.size() + m];
          }
      row.push_back(cell);
    }
    rows.push_back(row);
  }
  std::vector<std::string> mean{"mean"};
  for (std::size_t i = 0; i < sums.size(); ++i) mean.push_back(counts[i] ? fmt::format("{:.2f}", sums[i] / counts[i]) : "-");
  rows.push_back(mean);
  return {header, rows};
}

std::vector<const char*> suite_metrics(const RealSuiteResult& r) {
  if (r.suite == "broad") return {kTotal, kHeading, kInclination};
  return {"final_displacement_m", "path_length_m"};
}

}  // namespace

std::vector<std::string> real_suites() { return {"broad", "xio"}; }

bool is_real_suite(const std::string& name) {
  const auto s = real_suites();
  return std::find(s.begin(), s.end(), name) != s.end();
}

RealSuiteResult run_real_suite(const std::string& suite, const RealSuiteOptions& options) {
  fs::create_directories(options.out);
  if (suite == "broad") return run_broad(options);
  if (suite == "xio") return run_xio(options);
  throw InputError("unknown real-data suite '" + suite + "' (known: broad, xio)");
}

std::string real_suite_table(const RealSuiteResult& r, bool terminal) {
  std::string text;
  std::vector<const char*> metrics = suite_metrics(r);
  if (terminal && metrics.size() > 2) metrics = {metrics.front()};
  for (const char* metric : metrics) {
    const auto [header, rows] = table_rows(r, metric);
    text += fmt::format("\n{} suite, {}:\n", r.suite, metric);
    std::vector<std::size_t> width(header.size(), 0);
    for (std::size_t c = 0; c < header.size(); ++c) {
      width[c] = header[c].size();
      for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
    }
    auto line = [&](const std::vector<std::string>& cells) {
      std::string l = "| ";
      for (std::size_t c = 0; c < cells.size(); ++c)
        l += c == 0 ? fmt::format("{:<{}} | ", cells[c], width[c]) : fmt::format("{:>{}} | ", cells[c], width[c]);
      return l + "\n";
    };
    text += line(header);
    std::string rule = "|";
    for (auto w : width) rule += std::string(w + 2, '-') + "|";
    text += rule + "\n";
    for (const auto& row : rows) text += line(row);
  }
  text += "\nData: " + r.citation + "\n";
  for (const auto& p : r.problems) text += "SELF-CHECK FAILED: " + p + "\n";
  for (const auto& p : r.notes) text += "target missed: " + p + "\n";
  return text;
}

std::string real_results_json(const RealSuiteResult& r) {
  nlohmann::ordered_json j;
  j["suite"] = r.suite;
  j["citation"] = r.citation;
  j["estimators"] = r.estimators;
  j["trials"] = r.trials;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const auto& run : r.runs) {
    nlohmann::ordered_json o{{"trial", run.trial}, {"estimator", run.estimator}};
    if (!run.error.empty()) o["error"] = run.error;
    o["metrics"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : run.metrics) o["metrics"][k] = v;
    runs.push_back(o);
  }
  j["runs"] = runs;
  nlohmann::ordered_json published = nlohmann::ordered_json::object();
  for (const auto& [trial, values] : r.published)
    for (const auto& v : values) published[trial][v.method] = v.metrics;
  j["published"] = published;
  j["self_check_problems"] = r.problems;
  j["targets_missed"] = r.notes;
  return j.dump(2) + "\n";
}

std::string real_report_page(const RealSuiteResult& r) {
  std::string html = fmt::format("<h2>Real recordings: {}</h2>\n<p class=\"note\">Data: {}</p>\n", escape(r.suite), escape(r.citation));
  for (const char* metric : suite_metrics(r)) {
    const auto [header, rows] = table_rows(r, metric);
    html += fmt::format("<h3>{}</h3>\n", metric) + html_table(header, rows);
  }
  for (const auto& p : r.problems) html += "<p><b>Self-check failed:</b> " + escape(p) + "</p>\n";
  for (const auto& p : r.notes) html += "<p><b>Target missed:</b> " + escape(p) + "</p>\n";
  return html + r.html;
}

void write_real_outputs(const RealSuiteResult& result, const fs::path& out) {
  fs::create_directories(out);
  write_file_atomic(out / "results.json", real_results_json(result));
  const std::string table = real_suite_table(result);
  write_file_atomic(out / "table.md", "# navbench " + result.suite + " suite\n" + table);
  write_file_atomic(out / "report.html", "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>navbench " + result.suite +
                                             "</title></head>\n<body>\n" + real_report_page(result) + "</body></html>\n");
}

}  // namespace navbench::realdata
