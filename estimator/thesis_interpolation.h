#pragma once
// Estimators "thesis-parallel-single" (eq 2.25), "thesis-free-double" (eq 2.27-2.28) and
// "thesis-free-single" (eq 2.29): the seed's other three interpolation methods, through the
// one model of interpolation_solver.h, with its temperature correction (eq 4.12) and
// optional smoothing (Listing B.1) first.
//
// A free-moving board needs its attitude R_i. The seed takes it from the magnetometer angles
// (eq 4.14-4.17 into eq 2.4, relative to the start: `attitude: seed-angles`); those angles
// are projections of the field, not rotations, and see nothing about the field line. The
// default (`attitude: filter`) is the gyro-accelerometer filter of attitude_filter.h (the
// magnetometer's full vector joins it with field_time_s > 0; off by default, as the room's
// field and the board's own magnetometer errors tilt it by a heading-dependent degree); its
// frame is level with the board's starting heading. Either way the solve runs in the
// board's frame at the start, as in the seed, turned into ENU by the board's heading at the
// start (start_frame.h): the magnetometer's over the static start, and for a free board the
// one near it that the known positions fit best (heading_search_deg).
#include <string>

#include "estimator/attitude_filter.h"
#include "estimator/estimator.h"
#include "estimator/held_samples.h"
#include "estimator/board_readings.h"
#include "estimator/interpolation_solver.h"
#include "estimator/known_positions.h"

namespace navbench::estimator {

struct ThesisInterpolationOptions {
  InterpolationOptions solver;
  bool temperature_correction = true;  // apply eq 4.12 before solving
  int smooth = 1;                      // the seed's smooth size (samples); 1 = none
  bool gnss_fixes = false;             // use GNSS fixes as known positions too
  double gnss_sigma_m = 2.0;           // assumed GNSS error per coordinate, 1 sigma (m)
  std::string attitude = "filter";     // free board: "filter" or "seed-angles"
  double static_start_s = 1.0;         // the recording starts at rest this long (s): gyro zero, offset prior
  double tilt_time_s = 2.0;            // filter: accelerometer tilt correction time constant (s)
  // filter: magnetometer full-vector correction time constant (s); 0 = off (the default). The
  // field is the better tilt sensor on a moving board only where it is clean and the
  // magnetometer calibrated: indoors the room's field, and anywhere the board's scale errors,
  // tilt the attitude by a degree that changes with the heading (the trolley indoors, seeds
  // 1-6: thesis-free-double-gnss 5.6 m with it, 1.3 m without).
  double field_time_s = 0.0;
  Vec3 travel_axis_b = Vec3::UnitX();  // single integration: board axis along the direction of travel
  // free board: the start heading is searched within this of the magnetometer's for the one
  // the known positions fit best (deg); 0 = the magnetometer's. Indoors the room's own field
  // turns the compass by several degrees, and a board's magnetometer errors by a heading-
  // dependent degree or two (compass deviation); the fixes can tell when they lie off the start.
  // The heading found is the one the path fits best, not a better compass: it absorbs the
  // path's other errors too (docs/design.md).
  double heading_search_deg = 15.0;
  double heading_sigma_deg = 5.0;      // free board: the magnetometer's start heading, 1 sigma (deg): the search's prior
  double geometry_heading_min_ratio = 20.0;  // parallel single: heading from the fix farthest from the start (in its sigmas) when it is this far (1)
  template <class V> void visit(V& v) {
    v("solver", solver, "Levenberg-Marquardt solver and priors");
    v("temperature_correction", temperature_correction, "apply the seed's eq 4.12 first");
    v("smooth", smooth, "the seed's smooth size, Listing B.1 (samples)", 1, 100000);
    v("gnss_fixes", gnss_fixes, "use GNSS fixes as known positions too");
    v("gnss_sigma_m", gnss_sigma_m, "assumed GNSS error per coordinate, 1 sigma (m)", 0.01, 100.0);
    v("attitude", attitude, "free board: attitude from 'filter' (gyro, accelerometer; the magnetometer's full vector when field_time_s > 0) or 'seed-angles' (eq 4.14-4.17, 2.4)");
    v("static_start_s", static_start_s, "the recording starts at rest for this long (s): gyro zero, offset prior", 0.01, 600.0);
    v("tilt_time_s", tilt_time_s, "filter: accelerometer tilt correction time constant (s)", 0.01, 1000.0);
    v("field_time_s", field_time_s, "filter: magnetometer full-vector correction time constant (s); 0 = off", 0.0, 1000.0);
    v("travel_axis_b", travel_axis_b, "single integration: board axis along the direction of travel, x y z");
    v("heading_search_deg", heading_search_deg, "free board: search the start heading within this of the magnetometer's for the best fit to the known positions (deg); 0 = the magnetometer's", 0.0, 90.0);
    v("heading_sigma_deg", heading_sigma_deg, "free board: the magnetometer's start heading, 1 sigma: the search's prior (deg)", 0.01, 180.0);
    v("geometry_heading_min_ratio", geometry_heading_min_ratio,
      "parallel single integration: the start heading is the direction to the fix farthest from the start, in units of its sigma, when that is at least this (1); else the magnetometer's", 1.0, 1e9);
  }
};

class ThesisInterpolation final : public Estimator {
 public:
  // name: the registry name (for messages); free_board and integration choose the method.
  ThesisInterpolation(std::string name, bool free_board, Integration integration, ThesisInterpolationOptions options);
  void start(const BoardDatasheet& sheet, const SessionInfo& session) override;
  void feed_sample(const LogSlot& slot) override { samples_.feed(slot); }
  void feed_reference(const ReferencePoint& point) override { references_.push_back(point); }
  void feed_gnss(const GnssPosition& fix) override;
  Estimate finish() override;

 private:
  double heading_of_start(const KnownPositions& known, const StaticMeans& at_rest) const;
  double searched_heading(InterpolationProblem& pb, const KnownPositions& known, double compass_rad) const;
  std::vector<Quat> attitudes(const CountRows& rows, double dt_s, std::size_t static_n) const;
  std::string name_;
  bool free_board_;
  Integration integration_;
  ThesisInterpolationOptions options_;
  BoardDatasheet sheet_;
  SessionInfo session_;
  HeldSamples samples_;
  std::vector<ReferencePoint> references_, gnss_;
};

}  // namespace navbench::estimator
