#include "sim/mujoco_model.h"

#include <cstring>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

namespace navbench::sim {

ModelPtr load_mjcf_string(const std::string& xml, const std::string& virtual_name) {
  // mjVFS holds the file table inline (about 2 MB): keep it on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), virtual_name.c_str(), static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot create " + virtual_name);
  const int index = mj_findFileVFS(vfs.get(), virtual_name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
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
