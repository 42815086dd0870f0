#pragma once
// The known positions an interpolation method is given: the start (a reference point at
// t = 0) and every later fix, reference points first, then GNSS fixes when used.
#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "common/error.h"
#include "common/recording.h"
#include "estimator/start_frame.h"

namespace navbench::estimator {

struct KnownPositions {
  Vec3 start_n = Vec3::Zero();
  std::vector<ReferencePoint> fixes;
};

inline KnownPositions known_positions(std::vector<ReferencePoint> references, const std::vector<ReferencePoint>& gnss,
                                      const std::string& who) {
  std::sort(references.begin(), references.end(), [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
  if (references.empty() || references.front().t_ns != 0)
    throw SolveError(fmt::format("{} needs the start position: a reference point at t = 0", who));
  KnownPositions out;
  out.start_n = references.front().p_n;
  out.fixes.assign(references.begin() + 1, references.end());
  out.fixes.insert(out.fixes.end(), gnss.begin(), gnss.end());
  return out;
}

// The fixes turned into the board's start frame (start_frame.h); the start stays where it is.
inline KnownPositions in_start_frame(KnownPositions known, const StartFrame& frame) {
  for (auto& fix : known.fixes) fix.p_n = frame.position_to_start(fix.p_n);
  return known;
}

}  // namespace navbench::estimator
