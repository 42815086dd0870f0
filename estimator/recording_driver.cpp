#include "estimator/recording_driver.h"

#include <algorithm>

#include "common/board_datasheet.h"
#include "common/recording_io.h"

namespace navbench::estimator {

DriverResult run_on_recording(Estimator& estimator, const std::filesystem::path& dir) {
  const SessionInfo session = read_session_info(dir / "recording.json");
  const BoardDatasheet sheet = load_board_datasheet_by_name(session.board);
  std::vector<ReferencePoint> references;
  if (std::filesystem::exists(dir / "reference_points.csv")) references = read_reference_points(dir / "reference_points.csv");
  std::sort(references.begin(), references.end(), [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });

  estimator.start(sheet, session);
  BoardLogReader reader(dir / "board.log");
  // nominal time of slot k, to interleave the reference points in time order
  const double period_s = 1.0 / sheet.sample_rate_hz;
  std::size_t next_reference = 0;
  long k = 0;
  while (auto slot = reader.next()) {
    const TimeNs t_ns = from_seconds((static_cast<double>(k++) + 0.5) * period_s);
    while (next_reference < references.size() && references[next_reference].t_ns <= t_ns)
      estimator.feed_reference(references[next_reference++]);
    estimator.feed_sample(*slot);
  }
  while (next_reference < references.size()) estimator.feed_reference(references[next_reference++]);
  return {estimator.finish(), reader.report()};
}

}  // namespace navbench::estimator
