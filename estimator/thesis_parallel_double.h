#pragma once
// Estimator "thesis-parallel-double": the seed's method for a board that keeps its
// orientation (eq 2.23), with its temperature correction (eq 4.12) and optional smoothing
// (Listing B.1). It solves in the board's frame, as the seed did, turned into ENU by the
// board's heading at the start (start_frame.h).
#include "estimator/block_average.h"
#include "estimator/estimator.h"
#include "estimator/held_samples.h"
#include "estimator/parallel_double_solver.h"

namespace navbench::estimator {

struct ThesisParallelDoubleOptions {
  ParallelDoubleOptions solver;
  bool temperature_correction = true;  // apply eq 4.12 before solving
  int smooth = 1;                      // the seed's smooth size (samples); 1 = none
  bool gnss_fixes = false;             // use GNSS fixes as known positions too
  double gnss_sigma_m = 2.0;           // assumed GNSS error per coordinate, 1 sigma (m)
  double static_start_s = 1.0;         // the recording starts at rest this long (s): the start heading
  bool known_positions_in_board_frame = false;  // the fixes are in the board's frame (the seed's own call), not ENU
  template <class V> void visit(V& v) {
    v("solver", solver, "least-squares solver");
    v("temperature_correction", temperature_correction, "apply the seed's eq 4.12 first");
    v("smooth", smooth, "the seed's smooth size, Listing B.1 (samples)", 1, 100000);
    v("gnss_fixes", gnss_fixes, "use GNSS fixes as known positions too");
    v("gnss_sigma_m", gnss_sigma_m, "assumed GNSS error per coordinate, 1 sigma (m)", 0.01, 100.0);
    v("static_start_s", static_start_s, "the recording starts at rest for this long (s): the start heading", 0.01, 600.0);
    v("known_positions_in_board_frame", known_positions_in_board_frame,
      "the reference points are in the board's frame at the start (the seed's own call), not ENU: no turn");
  }
};

class ThesisParallelDouble final : public Estimator {
 public:
  explicit ThesisParallelDouble(ThesisParallelDoubleOptions options = {}) : options_(options) {}
  void start(const BoardDatasheet& sheet, const SessionInfo& session) override;
  void feed_sample(const LogSlot& slot) override;
  void feed_reference(const ReferencePoint& point) override;
  void feed_gnss(const GnssPosition& fix) override;
  Estimate finish() override;

 private:
  ThesisParallelDoubleOptions options_;
  BoardDatasheet sheet_;
  SessionInfo session_;
  HeldSamples samples_;
  std::vector<ReferencePoint> references_;
  std::vector<ReferencePoint> gnss_;
};

}  // namespace navbench::estimator
