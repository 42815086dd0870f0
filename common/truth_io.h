#pragma once
// truth.csv (every field, with units in the header) and truth.tum (for evo and similar tools).
#include <filesystem>
#include <optional>
#include <vector>

#include "common/csv.h"
#include "common/truth.h"

namespace navbench {

void write_truth_csv(const std::filesystem::path& path, const Truth& truth);
void write_truth_tum(const std::filesystem::path& path, const Truth& truth);
// Both at once (what the bench writes), formatting the shared columns once.
void write_truth_files(const std::filesystem::path& csv_path, const std::filesystem::path& tum_path, const Truth& truth);
Truth read_truth_csv(const std::filesystem::path& path);

// truth.csv a sample at a time (scoring a 10.5-hour recording holds no whole truth), with
// the checks read_truth_csv makes: every value finite, time increasing, at least one sample.
class TruthCsvReader {
 public:
  explicit TruthCsvReader(const std::filesystem::path& path);
  bool next(TruthSample& sample);  // false after the last sample
  const std::string& file() const { return reader_.file(); }

 private:
  CsvRowReader reader_;
  std::vector<int> col_;
  std::vector<double> row_;
  std::optional<TimeNs> last_t_ns_;
};

}  // namespace navbench
