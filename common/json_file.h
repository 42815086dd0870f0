#pragma once
// A JSON file read whole: a missing file or bad syntax is an InputError naming the file.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace navbench {

nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace navbench
