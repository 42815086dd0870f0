#include "estimator/ins/checkpointed_smoother.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "estimator/ins/eskf_output.h"

namespace navbench::estimator::ins {
namespace {

// The held epochs are a run's largest allocation (150 MB for an hour), each page touched once:
// in 4 kB pages their first-touch faults were an eighth of the hour's time. Asked for as 2 MB
// pages (Linux's transparent huge pages, where the system allows them on request) they fault
// 500 times fewer. Only advice: elsewhere, or refused, nothing changes but the time.
void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kPage = 4096;
  const auto at = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (at + kPage - 1) / kPage * kPage, end = (at + bytes) / kPage * kPage;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace

std::size_t segment_epochs_within(double memory_mb) {
  const double per_epoch_bytes = static_cast<double>(sizeof(Epoch) + sizeof(SmoothedEpoch));
  return static_cast<std::size_t>(std::max(1.0, memory_mb * 1024.0 * 1024.0 / per_epoch_bytes));
}

FilteredRun filter_and_smooth(ForwardFilter& filter, const FilterCursor& start, bool smooth, std::size_t segment_epochs,
                              const SampleClock& clock, const Mat3& frame_rad2) {
  segment_epochs = std::max<std::size_t>(1, segment_epochs);
  FilteredRun run;
  std::vector<FilterCursor> checkpoints;   // each segment's start
  std::vector<std::size_t> first_epochs;   // each segment's first epoch's index
  std::vector<Epoch> segment;
  segment.reserve(smooth ? std::min(segment_epochs, filter.max_epochs()) : 1);
  advise_huge_pages(segment.data(), segment.capacity() * sizeof(Epoch));
  run.causal.samples.reserve(filter.max_epochs());
  FilterCursor cursor = start;
  while (!filter.done(cursor)) {
    if (smooth) checkpoints.push_back(cursor), first_epochs.push_back(run.causal.samples.size());
    segment.clear();
    cursor = filter.run(cursor, segment_epochs, [&](Epoch&& e) {
      run.causal.samples.push_back(causal_sample(e, clock, frame_rad2));
      if (smooth) segment.push_back(std::move(e));
      else segment.assign(1, std::move(e));  // only the last is needed
    });
  }
  run.last = segment.back();
  if (!smooth) return run;

  Track& smoothed = run.smoothed.emplace();
  smoothed.samples.resize(run.causal.samples.size());
  SmootherCarry carry;
  for (std::size_t s = checkpoints.size(); s-- > 0;) {
    if (s + 1 < checkpoints.size()) {  // the last segment is still in memory; earlier ones are re-run
      segment.clear();
      filter.run(checkpoints[s], segment_epochs, [&](Epoch&& e) { segment.push_back(std::move(e)); });
    }
    const std::vector<SmoothedEpoch> part = rts_smooth_segment(segment, carry);
    for (std::size_t j = 0; j < segment.size(); ++j) smoothed.samples[first_epochs[s] + j] = smoothed_sample(segment[j], part[j], clock, frame_rad2);
  }
  return run;
}

}  // namespace navbench::estimator::ins
