#pragma once
// The forward pass and the RTS smoother (rts_smoother.h) in segments, so that a recording of
// any length smooths in bounded memory. The forward pass keeps the filter's cursor at the
// start of each segment of at most segment_epochs epochs (a checkpoint: the state, its
// covariance and the bookkeeping, about 7 kB) and the last segment's epochs; the smoother
// then goes back segment by segment, re-running each earlier one from its checkpoint. The
// result is bit for bit that of one pass over all epochs; a recording that fits in one
// segment runs the forward pass once, a longer one about twice. Each epoch is held for the
// smoother in about 4 kB (its covariance and transition, compacted: rts_smoother.h), so an
// hour at 10 Hz is 150 MB and fits in the default 256 MB segment.
#include <cstddef>
#include <optional>

#include "common/sample_clock.h"
#include "common/track.h"
#include "estimator/ins/eskf_filter.h"

namespace navbench::estimator::ins {

struct FilteredRun {
  Track causal;                    // the filter's state at every epoch
  std::optional<Track> smoothed;   // when asked for
  Epoch last;                      // the filter's last epoch (the calibration it ended with)
};

// The epochs a segment may hold within memory_mb (MB) of the smoother's storage.
std::size_t segment_epochs_within(double memory_mb);

// frame_rad2: added to every reported attitude covariance (eskf_output.h).
FilteredRun filter_and_smooth(ForwardFilter& filter, const FilterCursor& start, bool smooth, std::size_t segment_epochs,
                              const SampleClock& clock, const Mat3& frame_rad2);

}  // namespace navbench::estimator::ins
