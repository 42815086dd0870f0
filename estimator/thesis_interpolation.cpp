#include "estimator/thesis_interpolation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "common/frames.h"
#include "common/sample_clock.h"
#include "common/normal_gravity.h"
#include "estimator/board_readings.h"
#include "estimator/known_positions.h"
#include "estimator/magnetometer_angles.h"

namespace navbench::estimator {
namespace {

// The seed's attitude: the change of the eq 4.14-4.17 angles since the start, into eq 2.4.
std::vector<Quat> seed_angle_attitudes(const BoardReadings& readings, const CountRows& rows) {
  const SeedAngles start = seed_magnetometer_angles(readings.b_b(rows.front()));
  std::vector<Quat> out;
  out.reserve(rows.size());
  for (const auto& row : rows) {
    const SeedAngles a = seed_magnetometer_angles(readings.b_b(row));
    out.emplace_back(seed_rotation((a.alpha_deg - start.alpha_deg) * kRadPerDeg, (a.beta_deg - start.beta_deg) * kRadPerDeg,
                                   (a.gamma_deg - start.gamma_deg) * kRadPerDeg));
  }
  return out;
}

std::vector<Quat> filter_attitudes(const BoardReadings& readings, const CountRows& rows, std::size_t static_n,
                                   double dt_s, AttitudeFilterGains gains) {
  const StaticMeans at_rest = static_means(readings, rows, static_n);
  AttitudeFilter filter(at_rest.f_b, at_rest.b_b, readings.omega_b(rows.front()), gains);
  std::vector<Quat> out;
  out.reserve(rows.size());
  for (const auto& row : rows) {
    // the attitude over the sample interval: its start and end averaged
    const Quat before = filter.q_nb();
    const Vec3 b = readings.b_b(row);
    filter.update(readings.omega_b(row), readings.f_b(row), std::nullopt, dt_s, &b);
    out.push_back(before.slerp(0.5, filter.q_nb()));
  }
  return out;
}

// A parallel board's offsets hold the mean gravity projection (q carries gravity); a free
// board's gravity is its own unknown.
void fill_calibration(const InterpolationSolution& solution, bool free_board, Estimate& estimate) {
  estimate.calibration.accel = accel_calibration(solution.axes, free_board ? BiasDatum::kZeroInput : BiasDatum::kMeanInput);
  if (free_board) {
    estimate.calibration.gravity_n_mps2 = solution.gravity_n;
    estimate.calibration.gravity_sigma_n_mps2 = solution.gravity_sigma_n;
  }
  Diagnostics& d = estimate.diagnostics;
  d.condition = solution.condition;
  d.iterations = solution.iterations;
  d.converged = solution.converged;
  d.worst_misfit_m = solution.worst_misfit_m;
  d.cost = solution.cost;
}

// The parallel board's offset prior: what it reads at rest at the start (q carries gravity).
Vec3 static_mean_q(const InterpolationProblem& pb, std::size_t static_n) {
  Vec3 mean = Vec3::Zero();
  for (std::size_t k = 0; k < static_n; ++k) mean += pb.counts[k] - pb.nominal_offset_counts;
  return pb.nominal_scale.cwiseProduct(mean / static_cast<double>(static_n));
}

}  // namespace

ThesisInterpolation::ThesisInterpolation(std::string name, bool free_board, Integration integration,
                                         ThesisInterpolationOptions options)
    : name_(std::move(name)), free_board_(free_board), integration_(integration), options_(std::move(options)) {
  if (options_.attitude != "filter" && options_.attitude != "seed-angles")
    throw InputError(fmt::format("{}: attitude '{}' is not one of 'filter', 'seed-angles'", name_, options_.attitude));
  if (!(options_.travel_axis_b.norm() > 0)) throw InputError(fmt::format("{}: travel_axis_b must not be zero", name_));
  options_.travel_axis_b.normalize();
}

void ThesisInterpolation::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

void ThesisInterpolation::feed_gnss(const GnssPosition& fix) {
  if (options_.gnss_fixes) gnss_.push_back({fix.t_ns, fix.p_n, options_.gnss_sigma_m});
}

double ThesisInterpolation::heading_of_start(const KnownPositions& known, const StaticMeans& at_rest) const {
  const double magnetic = start_heading_rad(at_rest.f_b, at_rest.b_b, session_, free_board_);
  if (free_board_ || integration_ != Integration::kSingle) return magnetic;
  // A parallel board integrated singly moves only along its travel axis, so its model puts
  // every fix on one line from the start: the direction to the best-placed fix (distance
  // over sigma) is the heading, far better than the magnetometer's degree or two, which
  // this model cannot absorb (it fails the misfit check instead).
  const ReferencePoint* best = nullptr;
  double best_ratio = 0.0;
  for (const auto& fix : known.fixes) {
    const double ratio = (fix.p_n - known.start_n).head<2>().norm() / std::max(fix.sigma_m, 1e-3);
    if (ratio > best_ratio) best_ratio = ratio, best = &fix;
  }
  if (!best || best_ratio < options_.geometry_heading_min_ratio) return magnetic;
  const Vec3 to_fix = best->p_n - known.start_n;
  const double axis_in_board = std::atan2(options_.travel_axis_b.y(), options_.travel_axis_b.x());
  return std::remainder(std::atan2(to_fix.y(), to_fix.x()) - axis_in_board, 2.0 * std::numbers::pi);
}

namespace {

// Puts the known positions and v0 into the start frame of this heading.
StartFrame pose_problem(InterpolationProblem& pb, const KnownPositions& known, const SessionInfo& session, double heading_rad) {
  const StartFrame frame(known.start_n, heading_rad);
  pb.v0_n = frame.vector_to_start(session.v0_n);
  pb.start_n = known.start_n;
  pb.fixes = in_start_frame(known, frame).fixes;
  return frame;
}

struct Minimum {
  double x, cost;
};

// Minimises f over [a, b] by golden sections down to `tolerance` (f unimodal there).
template <class F> Minimum golden_minimum(F&& f, double a, double b, double tolerance) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a), fc = f(c), fd = f(d);
  while (b - a > tolerance) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a), fd = f(d);
    }
  }
  return fc < fd ? Minimum{c, fc} : Minimum{d, fd};
}

}  // namespace

