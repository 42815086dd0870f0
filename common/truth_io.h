#pragma once
// truth.csv (every field, with units in the header) and truth.tum (for evo and similar tools).
#include <filesystem>

#include "common/truth.h"

namespace navbench {

void write_truth_csv(const std::filesystem::path& path, const Truth& truth);
void write_truth_tum(const std::filesystem::path& path, const Truth& truth);
// Both at once (what the bench writes), formatting the shared columns once.
void write_truth_files(const std::filesystem::path& csv_path, const std::filesystem::path& tum_path, const Truth& truth);
Truth read_truth_csv(const std::filesystem::path& path);

}  // namespace navbench
