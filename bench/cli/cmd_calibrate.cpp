// navbench calibrate gyro|mag|temperature and navbench study gyro-angle: the seed's chapter 4.
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/cli/commands.h"
#include "bench/pipeline.h"
#include "bench/svg_plot.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_file.h"
#include "estimator/mag_calibration.h"
#include "estimator/static_calibration.h"
#include "bench/scenario.h"

namespace navbench::cli {
namespace {

constexpr LogColumn kGyro[3] = {LogColumn::kGyroX, LogColumn::kGyroY, LogColumn::kGyroZ};
constexpr LogColumn kAccel[3] = {LogColumn::kAccelX, LogColumn::kAccelY, LogColumn::kAccelZ};
constexpr const char* kAxes[3] = {"x", "y", "z"};

BoardLog read_log_reporting(const std::string& file, int bits = 12) {
  BoardLog log = read_board_log(file, bits);
  if (log.report.damaged > 0) std::cerr << fmt::format("{}: {} damaged lines skipped:\n{}", file, log.report.damaged, describe_damage(file, log.report));
  if (log.report.samples == 0)  // a mean of nothing would print NaN offsets and exit 0
    throw InputError(file, 0, "", fmt::format("holds no valid sample ({} lines, {} of them damaged)", log.report.lines_read, log.report.damaged));
  return log;
}

void write_json(const std::string& file, const nlohmann::ordered_json& j) {
  if (file.empty()) return;
  write_file_atomic(file, j.dump(2) + "\n");
  std::cout << "written: " << file << "\n";
}

int calibrate_mag(const std::string& file, const std::string& board, double field_uT, const std::string& out) {
  const BoardDatasheet sheet = load_board_datasheet_by_name(board);
  const BoardLog log = read_log_reporting(file, sheet.adc.bits);
  std::vector<Vec3> counts;
  for (const auto& slot : log.slots)
    if (slot.valid)
      counts.emplace_back(slot.sample[LogColumn::kMagX], slot.sample[LogColumn::kMagY], slot.sample[LogColumn::kMagZ]);
  const auto seed = estimator::seed_min_max_offsets(counts);
  const auto fit = estimator::fit_ellipsoid(counts, field_uT);
  std::cout << fmt::format("{:<5} {:>12} {:>12} {:>9} {:>12}   ({} samples)\n", "axis", "min/max", "ellipsoid", "+-", "datasheet",
                           counts.size());
  nlohmann::ordered_json j;
  for (int a = 0; a < 3; ++a) {
    std::cout << fmt::format("{:<5} {:>12.3f} {:>12.3f} {:>9.3f} {:>12.3f}\n", kAxes[a], seed.offset_counts[a], fit.offset_counts[a],
                             fit.offset_sigma_counts[a], sheet.mag.zero_counts[a]);
    j["min_max_offset_counts"][kAxes[a]] = seed.offset_counts[a];
    j["hard_iron_offset_counts"][kAxes[a]] = {{"value", fit.offset_counts[a]}, {"sigma", fit.offset_sigma_counts[a]}};
  }
  const std::string unit = field_uT > 0 ? "uT" : "counts";
  std::cout << fmt::format("soft iron W (b = W (m - o), {} per count):\n", unit);
  for (int r = 0; r < 3; ++r) {
    std::cout << fmt::format("  {:>12.6f} {:>12.6f} {:>12.6f}\n", fit.soft_iron(r, 0), fit.soft_iron(r, 1), fit.soft_iron(r, 2));
    j["soft_iron"].push_back({fit.soft_iron(r, 0), fit.soft_iron(r, 1), fit.soft_iron(r, 2)});
  }
  std::cout << fmt::format("field {:.4g} {}, ellipsoid axis ratio {:.4f}, |b| residual {:.3f} % RMS\n", fit.field_magnitude, unit,
                           fit.axis_ratio, 100 * fit.residual_rel);
  j["field_magnitude"] = fit.field_magnitude;
  j["field_unit"] = unit;
  j["axis_ratio"] = fit.axis_ratio;
  j["residual_rel"] = fit.residual_rel;
  write_json(out, j);
  return 0;
}

}  // namespace

void add_calibrate(CLI::App& app, Action& action) {
  struct Options {
    std::string log, indoor, outdoor, board = "thesis2006", out;
    double field_uT = 0.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("calibrate", "The seed's calibrations on board logs (chapter 4)");
  sub->require_subcommand(1);
  CLI::App* gyro = sub->add_subcommand("gyro", "Gyro offsets from a recording at rest (Table 4.6 procedure)");
  gyro->add_option("--log", opt->log, "board log recorded at rest")->required()->check(CLI::ExistingFile);
  gyro->add_option("--board", opt->board, "board preset (temperature model)");
  gyro->add_option("--out", opt->out, "write the offsets to this JSON file");
  gyro->callback([opt, &action] {
    action = [opt] {
      const BoardDatasheet sheet = load_board_datasheet_by_name(opt->board);
      const BoardLog log = read_log_reporting(opt->log, sheet.adc.bits);
      nlohmann::ordered_json j;
      std::cout << fmt::format("{:<5} {:>14} {:>10}   ({} samples, temperature-corrected)\n", "axis", "offset", "+-", log.report.samples);
      for (int a = 0; a < 3; ++a) {
        const auto m = estimator::channel_mean(log, kGyro[a], &sheet.gyro);
        std::cout << fmt::format("{:<5} {:>14.4f} {:>10.4f}\n", kAxes[a], m.counts, m.sigma_counts);
        j["gyro_offset_counts"][kAxes[a]] = {{"value", m.counts}, {"sigma", m.sigma_counts}};
      }
      write_json(opt->out, j);
      return 0;
    };
  });
  CLI::App* mag = sub->add_subcommand("mag", "Magnetometer offsets (eq 4.13, min/max) and hard and soft iron (ellipsoid fit)");
  mag->add_option("--log", opt->log, "board log of the board turned through all orientations")->required()->check(CLI::ExistingFile);
  mag->add_option("--board", opt->board, "board preset (its datasheet offsets are shown beside)");
  mag->add_option("--field-uT", opt->field_uT, "field magnitude to scale the soft-iron matrix to (uT); 0 = counts")->check(non_negative_number());
  mag->add_option("--out", opt->out, "write the calibration to this JSON file");
  mag->callback([opt, &action] { action = [opt] { return calibrate_mag(opt->log, opt->board, opt->field_uT, opt->out); }; });
  CLI::App* temperature = sub->add_subcommand("temperature", "Temperature coefficients from two recordings at rest (eq 4.8-4.11, 4.19-4.20)");
  temperature->add_option("--indoor", opt->indoor, "board log at rest, first temperature")->required()->check(CLI::ExistingFile);
  temperature->add_option("--outdoor", opt->outdoor, "board log at rest, second temperature")->required()->check(CLI::ExistingFile);
  temperature->add_option("--board", opt->board, "board preset (calibration temperature T_cal)");
  temperature->add_option("--out", opt->out, "write the coefficients to this JSON file");
  temperature->callback([opt, &action] {
    action = [opt] {
      const BoardDatasheet sheet = load_board_datasheet_by_name(opt->board);
      const BoardLog indoor = read_log_reporting(opt->indoor), outdoor = read_log_reporting(opt->outdoor);
      const auto t1 = estimator::channel_mean(indoor, LogColumn::kTemperature), t2 = estimator::channel_mean(outdoor, LogColumn::kTemperature);
      std::cout << fmt::format("temperature: {:.4f} counts ({:.2f} degC) and {:.4f} counts ({:.2f} degC)\n", t1.counts,
                               sheet.temperature_counts_to_degC(t1.counts), t2.counts, sheet.temperature_counts_to_degC(t2.counts));
      nlohmann::ordered_json j;
      for (const auto& [name, columns, triad] : {std::tuple{"accel", kAccel, &sheet.accel}, std::tuple{"gyro", kGyro, &sheet.gyro}}) {
        for (int a = 0; a < 3; ++a) {
          const auto c = estimator::temperature_coefficient(estimator::channel_mean(indoor, columns[a]), t1,
                                                            estimator::channel_mean(outdoor, columns[a]), t2, triad->temp_cal_counts);
          std::cout << fmt::format("{} {}: {:.6e} +- {:.1e} per count (datasheet {:.6e})\n", name, kAxes[a], c.per_count, c.sigma,
                                   triad->temp_coeff_per_count);
          j[name][kAxes[a]] = {{"temp_coeff_per_count", c.per_count}, {"sigma", c.sigma}};
        }
      }
      write_json(opt->out, j);
      return 0;
    };
  });
}

void add_study(CLI::App& app, Action& action) {
  struct Options {
    std::uint64_t seed = 1;
    std::string out = "study-gyro-angle";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("study", "Studies from the seed");
  sub->require_subcommand(1);
  add_disturbance_study(*sub, action);
  CLI::App* gyro = sub->add_subcommand("gyro-angle", "The seed's Table 4.8: a 90 deg turn recorded for 20 s and 40 s, double vs single integration");
  gyro->add_option("--seed", opt->seed, "seed of the simulated recordings")->check(seed_validator());
  gyro->add_option("--out", opt->out, "output directory (recordings, study.json, study.svg)");
  gyro->callback([opt, &action] {
    action = [opt] {
      const std::filesystem::path out(opt->out);
      auto simulate = [&](const std::string& name) {
        const auto dir = out / name;
        bench::simulate_to_dir(bench::load_scenario("study/" + name), opt->seed, dir);
        return bench::simulation_dirs(dir).recording;
      };
      const auto calibration_dir = simulate("gyro_static_calibration");
      const BoardDatasheet sheet = load_board_datasheet_by_name("thesis2006");
      const auto offset = estimator::channel_mean(read_board_log(calibration_dir / "board.log"), LogColumn::kGyroZ, &sheet.gyro);
      std::cout << fmt::format("gyro z offset from the 30 s calibration recording: {:.4f} +- {:.4f} counts\n\n", offset.counts,
                               offset.sigma_counts);
      // the study reads the answer key (it is a study of the method, not an estimator): the
      // zero each recording really had, so it can say how much of the seed's angle came from
      // the offset moving between the calibration and the turn (Table 4.6 against 4.7)
      auto true_zero = [&](const std::string& name) {
        const auto meta = read_json_file(bench::simulation_dirs(out / name).answer / "meta.json");
        return meta.at("answer_key").at("gyro").at("zero_counts").at(2).get<double>();
      };
      const double calibration_zero = true_zero("gyro_static_calibration");
      std::cout << fmt::format("{:<15} {:>12} {:>12} {:>13} {:>13} {:>12} {:>14} {:>12}\n", "recording", "single (deg)", "double (deg)",
                               "offset moved", "double, true", "from offset", "offset for 90", "single, own");
      std::cout << fmt::format("{:<15} {:>12} {:>12} {:>13} {:>13} {:>12} {:>14} {:>12}\n", "", "", "(seed)", "(counts)", "zero (deg)",
                               "move (deg)", "deg (counts)", "zero (deg)");
      nlohmann::ordered_json j = {{"offset_counts", offset.counts}, {"offset_sigma_counts", offset.sigma_counts},
                                  {"calibration_true_zero_counts", calibration_zero}};
      bench::Plot plot{"Gyro angle of a 90 deg turn: single vs the seed's double integration", "time (s)", "angle (deg)", {}, {}};
      std::size_t colour = 1;
      for (const char* name : {"gyro_turn_20s", "gyro_turn_40s"}) {
        const auto dir = simulate(name);
        const auto scenario = bench::load_scenario(std::string("study/") + name);
        const BoardLog log = read_board_log(dir / "board.log");
        const auto angle = estimator::gyro_turn_angle(log, LogColumn::kGyroZ, scenario.duration_s, offset.counts, sheet);
        const double turn_zero = true_zero(name);
        const auto with_true_zero = estimator::gyro_turn_angle(log, LogColumn::kGyroZ, scenario.duration_s, turn_zero, sheet);
        const double from_move = angle.seed_double_deg - with_true_zero.seed_double_deg;
        // the fix: the zero from this recording's own rest before the turn (its first 10 s)
        BoardLog rest = log;
        rest.slots.resize(std::min(rest.slots.size(), static_cast<std::size_t>(10.0 * static_cast<double>(log.slots.size()) / scenario.duration_s)));
        const auto own_zero = estimator::channel_mean(rest, LogColumn::kGyroZ, &sheet.gyro);
        const auto with_own_zero = estimator::gyro_turn_angle(log, LogColumn::kGyroZ, scenario.duration_s, own_zero.counts, sheet);
        std::cout << fmt::format("{:<15} {:>12.2f} {:>12.2f} {:>13.3f} {:>13.2f} {:>12.2f} {:>14.4f} {:>12.2f}\n", name, angle.single_deg,
                                 angle.seed_double_deg, turn_zero - calibration_zero, with_true_zero.seed_double_deg, from_move,
                                 angle.offset_for_90_counts, with_own_zero.single_deg);
        j["recordings"][name] = {{"duration_s", scenario.duration_s}, {"single_integration_deg", angle.single_deg},
                                 {"seed_double_integration_deg", angle.seed_double_deg},
                                 {"offset_for_90_deg_counts", angle.offset_for_90_counts},
                                 {"true_zero_counts", turn_zero},
                                 {"offset_moved_counts", turn_zero - calibration_zero},
                                 {"seed_double_with_true_zero_deg", with_true_zero.seed_double_deg},
                                 {"seed_double_from_offset_move_deg", from_move},
                                 {"own_zero_counts", own_zero.counts},
                                 {"single_integration_own_zero_deg", with_own_zero.single_deg}};
        plot.series.push_back({std::string(name) + " single", angle.t_s, angle.single_path_deg, bench::palette(colour)});
        plot.series.push_back({std::string(name) + " seed double", angle.t_s, angle.seed_path_deg, bench::palette(colour), true});
        ++colour;
      }
      write_file_atomic(out / "study.json", j.dump(2) + "\n");
      write_file_atomic(out / "study.svg", bench::svg_plot(plot));
      std::cout << fmt::format("\nThe seed (Table 4.8): 413.09 deg (20 s) and 600.48 deg (40 s) by double integration; its gyro z zero\n"
                               "moved 1.69 counts between Table 4.6 and 4.7. 'offset moved': the turn recording's true zero minus\n"
                               "the calibration recording's (one board, a new power-up); 'from offset move': the part of the\n"
                               "double integral that the move causes; 'single, own zero': the rate integrated with the zero of the\n"
                               "recording's own first 10 s at rest (the fix).\n"
                               "written: {}, {}\n", (out / "study.json").string(), (out / "study.svg").string());
      return 0;
    };
  });
}

}  // namespace navbench::cli
