#pragma once
// Integer time. All loops step in nanoseconds; seconds appear only at the edges.
#include <cmath>
#include <cstdint>

namespace navbench {

using TimeNs = std::int64_t;

constexpr TimeNs kNsPerSecond = 1'000'000'000;

constexpr double to_seconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }

inline TimeNs from_seconds(double t_s) { return static_cast<TimeNs>(std::llround(t_s * 1e9)); }

}  // namespace navbench
