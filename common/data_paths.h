#pragma once
// Where navbench finds its shipped data (scenarios/, sensormodel/boards/, data/, the carrier
// model, the baseline): $NAVBENCH_ROOT when set; else PREFIX/share/navbench when the binary
// runs from PREFIX/bin (cmake --install, the Debian package); else the source tree it was
// built from.
#include <filesystem>

namespace navbench {

std::filesystem::path project_root();
std::filesystem::path scenarios_dir();
std::filesystem::path boards_dir();
std::filesystem::path data_dir();

}  // namespace navbench
