#pragma once
// The contract of the estimators that read SI samples (imu.csv): the orientation filters and
// the foot-mounted INS. Like the board estimators (estimator.h) they see the recording only,
// sample by sample in time order, and return the typed estimate (estimate.h) with the
// orientation in each track sample (sensor-to-ENU).
#include "common/imu_recording.h"
#include "estimator/estimate.h"

namespace navbench::estimator {

class ImuEstimator {
 public:
  virtual ~ImuEstimator() = default;
  virtual void start(const ImuSession& session) = 0;
  virtual void feed(const ImuSample& sample) = 0;  // damaged samples (valid = false) included
  virtual Estimate finish() = 0;                   // throws SolveError when the data cannot decide
};

// Runs an estimator over a whole recording.
Estimate run_imu_estimator(ImuEstimator& estimator, const ImuRecording& recording);

}  // namespace navbench::estimator
