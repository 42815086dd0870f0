#pragma once
// The board log's samples kept in their time slots. A damaged line keeps its slot (time is
// the slot index: the log has no timestamps) and holds the last good sample; damaged lines
// before the first good one take the first good sample.
#include <vector>

#include "common/board_log.h"
#include "estimator/block_average.h"

namespace navbench::estimator {

class HeldSamples {
 public:
  void feed(const LogSlot& slot) {
    if (slot.valid) {
      for (std::size_t c = 0; c < last_valid_.size(); ++c) last_valid_[c] = slot.sample.counts[c];
      if (!have_valid_)
        for (auto& row : rows_) row = last_valid_;
      have_valid_ = true;
    }
    rows_.push_back(last_valid_);
  }
  bool any_valid() const { return have_valid_; }
  const std::vector<CountRow>& rows() const { return rows_; }

 private:
  std::vector<CountRow> rows_;
  CountRow last_valid_{};
  bool have_valid_ = false;
};

}  // namespace navbench::estimator
