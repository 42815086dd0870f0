#include "sim/carrier.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/data_paths.h"
#include "sim/mujoco_model.h"
#include "sim/rk4_stepper.h"
#include "sim/truth_recorder.h"

namespace navbench::sim {
namespace {

constexpr double kTorsoTrackingHz = 4.0;  // bandwidth of the torso's tracking loop (Hz)

constexpr int kWristDofs = kMountDofs;
constexpr int kDofs = kTorsoDofs + kWristDofs;
using MassMatrix = Eigen::Matrix<double, kDofs, kDofs, Eigen::RowMajor>;


// Computed torque for the torso (exact tracking of its reference) and a spring-damper with
// gravity and feed-forward compensation for the wrist. The torso torque accounts for the
// wrist's reaction through the full mass matrix, so the torso follows its reference exactly
// while the board responds to the torso's accelerations.
class CarrierController {
 public:
  CarrierController(const mjModel* m, const Mount& spec, const mjData* d) {
    if (m->nv != kDofs) throw std::logic_error("walker model: expected 7 degrees of freedom");
    for (int i = 0; i < kTorsoDofs; ++i) torso_dof_[i] = joint_dof(m, kTorsoJoints[i]);
    for (int i = 0; i < kWristDofs; ++i) wrist_dof_[i] = joint_dof(m, kWristJoints[i]);
    MassMatrix mass;
    mj_fullM(m, mass.data(), d->qM);
    const double omega = 2.0 * std::numbers::pi * spec.natural_hz;
    for (int i = 0; i < kWristDofs; ++i) {
      const double inertia = mass(wrist_dof_[i], wrist_dof_[i]);
      stiffness_[i] = inertia * omega * omega;
      damping_[i] = 2.0 * spec.damping_ratio * inertia * omega;
    }
  }

  // Writes qfrc_applied, and into d->qacc the accelerations it produces (the torso's
  // commanded ones and the wrist's response: the solution of M qacc = applied - bias); call
  // after the position and velocity stages (mass matrix and bias forces are current).
  void apply(const mjModel* m, mjData* d, const CarrierReference& r) const {
    MassMatrix mass;
    mj_fullM(m, mass.data(), d->qM);
    const double w = 2.0 * std::numbers::pi * kTorsoTrackingHz;
    Eigen::Vector4d qacc_t;
    for (int i = 0; i < kTorsoDofs; ++i) {
      const int k = torso_dof_[i];
      qacc_t[i] = r.torso[i].a + w * w * (r.torso[i].p - d->qpos[k]) + 2.0 * w * (r.torso[i].v - d->qvel[k]);
    }
    Eigen::Matrix3d m_ww;
    Eigen::Matrix<double, 3, 4> m_wt;
    Eigen::Vector3d spring, qacc_ref_w;
    for (int i = 0; i < kWristDofs; ++i) {
      const int k = wrist_dof_[i];
      for (int j = 0; j < kWristDofs; ++j) m_ww(i, j) = mass(k, wrist_dof_[j]);
      for (int j = 0; j < kTorsoDofs; ++j) m_wt(i, j) = mass(k, torso_dof_[j]);
      spring[i] = stiffness_[i] * (r.mount[i].p - d->qpos[m->jnt_qposadr[m->dof_jntid[k]]]) +
                  damping_[i] * (r.mount[i].v - d->qvel[k]);
      qacc_ref_w[i] = r.mount[i].a;
    }
    const Eigen::Vector3d tau_w_net = spring + m_ww * qacc_ref_w;  // torque beyond bias forces
    const Eigen::Vector3d qacc_w = m_ww.llt().solve(tau_w_net - m_wt * qacc_t);  // the wrist block of M is positive definite
    for (int i = 0; i < kWristDofs; ++i) d->qfrc_applied[wrist_dof_[i]] = d->qfrc_bias[wrist_dof_[i]] + tau_w_net[i];
    for (int i = 0; i < kTorsoDofs; ++i) {
      const int k = torso_dof_[i];
      double tau = d->qfrc_bias[k];
      for (int j = 0; j < kTorsoDofs; ++j) tau += mass(k, torso_dof_[j]) * qacc_t[j];
      for (int j = 0; j < kWristDofs; ++j) tau += mass(k, wrist_dof_[j]) * qacc_w[j];
      d->qfrc_applied[k] = tau;
      d->qacc[k] = qacc_t[i];
    }
    for (int i = 0; i < kWristDofs; ++i) d->qacc[wrist_dof_[i]] = qacc_w[i];
  }

