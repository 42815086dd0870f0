// navbench allan: overlapping Allan deviation of every inertial and magnetic channel of a
// static board log, with the fitted white noise, bias instability and random walk, as JSON
// and a log-log plot.
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/allan.h"
#include "bench/cli/commands.h"
#include "bench/svg_plot.h"
#include "common/atomic_file.h"
#include "common/board_datasheet.h"
#include "common/board_log.h"

namespace navbench::cli {
namespace {

struct Channel {
  const char* name;
  LogColumn column;
  int axis;
  const char* unit;
};

constexpr Channel kChannels[] = {
    {"accel_x", LogColumn::kAccelX, 0, "g"},     {"accel_y", LogColumn::kAccelY, 1, "g"},
    {"accel_z", LogColumn::kAccelZ, 2, "g"},     {"gyro_x", LogColumn::kGyroX, 0, "deg/s"},
    {"gyro_y", LogColumn::kGyroY, 1, "deg/s"},   {"gyro_z", LogColumn::kGyroZ, 2, "deg/s"},
    {"mag_x", LogColumn::kMagX, 0, "uT"},        {"mag_y", LogColumn::kMagY, 1, "uT"},
    {"mag_z", LogColumn::kMagZ, 2, "uT"}};

const TriadDatasheet& triad_of(const BoardDatasheet& sheet, const Channel& c) {
  const std::string name = c.name;
  if (name.rfind("accel", 0) == 0) return sheet.accel;
  if (name.rfind("gyro", 0) == 0) return sheet.gyro;
  return sheet.mag;
}

int allan(const std::string& file, const std::string& board, const std::string& out_dir) {
  const BoardDatasheet sheet = load_board_datasheet_by_name(board);
  const BoardLog log = read_board_log(file, sheet.adc.bits);
  if (log.report.damaged > 0) std::cerr << fmt::format("{}: {} damaged lines (held at the previous sample)\n", file, log.report.damaged);
  const double dt = 1.0 / sheet.sample_rate_hz;
  nlohmann::ordered_json j;
  j["log"] = file;
  j["board"] = board;
  j["samples"] = log.slots.size();
  j["duration_s"] = static_cast<double>(log.slots.size()) * dt;
  std::vector<bench::Plot> plots;
  std::cout << fmt::format("{:<8} {:>14} {:>14} {:>14}  unit ({} samples, {:.0f} s)\n", "channel", "white N", "bias B", "walk K",
                           log.slots.size(), static_cast<double>(log.slots.size()) * dt);
  for (std::size_t ci = 0; ci < std::size(kChannels); ++ci) {
    const Channel& c = kChannels[ci];
    const TriadDatasheet& t = triad_of(sheet, c);
    std::vector<double> rate;
    rate.reserve(log.slots.size());
    double last = 0;
    for (const auto& slot : log.slots) {
      if (slot.valid) last = t.to_unit(slot.sample[c.column], c.axis);
      rate.push_back(last);
    }
    const auto points = bench::overlapping_allan(rate, dt);
    const auto fit = bench::fit_allan(points);
    std::cout << fmt::format("{:<8} {:>14.4g} {:>14.4g} {:>14.4g}  {}\n", c.name, fit.white, fit.bias_instability, fit.random_walk, c.unit);
    nlohmann::ordered_json ch = {{"unit", c.unit},
                                 {"white_per_sqrt_hz", fit.white},
                                 {"bias_instability", fit.bias_instability},
                                 {"random_walk_per_sqrt_s", fit.random_walk}};
    bench::Series measured{"measured", {}, {}, bench::palette(0)}, model{"fit", {}, {}, bench::palette(1), true};
    for (const auto& p : points) {
      ch["tau_s"].push_back(p.tau_s);
      ch["adev"].push_back(p.adev);
      measured.x.push_back(std::log10(p.tau_s));
      measured.y.push_back(std::log10(p.adev));
      model.x.push_back(std::log10(p.tau_s));
      model.y.push_back(std::log10(fit.model_adev(p.tau_s)));
    }
    j["channels"][c.name] = ch;
    plots.push_back({fmt::format("{} Allan deviation", c.name), "log10 tau (s)", fmt::format("log10 ADEV ({})", c.unit),
                     {measured, model}, {}, false, 420, 300});
  }
  const std::filesystem::path dir(out_dir);
  write_file_atomic(dir / "allan.json", j.dump(2) + "\n");
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1290\" height=\"930\">\n";
  for (std::size_t i = 0; i < plots.size(); ++i)
    svg += fmt::format("<g transform=\"translate({},{})\">", 430 * (i % 3), 310 * (i / 3)) + bench::svg_plot(plots[i]) + "</g>\n";
  write_file_atomic(dir / "allan.svg", svg + "</svg>\n");
  std::cout << "written: " << (dir / "allan.json").string() << ", " << (dir / "allan.svg").string() << "\n";
  return 0;
}

}  // namespace

void add_allan(CLI::App& app, Action& action) {
  struct Options {
    std::string log, board = "thesis2006", out = ".";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("allan", "Allan deviation of a static board log, with white noise, bias instability and random walk");
  sub->add_option("--log", opt->log, "board log recorded at rest")->required()->check(CLI::ExistingFile);
  sub->add_option("--board", opt->board, "board preset (sample rate and counts per unit)");
  sub->add_option("--out", opt->out, "directory for allan.json and allan.svg")->required();
  sub->callback([opt, &action] { action = [opt] { return allan(opt->log, opt->board, opt->out); }; });
}

}  // namespace navbench::cli
