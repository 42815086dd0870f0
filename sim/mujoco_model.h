#pragma once
// Owning handles for MuJoCo's model and data, and loading MJCF from a string through
// MuJoCo's virtual file system (2.2.2 has no load-from-string call).
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace navbench::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Routes MuJoCo's warnings to stderr and its errors to stderr and exit code 1, never to
// MUJOCO_LOG.TXT in the current directory. load_mjcf_string installs them (once).
void install_mujoco_handlers();
// Throws when MuJoCo flagged a bad number or a singular inertia in d: it would otherwise
// reset the state (mj_checkAcc) and the truth would silently jump.
void check_mujoco_warnings(const mjData* d);

// Compiles an MJCF document; throws std::runtime_error with MuJoCo's message on failure.
ModelPtr load_mjcf_string(const std::string& xml, const std::string& virtual_name);

// Address of a named sensor's first value in mjData::sensordata; throws if missing.
int sensor_address(const mjModel* m, const char* name);
// Degree-of-freedom address of a named joint; throws if missing.
int joint_dof(const mjModel* m, const char* name);

}  // namespace navbench::sim
