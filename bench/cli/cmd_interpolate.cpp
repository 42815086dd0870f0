// The seed's own call (Listing 5.2):
//   weg = interpolationparallela('aufnahme', 38, [0,0,0], [0,0,0], [0,0,0], [10,1,1], 16, 10)
// as `navbench interpolate --log F --duration 38 --v0 0,0,0 --start 0,0,0 --end 0,0,0
//   --ref 10,1,1 --ref-time 16 --smooth 10`.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "common/board_datasheet.h"
#include "common/board_log.h"
#include "common/track_io.h"
#include "estimator/thesis_parallel_double.h"

namespace navbench::cli {

void add_interpolate(CLI::App& app, Action& action) {
  struct Options {
    std::string log, v0, start, end, ref, out, board = "thesis2006";
    double duration_s = 0, ref_time_s = 0;
    int smooth = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("interpolate", "The seed's interpolation call (Listing 5.2): parallel board, double integration");
  sub->add_option("--log", opt->log, "board log file")->required()->check(CLI::ExistingFile);
  sub->add_option("--duration", opt->duration_s, "duration of the recording (s)")->required()->check(positive_number());
  sub->add_option("--v0", opt->v0, "start velocity X,Y,Z (m/s)")->required();
  sub->add_option("--start", opt->start, "start point X,Y,Z (m)")->required();
  sub->add_option("--end", opt->end, "end point X,Y,Z (m)")->required();
  sub->add_option("--ref", opt->ref, "reference point X,Y,Z (m)")->required();
  sub->add_option("--ref-time", opt->ref_time_s, "time the reference point was reached (s)")->required()->check(non_negative_number());
  sub->add_option("--smooth", opt->smooth, "the seed's smooth size (samples)")->required()->check(CLI::Range(1, 100000));
  sub->add_option("--board", opt->board, "board preset whose datasheet applies");
  sub->add_option("--out", opt->out, "write the path here (CSV: t_s, p_e_m, p_n_m, p_u_m)");
  sub->callback([opt, &action] {
    const Vec3 v0 = parse_vec3(opt->v0, "--v0"), start = parse_vec3(opt->start, "--start"),
               end = parse_vec3(opt->end, "--end"), ref = parse_vec3(opt->ref, "--ref");
    if (opt->ref_time_s > opt->duration_s) throw CLI::ValidationError("--ref-time", "after the end of the recording");
    action = [opt, v0, start, end, ref] {
      const BoardDatasheet sheet = load_board_datasheet_by_name(opt->board);
      estimator::ThesisParallelDoubleOptions options;
      options.smooth = opt->smooth;
      options.known_positions_in_board_frame = true;  // the seed's call gives them in the board's frame
      estimator::ThesisParallelDouble method(options);
      SessionInfo session;
      session.board = opt->board;
      session.duration_s = opt->duration_s;
      session.v0_n = v0;
      method.start(sheet, session);
      BoardLogReader reader(opt->log);
      while (auto slot = reader.next()) method.feed_sample(*slot);
      if (reader.report().damaged > 0)
        std::cerr << fmt::format("{}: {} damaged lines (time slots kept):\n{}", opt->log, reader.report().damaged,
                                 describe_damage(opt->log, reader.report()));
      // the seed's three points are exact
      method.feed_reference({0, start, 0.0});
      method.feed_reference({from_seconds(opt->ref_time_s), ref, 0.0});
      method.feed_reference({from_seconds(opt->duration_s), end, 0.0});
      const auto estimate = method.finish();
      std::cout << fmt::format("{} samples, smooth size {}\n", reader.report().samples, opt->smooth);
      std::cout << fmt::format("{:<4} {:>22} {:>16} {:>12}\n", "axis", "scale (m/s^2/count)", "offset (counts)", "+- (counts)");
      const estimator::TriadCalibration& c = *estimate.calibration.accel;
      for (int a = 0; a < 3; ++a)
        std::cout << fmt::format("{:<4} {:>22.8f} {:>16.4f} {:>12.4f}\n", "xyz"[a], c.scale_si_per_count[a], c.bias_counts[a],
                                 c.bias_sigma_counts[a]);
      const Track& path = *estimate.smoothed;
      const auto& last = path.samples.back();
      std::cout << fmt::format("path: {} points, ends at ({:.3f}, {:.3f}, {:.3f}) m\n", path.samples.size(), last.p_n.x(),
                               last.p_n.y(), last.p_n.z());
      if (!opt->out.empty()) {
        write_track_csv(opt->out, path);
        std::cout << "path written to " << opt->out << "\n";
      }
      return 0;
    };
  });
}

}  // namespace navbench::cli
