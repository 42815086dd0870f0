#include "sim/mujoco_model.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

namespace navbench::sim {
namespace {

// MuJoCo's default handlers append to MUJOCO_LOG.TXT in the current directory (a user's
// folder) and, for errors, exit. Warnings go to stderr instead; the simulation then stops
// with an error of its own (check_mujoco_warnings). An error (MuJoCo's own bug or memory
// exhausted) cannot be thrown through MuJoCo's C frames, so it is said and the process ends.
extern "C" void on_mujoco_warning(const char* message) { std::fprintf(stderr, "navbench: MuJoCo warning: %s\n", message); }
extern "C" void on_mujoco_error(const char* message) {
  std::fprintf(stderr, "navbench: MuJoCo error: %s\n", message);
  std::fflush(stderr);
  std::_Exit(1);
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_mujoco_warning;
    mju_user_error = on_mujoco_error;
  });
}

void check_mujoco_warnings(const mjData* d) {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL, mjWARN_INERTIA})
    if (d->warning[w].number > 0)
      throw std::runtime_error(fmt::format("the physics became unstable at t = {:.3f} s (MuJoCo warning {}, at index {}): "
                                           "the scenario asks for motion the model cannot follow",
                                           d->time, w, d->warning[w].lastinfo));
}

ModelPtr load_mjcf_string(const std::string& xml, const std::string& virtual_name) {
  // mjVFS holds the file table inline (about 2 MB): keep it on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), virtual_name.c_str(), static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot create " + virtual_name);
  const int index = mj_findFileVFS(vfs.get(), virtual_name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  install_mujoco_handlers();
  char error[1024] = "";
  // the MJCF parser keeps global state (the "last XML" model): one load at a time
  static std::mutex parser_mutex;
  const std::lock_guard<std::mutex> lock(parser_mutex);
  mjModel* model = mj_loadXML(virtual_name.c_str(), vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(fmt::format("MuJoCo could not compile {}: {}", virtual_name, error));
  return ModelPtr(model);
}

int sensor_address(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name);
  if (id < 0) throw std::runtime_error(fmt::format("MuJoCo model has no sensor '{}'", name));
  return m->sensor_adr[id];
}

int joint_dof(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  if (id < 0) throw std::runtime_error(fmt::format("MuJoCo model has no joint '{}'", name));
  return m->jnt_dofadr[id];
}

}  // namespace navbench::sim