  static constexpr const char* kTorsoJoints[kTorsoDofs] = {"torso_x", "torso_y", "torso_z", "torso_yaw"};
  static constexpr const char* kWristJoints[kWristDofs] = {"wrist_yaw", "wrist_pitch", "wrist_roll"};

 private:
  int torso_dof_[kTorsoDofs]{};
  int wrist_dof_[kWristDofs]{};
  double stiffness_[kWristDofs]{};
  double damping_[kWristDofs]{};
};

void set_initial_state(const mjModel* m, mjData* d, const CarrierReference& r) {
  for (int i = 0; i < kTorsoDofs; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, CarrierController::kTorsoJoints[i]);
    d->qpos[m->jnt_qposadr[j]] = r.torso[i].p;
    d->qvel[m->jnt_dofadr[j]] = r.torso[i].v;
  }
  for (int i = 0; i < kWristDofs; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, CarrierController::kWristJoints[i]);
    d->qpos[m->jnt_qposadr[j]] = r.mount[i].p;
    d->qvel[m->jnt_dofadr[j]] = r.mount[i].v;
  }
  mj_forward(m, d);
}

}  // namespace

namespace {

// sim/models/walker.xml: the walker's MJCF with {named} fields for the values that vary
// (step, gravity, hand offset, lever, masses and inertias), read once.
const std::string& walker_mjcf_template() {
  static const std::string text = [] {
    const auto path = project_root() / "sim" / "models" / "walker.xml";
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the walker model " + path.string());
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  return text;
}

// Principal inertia of a solid box of the given half sizes (kg m^2).
Vec3 box_inertia(double mass_kg, const Vec3& half_m) {
  const Vec3 h2 = half_m.cwiseProduct(half_m);
  return mass_kg / 3.0 * Vec3(h2.y() + h2.z(), h2.x() + h2.z(), h2.x() + h2.y());
}

}  // namespace

std::string carrier_mjcf(const Mount& spec, double physics_dt_s, double gravity_mps2) {
  const double lever = spec.board_lever_m;
  // bodies without geoms: nothing collides, and kinematics then has no geom frames to place
  // (a tenth of the physics' cost); the inertias are those of a 70 kg torso box and the board
  const Vec3 box = box_inertia(70.0, Vec3(0.15, 0.2, 0.3)), board = box_inertia(spec.board_mass_kg, Vec3(0.05, 0.03, 0.01));
  return fmt::format(fmt::runtime(walker_mjcf_template()),
                     fmt::arg("dt", physics_dt_s), fmt::arg("gz", -gravity_mps2), fmt::arg("hx", mount_offset_m().x()),
                     fmt::arg("hy", mount_offset_m().y()), fmt::arg("hz", mount_offset_m().z()), fmt::arg("lever", lever),
                     fmt::arg("mass", spec.board_mass_kg), fmt::arg("ti_x", box.x()), fmt::arg("ti_y", box.y()),
                     fmt::arg("ti_z", box.z()), fmt::arg("bi_x", board.x()), fmt::arg("bi_y", board.y()), fmt::arg("bi_z", board.z()));
}

namespace {

// The reference at the last two times asked for: RK4 asks at t, t + h/2 twice and t + h,
// which is the next step's t, so half of the evaluations are repeats.
class CachedReference {
 public:
  explicit CachedReference(const PlatformMotion& reference) : reference_(reference) {}
  const CarrierReference& at(double t_s) {
    for (Entry& e : entries_)
      if (e.valid && e.t_s == t_s) return e.value;
    Entry& e = entries_[next_];
    next_ = 1 - next_;
    e = {t_s, reference_.at(t_s), true};
    return e.value;
  }

