#pragma once
// Where navbench finds its shipped data (scenarios/, sensormodel/boards/, data/): the source
// tree it was built from, or $NAVBENCH_ROOT when set (an installed or relocated copy).
#include <filesystem>

namespace navbench {

std::filesystem::path project_root();
std::filesystem::path scenarios_dir();
std::filesystem::path boards_dir();
std::filesystem::path data_dir();

}  // namespace navbench
