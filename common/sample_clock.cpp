#include "common/sample_clock.h"

#include <cmath>

#include "common/error.h"

namespace navbench {

SampleClock::SampleClock(double duration_s, std::size_t samples)
    : duration_s_(duration_s), samples_(samples), dt_s_(samples > 0 ? duration_s / static_cast<double>(samples) : 0.0) {
  if (!(std::isfinite(duration_s) && duration_s > 0)) throw InputError("sample clock: the duration must be a positive number of seconds");
  if (samples == 0) throw InputError("sample clock: the log holds no sample");
}

}  // namespace navbench