 private:
  struct Entry {
    double t_s = 0.0;
    CarrierReference value;
    bool valid = false;
  };
  const PlatformMotion& reference_;
  Entry entries_[2];
  int next_ = 0;
};

// Reads the board's truth from MuJoCo's sensors (which describe d->time); the recorder adds
// what every platform's truth carries besides (temperature, distance, floor).
class TruthReader {
 public:
  TruthReader(const mjModel* m, const PhysicsSpec& spec)
      : acc_(sensor_address(m, "imu_acc")), gyro_(sensor_address(m, "imu_gyro")), pos_(sensor_address(m, "imu_pos")),
        quat_(sensor_address(m, "imu_quat")), vel_(sensor_address(m, "imu_vel")), recorder_(spec) {}

  TruthSample read(const mjData* d, TimeNs t_ns, const CarrierReference& r) {
    const mjtNum* s = d->sensordata;
    TruthSample out;
    out.t_ns = t_ns;
    out.p_n = {s[pos_], s[pos_ + 1], s[pos_ + 2]};
    out.v_n = {s[vel_], s[vel_ + 1], s[vel_ + 2]};
    out.q_nb = Quat(s[quat_], s[quat_ + 1], s[quat_ + 2], s[quat_ + 3]).normalized();
    out.f_b = {s[acc_], s[acc_ + 1], s[acc_ + 2]};
    out.omega_b = {s[gyro_], s[gyro_ + 1], s[gyro_ + 2]};
    recorder_.complete(out, r.stationary, r.path_speed_mps);
    return out;
  }

 private:
  int acc_, gyro_, pos_, quat_, vel_;
  TruthRecorder recorder_;
};

}  // namespace

Truth simulate_carrier(const PhysicsSpec& spec, const PlatformMotion& platform, double gravity_mps2) {
  const TimeNs dt_ns = from_seconds(spec.physics_dt());
  const Mount mount = platform.mount();
  const ModelPtr model = load_mjcf_string(carrier_mjcf(mount, to_seconds(dt_ns), gravity_mps2), "walker.xml");
  const DataPtr data(mj_makeData(model.get()));
  mjModel* m = model.get();
  mjData* d = data.get();

  set_initial_state(m, d, platform.at(0.0));
  const CarrierController controller(m, mount, d);
  CachedReference cached(platform);
  TruthReader reader(m, spec);

  Truth truth;
  truth.gravity_mps2 = gravity_mps2;
  const TimeNs end_ns = from_seconds(spec.duration_s);
  const auto steps = static_cast<std::size_t>((end_ns + dt_ns - 1) / dt_ns);
  truth.samples.reserve(steps + 1);
  if (spec.integrator == "euler") {
    for (std::size_t n = 0; n <= steps; ++n) {
      const TimeNs t_ns = static_cast<TimeNs>(n) * dt_ns;
      d->time = to_seconds(t_ns);
      mj_step1(m, d);
      const CarrierReference& r = cached.at(d->time);
      controller.apply(m, d, r);
      mj_step2(m, d);
      check_mujoco_warnings(d);
      // after mj_step2 every sensor describes the state at t_ns (before the integration)
      truth.samples.push_back(reader.read(d, t_ns, r));
    }
    return truth;
  }
  Rk4Stepper stepper(m, d, [&](const mjModel* mm, mjData* dd) {
    controller.apply(mm, dd, cached.at(dd->time));
    return true;  // computed torque: the controller knows the accelerations it commands
  });
  d->time = 0.0;
  for (std::size_t n = 0; n <= steps; ++n) {
    const TimeNs t_ns = static_cast<TimeNs>(n) * dt_ns;
    stepper.evaluate();
    check_mujoco_warnings(d);
    truth.samples.push_back(reader.read(d, t_ns, cached.at(d->time)));
    if (!truth.samples.back().p_n.allFinite() || !truth.samples.back().f_b.allFinite())
      throw std::runtime_error(fmt::format("the physics diverged at t = {:.3f} s: the scenario asks for motion the model cannot follow",
                                           to_seconds(t_ns)));
    if (n < steps) stepper.step(to_seconds(dt_ns), to_seconds(t_ns + dt_ns));
  }
  return truth;
}

}  // namespace navbench::sim