// The start heading the known positions fit best, near the magnetometer's: the fit's cost
// (fixes and priors, chi^2) plus the compass prior, on a grid over +-heading_search_deg and
// then refined by golden sections around the grid's best point. Turning the start frame
// turns the whole path about the start; the free board's calibration (per-axis scale and
// offset, gravity near up) cannot turn it, so the heading is observable from any fix that
// lies away from the start. With none, the prior keeps the magnetometer's heading.
double ThesisInterpolation::searched_heading(InterpolationProblem& pb, const KnownPositions& known, double compass_rad) const {
  const double sigma = options_.heading_sigma_deg * kRadPerDeg, half_width = options_.heading_search_deg * kRadPerDeg;
  // fitted by double integration for either method (fit_interpolation): one pass over the
  // recording per heading, where single integration's descent costs a pass per step
  auto cost = [&](double offset) {
    pose_problem(pb, known, session_, compass_rad + offset);
    const double c = fit_interpolation(pb, options_.solver).cost + (offset / sigma) * (offset / sigma);
    return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
  };
  constexpr int kGrid = 12;  // grid steps over the search width
  const double step = 2.0 * half_width / kGrid;
  Minimum best{0.0, cost(0.0)};
  for (int i = 0; i <= kGrid; ++i) {
    const double offset = -half_width + i * step;
    if (const double c = cost(offset); c < best.cost) best = {offset, c};
  }
  const Minimum refined = golden_minimum(cost, best.x - step, best.x + step, 0.02 * kRadPerDeg);
  return compass_rad + (refined.cost < best.cost ? refined.x : best.x);
}

