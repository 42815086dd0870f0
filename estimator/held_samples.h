#pragma once
// The board log's samples kept in their time slots. A damaged line keeps its slot (time is
// the slot index: the log has no timestamps) and holds the last good sample; damaged lines
// before the first good one take the first good sample.
#include <vector>

#include "common/board_log.h"
#include "estimator/count_rows.h"

namespace navbench::estimator {

class HeldSamples {
 public:
  void feed(const LogSlot& slot) {
    if (slot.valid) {
      last_valid_ = slot.sample.counts;
      if (!have_valid_) rows_.fill(last_valid_);
      have_valid_ = true;
    }
    rows_.push_back(last_valid_);
  }
  bool any_valid() const { return have_valid_; }
  const CountRows& rows() const { return rows_; }
  // Frees the rows (an estimator's finish() that no longer needs them, before it builds a
  // track as long).
  void release() { rows_ = CountRows(); }

 private:
  CountRows rows_;
  RawCountRow last_valid_{};
  bool have_valid_ = false;
};

}  // namespace navbench::estimator
