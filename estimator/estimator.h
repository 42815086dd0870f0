#pragma once
// The estimator contract. An estimator sees only what a real user has: the board's
// datasheet, the session facts, the board log slots in time order and the reference points;
// never truth or the answer key. finish() returns the offline track (interpolated or
// smoothed, using every fix) and the calibration it found.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/board_datasheet.h"
#include "common/board_log.h"
#include "common/recording.h"
#include "common/track.h"

namespace navbench::estimator {

struct Estimate {
  Track track;                    // offline track
  nlohmann::ordered_json calibration = nlohmann::ordered_json::object();  // what it estimated
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual void start(const BoardDatasheet& sheet, const SessionInfo& session) = 0;
  virtual void feed_sample(const LogSlot& slot) = 0;  // damaged slots included (valid = false)
  virtual void feed_reference(const ReferencePoint& point) = 0;
  virtual Estimate finish() = 0;  // throws SolveError when the data cannot decide
};

}  // namespace navbench::estimator
