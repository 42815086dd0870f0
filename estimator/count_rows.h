#pragma once
// The board's samples as rows of counts, kept compactly. A board log holds integer ADC codes,
// so rows as logged are stored as 16-bit codes (24 bytes a sample: a 10.5-hour, 2.8 M-line
// log is 67 MB instead of 270 MB as doubles); rows after the seed's block averaging are
// fractional and kept as doubles (1/size as many). Either way a row reads as a CountRow.
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

namespace navbench::estimator {

using CountRow = std::array<double, 12>;
using RawCountRow = std::array<std::uint16_t, 12>;

class CountRows {
 public:
  CountRows() = default;
  explicit CountRows(std::vector<CountRow> fractional) : fractional_(std::move(fractional)), raw_mode_(false) {}

  // Rows as logged (only while the rows are raw codes).
  void push_back(const RawCountRow& row) { raw_.push_back(row); }
  // Every row so far set to this one (damaged lines before the first good one).
  void fill(const RawCountRow& row) {
    for (auto& r : raw_) r = row;
  }

  std::size_t size() const { return raw_mode_ ? raw_.size() : fractional_.size(); }
  bool empty() const { return size() == 0; }
  CountRow front() const { return (*this)[0]; }
  CountRow operator[](std::size_t k) const {
    if (!raw_mode_) return fractional_[k];
    CountRow row;
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = raw_[k][c];
    return row;
  }

  // Reads rows by value, so that `for (const auto& row : rows)` works as over a vector.
  class const_iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = CountRow;
    using difference_type = std::ptrdiff_t;
    using reference = CountRow;
    using pointer = void;
    const_iterator(const CountRows* rows, std::size_t k) : rows_(rows), k_(k) {}
    CountRow operator*() const { return (*rows_)[k_]; }
    const_iterator& operator++() {
      ++k_;
      return *this;
    }
    bool operator==(const const_iterator& o) const { return k_ == o.k_; }

   private:
    const CountRows* rows_;
    std::size_t k_;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

 private:
  std::vector<RawCountRow> raw_;
  std::vector<CountRow> fractional_;
  bool raw_mode_ = true;
};

}  // namespace navbench::estimator
