#pragma once
// The estimator contract. An estimator sees only what a real user has: the board's
// datasheet, the session facts, the board log slots in time order and the reference points;
// never truth or the answer key. finish() returns the typed estimate (estimate.h): its
// causal and/or smoothed track, the calibration it found, detections, diagnostics.
#include <memory>
#include <string>
#include <vector>

#include "common/board_datasheet.h"
#include "common/board_log.h"
#include "common/recording.h"
#include "common/track.h"
#include "estimator/carried_calibration.h"
#include "estimator/estimate.h"

namespace navbench::estimator {

// A GNSS fix converted into the session's ENU frame (recording.json gives the origin).
struct GnssPosition {
  TimeNs t_ns = 0;           // time of validity since t = 0
  Vec3 p_n = Vec3::Zero();   // ENU (m)
  double hdop = 1.0;
  bool has_velocity = false; // the receiver gave speed and course (RMC)
  double speed_mps = 0.0;    // over ground (m/s)
  double course_deg = 0.0;   // over ground, from north (deg)
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual void start(const BoardDatasheet& sheet, const SessionInfo& session) = 0;
  virtual void feed_sample(const LogSlot& slot) = 0;  // damaged slots included (valid = false)
  virtual void feed_reference(const ReferencePoint& point) = 0;
  virtual void feed_gnss(const GnssPosition& /*fix*/) {}  // estimators that use no GNSS ignore it
  virtual Estimate finish() = 0;  // throws SolveError when the data cannot decide
  // The calibration an earlier recording left (carried_calibration.h), before start(); false:
  // this estimator cannot use one.
  virtual bool carry_in(const CarriedCalibration& /*calibration*/) { return false; }
};

}  // namespace navbench::estimator