std::vector<Quat> ThesisInterpolation::attitudes(const CountRows& rows, double dt_s, std::size_t static_n) const {
  const BoardReadings readings(sheet_, static_gyro_zero(sheet_, rows, static_n));
  if (options_.attitude == "seed-angles") return seed_angle_attitudes(readings, rows);
  return filter_attitudes(readings, rows, static_n, dt_s, {options_.tilt_time_s, 1.0, options_.field_time_s});
}

Estimate ThesisInterpolation::finish() {
  if (!samples_.any_valid()) throw SolveError(fmt::format("{}: the board log holds no valid sample", name_));
  CountRows averaged;
  const CountRows& rows = seed_block_average(samples_.rows(), options_.smooth, averaged);
  InterpolationProblem pb;
  // the log has no timestamps: dt = duration / number of samples (Listing B.4)
  pb.dt_s = SampleClock(session_.duration_s, samples_.rows().size()).dt_s() * options_.smooth;
  pb.free_board = free_board_;
  pb.integration = integration_;
  pb.travel_axis_b = options_.travel_axis_b;
  pb.nominal_offset_counts = sheet_.accel.zero_counts;
  pb.nominal_scale = sheet_.accel.axis_sign / sheet_.accel_counts_per_mps2();
  pb.gravity_mps2 = session_.has_origin ? normal_gravity_mps2(session_.origin_lat_deg, session_.origin_height_m)
                                        : kStandardGravity_mps2;
  const BoardReadings readings(sheet_, Vec3::Zero());
  pb.counts.reserve(rows.size());
  for (const auto& row : rows)
    pb.counts.push_back(options_.temperature_correction ? readings.accel_counts(row) : readings.raw_accel_counts(row));
  // a parallel board keeps its attitude (R = I); single integration on it moves along d only
  const std::size_t static_n = static_start_samples(rows.size(), session_.duration_s, options_.static_start_s, name_.c_str());
  if (free_board_) {
    pb.q_nb = attitudes(rows, pb.dt_s, static_n);
    // the filter's frame is level; the seed's is the board's at the start, up where it read gravity
    if (options_.attitude == "seed-angles") pb.up_n = static_mean_q(pb, static_n);
  } else {
    pb.offset_prior_q = static_mean_q(pb, static_n);
  }
  const KnownPositions known = known_positions(references_, gnss_, name_);
  // solved in the board's start frame (the attitude filter's too), turned into ENU after
  const StaticMeans at_rest = static_means(readings, rows, static_n);
  double heading_rad = heading_of_start(known, at_rest);
  if (free_board_ && options_.heading_search_deg > 0) {
    try {
      heading_rad = searched_heading(pb, known, heading_rad);
    } catch (const SolveError& e) {
      throw SolveError(fmt::format("{}: {}", name_, e.what()));
    }
  }
  const StartFrame frame = pose_problem(pb, known, session_, heading_rad);

  InterpolationSolution solution;
  try {
    solution = solve_interpolation(pb, options_.solver);
  } catch (const SolveError& e) {
    throw SolveError(fmt::format("{}: {}", name_, e.what()));
  }
  Estimate estimate;
  Track& track = estimate.smoothed.emplace();  // through every fix: an interpolation
  track.samples.reserve(solution.path_n.size());
  for (std::size_t k = 0; k < solution.path_n.size(); ++k) {
    // the attitude at s_k is the one at the end of sample k (the track of a free board has it)
    std::optional<Quat> q_nb;
    if (!pb.q_nb.empty()) q_nb = frame.attitude_to_enu(pb.q_nb[std::min(k, pb.q_nb.size() - 1)]);
    track.samples.push_back({from_seconds(static_cast<double>(k) * pb.dt_s), frame.position_to_enu(solution.path_n[k]), q_nb});
  }
  fill_calibration(solution, free_board_, estimate);
  estimate.diagnostics.start_heading_deg = frame.heading_rad() / kRadPerDeg;
  return estimate;
}

}  // namespace navbench::estimator
