#include "estimator/recording_driver.h"

#include <algorithm>

#include "common/sample_clock.h"

#include <algorithm>
#include <limits>

#include <cmath>

#include <fmt/format.h>

#include "common/board_datasheet.h"
#include "common/error.h"
#include "common/gnss.h"
#include "common/recording_io.h"

namespace navbench::estimator {

namespace {

std::vector<GnssPosition> read_gnss(const std::filesystem::path& file, const SessionInfo& session, DriverResult& result) {
  std::vector<GnssPosition> fixes;
  if (!std::filesystem::exists(file)) return fixes;
  if (!session.has_origin) throw InputError(file.string(), 0, "", "GNSS needs the ENU origin: recording.json has no 'origin'");
  const NmeaLog log = read_nmea(file);
  const LocalFrame frame(session.origin_lat_deg, session.origin_lon_deg, session.origin_height_m);
  result.gnss_damaged = log.damaged;
  for (const auto& d : log.first_damages) result.gnss_damage += fmt::format("{}:{}: {}\n", file.string(), d.line, d.reason);
  // a receiver's log may run on before and after the board's: fixes outside the recording are
  // set aside and counted (a fix after the end would otherwise be fed at the end as if it were
  // there); when none is inside, the start time is wrong, and that is said
  constexpr double kSlack_s = 1.0;
  long outside = 0;
  for (const auto& f : log.fixes) {
    double t = f.utc_time_of_day_s - session.start_utc_s;
    if (t < -43200.0) t += 86400.0;  // the recording ran over midnight
    if (t < -kSlack_s || t > session.duration_s + kSlack_s) {
      if (outside++ < 20)
        result.gnss_damage += fmt::format("{}: the fix at {:.2f} s UTC of day lies {:.1f} s from the recording's start, outside its "
                                          "{} s: set aside\n", file.string(), f.utc_time_of_day_s, t, session.duration_s);
      continue;
    }
    fixes.push_back({from_seconds(t), frame.to_enu(f.lat_deg, f.lon_deg, f.height_m), f.hdop, f.has_velocity, f.speed_mps, f.course_deg});
  }
  if (!log.fixes.empty() && fixes.empty())
    throw InputError((file.parent_path() / "recording.json").string(), 0, "start_utc_s",
                     fmt::format("none of the {} fixes in {} falls inside the recording ({} s from start_utc_s = {} s): the "
                                 "start time or the receiver's log is wrong",
                                 log.fixes.size(), file.string(), session.duration_s, session.start_utc_s));
  result.gnss_damaged += outside;
  result.gnss_fixes = static_cast<long>(fixes.size());
  std::sort(fixes.begin(), fixes.end(), [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
  return fixes;
}

// The log has no timestamps, so its length must agree with the stated duration at the
// board's rate: a log cut short (or run on) would otherwise be read as a slower (or faster)
// board without a word. 2 % covers every clock error the presets model.
void check_sample_count(std::size_t slots, const SessionInfo& session, const BoardDatasheet& sheet, const std::filesystem::path& dir) {
  if (slots == 0) return;  // the estimators say that the log holds no sample
  const double rate_hz = static_cast<double>(slots) / session.duration_s;
  if (std::abs(rate_hz / sheet.sample_rate_hz - 1.0) > kSampleRateTolerance)
    throw InputError((dir / "board.log").string(), 0, "",
                     fmt::format("{} samples over the {} s that recording.json states make {:.3f} Hz, but the {} board samples at "
                                 "{} Hz: the log is cut or joined, or the duration is wrong",
                                 slots, session.duration_s, rate_hz, session.board, sheet.sample_rate_hz));
}

}  // namespace

DriverResult run_on_recording(Estimator& estimator, const std::filesystem::path& dir, const ProgressReport& progress) {
  const SessionInfo session = read_session_info(dir / "recording.json");
  const BoardDatasheet sheet = load_board_datasheet_by_name(session.board);
  std::vector<ReferencePoint> references;
  if (std::filesystem::exists(dir / "reference_points.csv")) references = read_reference_points(dir / "reference_points.csv");
  std::sort(references.begin(), references.end(), [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
  for (const auto& r : references)
    if (to_seconds(r.t_ns) > session.duration_s + 1e-6)
      throw InputError((dir / "reference_points.csv").string(), 0, "t_s",
                       fmt::format("a reference point at t = {:.3f} s lies after the end of the recording ({} s, recording.json)",
                                   to_seconds(r.t_ns), session.duration_s));

  DriverResult result;
  const std::vector<GnssPosition> gnss = read_gnss(dir / "gnss.nmea", session, result);

  estimator.start(sheet, session);
  BoardLogReader reader(dir / "board.log", sheet.adc.bits);
  // the time of slot k on the log's one clock, to interleave the reference points and fixes
  const std::size_t slots = count_board_log_slots(dir / "board.log");
  check_sample_count(slots, session, sheet, dir);
  const SampleClock clock(session.duration_s, std::max<std::size_t>(slots, 1));  // no slot: the loop below does not run
  std::size_t next_reference = 0, next_fix = 0;
  auto feed_until = [&](TimeNs t_ns) {
    while (next_reference < references.size() && references[next_reference].t_ns <= t_ns)
      estimator.feed_reference(references[next_reference++]);
    while (next_fix < gnss.size() && gnss[next_fix].t_ns <= t_ns) estimator.feed_gnss(gnss[next_fix++]);
  };
  const auto log_bytes = static_cast<double>(std::max<std::uintmax_t>(1, std::filesystem::file_size(dir / "board.log")));
  auto report_reading = [&] {
    if (progress) progress("reading board.log", std::min(1.0, static_cast<double>(reader.bytes_read()) / log_bytes));
  };
  report_reading();
  long k = 0;
  while (auto slot = reader.next()) {
    feed_until(clock.sample_time_ns(static_cast<std::size_t>(k)));
    ++k;
    estimator.feed_sample(*slot);
    if (k % 65536 == 0) report_reading();
  }
  feed_until(std::numeric_limits<TimeNs>::max());
  if (reader.report().samples == 0)  // said here, where the file is known, not by the estimator
    throw InputError((dir / "board.log").string(), 0, "",
                     fmt::format("holds no valid sample ({} lines, {} of them damaged)", reader.report().lines_read, reader.report().damaged));
  if (progress) progress("reading board.log", 1.0);
  if (progress) progress("estimating", 0.0);
  result.estimate = estimator.finish();
  result.log_report = reader.report();
  return result;
}

}  // namespace navbench::estimator
