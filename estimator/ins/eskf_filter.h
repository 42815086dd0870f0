#pragma once
// The aided INS's forward pass: the strapdown between epochs, the transition and process
// noise accumulated over them, and at each epoch (every epoch_s, and at every fix) the
// measurements due: positions, rest, the carrier's constraints, steps, the magnetometer.
// It records every epoch for the smoother (rts_smoother.h).
#include <cmath>
#include <string>
#include <vector>

#include "estimator/estimator.h"
#include "estimator/ins/eskf_options.h"
#include "estimator/ins/eskf_start.h"
#include "estimator/ins/kalman_update.h"
#include "estimator/ins/motion_detectors.h"
#include "estimator/ins/rts_smoother.h"
#include "common/sample_clock.h"

namespace navbench::estimator::ins {

// A position measurement due at a sample.
struct PositionEvent {
  std::size_t sample = 0;
  Vec3 p_n = Vec3::Zero();
  double sigma_h_m = 0, sigma_v_m = 0;
  bool gated = false;  // a GNSS fix (tested), or a reference point (always taken)
};

// Reference points and GNSS fixes as events at their nearest samples, in time order.
std::vector<PositionEvent> position_events(const std::vector<ReferencePoint>& refs, const std::vector<GnssPosition>& gnss,
                                           const EskfOptions& o, const SampleClock& clock);

class ForwardFilter {
 public:
  ForwardFilter(const EskfOptions& o, const Readings& r, double dt_s, double gravity_mps2, const FieldModel& field,
                Carrier carrier, std::size_t static_n)
      : o_(o), r_(r), dt_s_(dt_s), g_n_(0, 0, -gravity_mps2), gravity_(gravity_mps2), field_(field), carrier_(carrier),
        static_n_(static_n) {}

  std::vector<Epoch> run(NominalState x, ErrorCov P, const ProcessNoise& q, const std::vector<bool>& still,
                         const std::vector<Step>& steps, const std::vector<PositionEvent>& fixes);

 private:
  // still: at rest (the detector's verdict, or the user's static start); detector_still: the
  // detector's own, which the zero-rate update needs (a hand that stands still still turns)
  void fuse_pseudo(std::size_t k, bool still, bool detector_still, const Step* step);
  bool fuse(const Measurement& m, double gate_nis);
  template <class Model>
  bool fuse_iterated(const Model& model, double gate_nis) {
    // relinearising pays only while the heading is still uncertain (a hard iron being learned)
    const bool uncertain = P_(kTh + 2, kTh + 2) > std::pow(5.0 * 3.14159265358979323846 / 180.0, 2);
    const UpdateResult u = iterated_kalman_update(x_, P_, model, gate_nis, uncertain ? o_.mag_iterations : 1);
    if (u.accepted) correction_ += u.correction;
    return u.accepted;
  }

  const EskfOptions& o_;
  const Readings& r_;
  double dt_s_;
  Vec3 g_n_;
  double gravity_;
  FieldModel field_;
  Carrier carrier_;
  std::size_t static_n_;  // the user's static start (samples): the carrier stands, the hand may tilt
  NominalState x_;
  ErrorCov P_;
  ErrorVec correction_ = ErrorVec::Zero();
  std::size_t last_mag_ = 0;
  bool mag_started_ = false;
};

}  // namespace navbench::estimator::ins
