#pragma once
// Outputs are written to a temporary file beside the target and renamed into place, so a
// crash or a full disk never leaves a half-written file where a good one was.
#include <filesystem>
#include <string_view>

namespace navbench {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace navbench
