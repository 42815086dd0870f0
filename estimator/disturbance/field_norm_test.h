#pragma once
// "field-norm": the magnitude of the field against the place's. A source near the board
// changes |B| by about as much as it changes the horizontal field, so this sees disturbances
// whatever the board does; it misses sources that turn the field without changing its length,
// and the board's own scale errors (3 % an axis on thesis2006: up to 1.5 uT as the board
// turns) and the place's own field (1-3 uT indoors) set how low its gate can go.
#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

struct FieldNormOptions {
  // |B| this far from the reference scores 1 (uT). It is also the gate below which the
  // hard-iron estimate learns (disturbance_monitor.h)
  double tolerance_uT = 4.2;
  double smoothing_s = 0.1;     // time constant of the first-order low-pass of |B| (s)
  bool reference_wmm = false;   // reference |B| from the magnetic model (true) or from the recording's start (false)
  double reference_s = 1.0;     // the start whose mean field is the reference (s); the score is 0 meanwhile
  template <class V> void visit(V& v) {
    v("tolerance_uT", tolerance_uT, "deviation of |B| from the reference that scores 1 (uT)", 0.01, 1000.0);
    v("smoothing_s", smoothing_s, "time constant of the low-pass of |B| (s)", 0.0, 100.0);
    v("reference_wmm", reference_wmm, "reference |B| from WMM at the origin (true) or from the recording's start (false)");
    v("reference_s", reference_s, "length of the start whose mean |B| is the reference (s)", 0.01, 600.0);
  }
};

class FieldNormTest final : public DisturbanceTest {
 public:
  FieldNormTest(const FieldNormOptions& options, const PlaceField& place);
  double update(const MagSample& sample) override;

 private:
  FieldNormOptions options_;
  std::optional<double> model_uT_;   // the magnetic model's |B|, when it is the reference
  Vec3 start_sum_b_uT_ = Vec3::Zero();  // the start's field as read, hard iron included (uT s)
  double start_s_ = 0.0;
  bool started_ = false;
  std::optional<double> smoothed_uT_;
};

}  // namespace navbench::estimator
