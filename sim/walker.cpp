#include "sim/walker.h"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/random_stream.h"
#include "sim/gait.h"
#include "sim/mujoco_model.h"
#include "sim/path.h"
#include "sim/wander.h"

namespace navbench::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kTorsoDofs = 4;  // slide x, y, z, hinge yaw
constexpr int kWristDofs = 3;  // hinge yaw, pitch, roll
constexpr double kTorsoTrackingHz = 4.0;  // bandwidth of the torso's tracking loop (Hz)
const Vec3 kHandOffset_m(0.35, -0.15, -0.25);  // hand relative to the torso centre (m)

using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Reference for every joint: position, velocity, acceleration.
struct JointReference {
  Kin torso[kTorsoDofs];
  Kin wrist[kWristDofs];
  bool stationary = true;
  double path_speed_mps = 0.0;  // speed of the carrier along its path (m/s)
};

class WalkerReference {
 public:
  WalkerReference(const ScenarioSpec& spec, std::uint64_t seed)
      : path_(spec.path),
        gait_rng_(seed, "walker.gait"),
        wander_rng_(seed, "walker.hand_wander"),
        gait_(spec.walker, path_, gait_rng_),
        // a free hold turns and tilts the board by tens of degrees, as a person looking at a
        // phone does; the same streams, larger amplitudes
        roll_(tilt_rms_deg(spec.walker) * kDegToRad, 0.03, 0.3, wander_rng_),
        pitch_(tilt_rms_deg(spec.walker) * kDegToRad, 0.03, 0.3, wander_rng_),
        yaw_((spec.walker.hold == "free" ? spec.walker.free_yaw_deg : spec.walker.yaw_wander_deg) * kDegToRad, 0.02, 0.2, wander_rng_),
        vibration_rng_(seed, "platform.vibration"),
        // position RMS of a vibration whose acceleration RMS is given, at the band's centre
        vibration_(spec.walker.vibration_rms_mps2 / std::pow(2.0 * std::numbers::pi * 14.0, 2), 8.0, 20.0, vibration_rng_),
        heading_(spec.path), still_until_s_(spec.walker.still_until_s), walker_(spec.walker) {
    board_offset_b_ = kHandOffset_m + Vec3(spec.walker.board_lever_m, 0, 0);
  }

  JointReference at(double t) const {
    const PathState s = path_.at(t);
    const GaitOffset g = gait_.at(t, s);
    const Vec3 forward = s.forward_n, lateral = Vec3::UnitZ().cross(forward), up = Vec3::UnitZ();
    JointReference r;
    const Kin yaw = heading_.at(t);
    const Kin offset[3] = {rotated_offset(yaw, 0), rotated_offset(yaw, 1), {board_offset_b_.z(), 0.0, 0.0}};
    for (int i = 0; i < 3; ++i) {
      const Kin along = Kin{s.p_n[i], s.v_n[i], s.a_n[i]} - offset[i];
      r.torso[i] = along + g.forward * forward[i] + g.lateral * lateral[i] + g.up * up[i];
    }
    Kin swing_pitch;
    if (walker_.hold == "swing") {
      // the arm swings the board forward and back once per stride, pitching it
      const Kin stride = gait_.stride(t, s);
      for (int i = 0; i < 2; ++i) r.torso[i] = r.torso[i] + stride * (walker_.swing_m * forward[i]);
      swing_pitch = stride * (walker_.swing_deg * kDegToRad);
    }
    r.torso[2] = r.torso[2] + s.intensity * vibration_.at(t);
    r.torso[3] = yaw;
    const Kin hand = hand_gate(t);
    r.wrist[0] = hand * yaw_.at(t);
    r.wrist[1] = hand * pitch_.at(t) + swing_pitch;
    r.wrist[2] = hand * roll_.at(t);
    if (walker_.body_tilt_deg_per_g > 0) {
      // a vehicle body on its springs: the nose dives braking and squats accelerating (pitch
      // about +y, y to the left, is nose-down), the body rolls out of the turn (roll about +x
      // lifts the left side); the holder's spring follows the quasi-static angle
      constexpr double kStandardGravity = 9.80665;  // (m/s^2)
      const double k = walker_.body_tilt_deg_per_g * kDegToRad / kStandardGravity;
      const double a_long = s.a_n.dot(forward), a_lat = s.a_n.dot(lateral);
      r.wrist[1] = r.wrist[1] + Kin{-k * a_long, 0.0, 0.0};
      r.wrist[2] = r.wrist[2] + Kin{k * a_lat, 0.0, 0.0};
    }
    r.stationary = s.stationary;
    r.path_speed_mps = s.v_n.norm();
    return r;
  }

 private:
  LegPath path_;
  RandomStream gait_rng_, wander_rng_;
  Gait gait_;
  Wander roll_, pitch_, yaw_;
  RandomStream vibration_rng_;
  Wander vibration_;
  HeadingProfile heading_;
  double still_until_s_;
  WalkerSpec walker_;
  Vec3 board_offset_b_;

  static double tilt_rms_deg(const WalkerSpec& w) { return w.hold == "free" ? w.free_tilt_deg : w.tilt_wander_deg; }  // board relative to the torso at zero joint angles, torso frame (m)

  // component i (x or y) of Rz(yaw) * board_offset_b with its derivatives: the hand swings
  // round the torso when the walker turns
  Kin rotated_offset(const Kin& yaw, int i) const {
    const double c = std::cos(yaw.p), s = std::sin(yaw.p), ox = board_offset_b_.x(), oy = board_offset_b_.y();
    const double p = i == 0 ? c * ox - s * oy : s * ox + c * oy;
    const double d1 = i == 0 ? -s * ox - c * oy : c * ox - s * oy;  // d/dyaw
    return {p, yaw.v * d1, yaw.a * d1 - yaw.v * yaw.v * p};
  }

  // 0 while the board rests, then a quintic smoothstep to 1 over 2 s (continuous acceleration)
  Kin hand_gate(double t) const {
    if (still_until_s_ <= 0.0) return {1.0, 0.0, 0.0};
    constexpr double kFade_s = 2.0;
    const double u = (t - still_until_s_) / kFade_s;
    if (u <= 0.0) return {};
    if (u >= 1.0) return {1.0, 0.0, 0.0};
    return {u * u * u * (10 + u * (-15 + 6 * u)), 30 * u * u * (1 - u) * (1 - u) / kFade_s,
            60 * u * (1 - u) * (1 - 2 * u) / (kFade_s * kFade_s)};
  }
};

// Computed torque for the torso (exact tracking of its reference) and a spring-damper with
// gravity and feed-forward compensation for the wrist. The torso torque accounts for the
// wrist's reaction through the full mass matrix, so the torso follows its reference exactly
// while the board responds to the torso's accelerations.
class WalkerController {
 public:
  WalkerController(const mjModel* m, const WalkerSpec& spec, const mjData* d) : nv_(m->nv) {
    for (int i = 0; i < kTorsoDofs; ++i) torso_dof_[i] = joint_dof(m, kTorsoJoints[i]);
    for (int i = 0; i < kWristDofs; ++i) wrist_dof_[i] = joint_dof(m, kWristJoints[i]);
    MatX mass(nv_, nv_);
    mj_fullM(m, mass.data(), d->qM);
    const double omega = 2.0 * std::numbers::pi * spec.wrist_natural_hz;
    for (int i = 0; i < kWristDofs; ++i) {
      const double inertia = mass(wrist_dof_[i], wrist_dof_[i]);
      stiffness_[i] = inertia * omega * omega;
      damping_[i] = 2.0 * spec.wrist_damping_ratio * inertia * omega;
    }
  }

  // Writes qfrc_applied; call after mj_step1 (mass matrix and bias forces are current).
  void apply(const mjModel* m, mjData* d, const JointReference& r) const {
    MatX mass(nv_, nv_);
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
      spring[i] = stiffness_[i] * (r.wrist[i].p - d->qpos[m->jnt_qposadr[m->dof_jntid[k]]]) +
                  damping_[i] * (r.wrist[i].v - d->qvel[k]);
      qacc_ref_w[i] = r.wrist[i].a;
    }
    const Eigen::Vector3d tau_w_net = spring + m_ww * qacc_ref_w;  // torque beyond bias forces
    const Eigen::Vector3d qacc_w = m_ww.ldlt().solve(tau_w_net - m_wt * qacc_t);
    for (int i = 0; i < kWristDofs; ++i) d->qfrc_applied[wrist_dof_[i]] = d->qfrc_bias[wrist_dof_[i]] + tau_w_net[i];
    for (int i = 0; i < kTorsoDofs; ++i) {
      const int k = torso_dof_[i];
      double tau = d->qfrc_bias[k];
      for (int j = 0; j < kTorsoDofs; ++j) tau += mass(k, torso_dof_[j]) * qacc_t[j];
      for (int j = 0; j < kWristDofs; ++j) tau += mass(k, wrist_dof_[j]) * qacc_w[j];
      d->qfrc_applied[k] = tau;
    }
  }

  static constexpr const char* kTorsoJoints[kTorsoDofs] = {"torso_x", "torso_y", "torso_z", "torso_yaw"};
  static constexpr const char* kWristJoints[kWristDofs] = {"wrist_yaw", "wrist_pitch", "wrist_roll"};

 private:
  int nv_;
  int torso_dof_[kTorsoDofs]{};
  int wrist_dof_[kWristDofs]{};
  double stiffness_[kWristDofs]{};
  double damping_[kWristDofs]{};
};

void set_initial_state(const mjModel* m, mjData* d, const JointReference& r) {
  for (int i = 0; i < kTorsoDofs; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, WalkerController::kTorsoJoints[i]);
    d->qpos[m->jnt_qposadr[j]] = r.torso[i].p;
    d->qvel[m->jnt_dofadr[j]] = r.torso[i].v;
  }
  for (int i = 0; i < kWristDofs; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, WalkerController::kWristJoints[i]);
    d->qpos[m->jnt_qposadr[j]] = r.wrist[i].p;
    d->qvel[m->jnt_dofadr[j]] = r.wrist[i].v;
  }
  mj_forward(m, d);
}

}  // namespace

std::string walker_mjcf(const WalkerSpec& spec, double physics_dt_s, double gravity_mps2) {
  const double lever = spec.board_lever_m;
  return fmt::format(R"(<mujoco model="walker">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="{dt}" integrator="Euler" gravity="0 0 {gz}">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <body name="torso" pos="0 0 0">
      <joint name="torso_x" type="slide" axis="1 0 0"/>
      <joint name="torso_y" type="slide" axis="0 1 0"/>
      <joint name="torso_z" type="slide" axis="0 0 1"/>
      <joint name="torso_yaw" type="hinge" axis="0 0 1"/>
      <geom type="box" size="0.15 0.2 0.3" mass="70"/>
      <body name="hand" pos="{hx} {hy} {hz}">
        <joint name="wrist_yaw" type="hinge" axis="0 0 1"/>
        <joint name="wrist_pitch" type="hinge" axis="0 1 0"/>
        <joint name="wrist_roll" type="hinge" axis="1 0 0"/>
        <geom type="box" size="0.05 0.03 0.01" pos="{lever} 0 0" mass="{mass}"/>
        <site name="imu" pos="{lever} 0 0"/>
      </body>
    </body>
  </worldbody>
  <sensor>
    <accelerometer name="imu_acc" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <framepos name="imu_pos" objtype="site" objname="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <framelinvel name="imu_vel" objtype="site" objname="imu"/>
  </sensor>
</mujoco>
)",
                     fmt::arg("dt", physics_dt_s), fmt::arg("gz", -gravity_mps2), fmt::arg("hx", kHandOffset_m.x()),
                     fmt::arg("hy", kHandOffset_m.y()), fmt::arg("hz", kHandOffset_m.z()), fmt::arg("lever", lever),
                     fmt::arg("mass", spec.board_mass_kg));
}

namespace {

// The board's temperature: a first-order lag (time constant tau) behind the ambient
// profile, integrated exactly over each step; without a profile it stays at its start value.
class BoardThermal {
 public:
  explicit BoardThermal(const ScenarioSpec& spec)
      : ambient_(spec.ambient), tau_s_(spec.thermal_time_constant_s), temperature_degC_(spec.temperature_degC) {}
  double at(double t_s) {
    if (ambient_.empty()) return temperature_degC_;
    temperature_degC_ += (ambient(t_s) - temperature_degC_) * (1.0 - std::exp(-(t_s - last_s_) / tau_s_));
    last_s_ = t_s;
    return temperature_degC_;
  }

 private:
  double ambient(double t_s) const {
    if (t_s <= ambient_.front().t_s) return ambient_.front().degC;
    for (std::size_t i = 1; i < ambient_.size(); ++i)
      if (t_s <= ambient_[i].t_s) {
        const double u = (t_s - ambient_[i - 1].t_s) / (ambient_[i].t_s - ambient_[i - 1].t_s);
        return ambient_[i - 1].degC + u * (ambient_[i].degC - ambient_[i - 1].degC);
      }
    return ambient_.back().degC;
  }
  std::vector<AmbientPoint> ambient_;
  double tau_s_, temperature_degC_, last_s_ = 0.0;
};

}  // namespace

Truth simulate_walker(const ScenarioSpec& spec, std::uint64_t seed, double gravity_mps2) {
  const TimeNs dt_ns = from_seconds(spec.physics_dt_s);
  const ModelPtr model = load_mjcf_string(walker_mjcf(spec.walker, to_seconds(dt_ns), gravity_mps2), "walker.xml");
  const DataPtr data(mj_makeData(model.get()));
  mjModel* m = model.get();
  mjData* d = data.get();

  const WalkerReference reference(spec, seed);
  set_initial_state(m, d, reference.at(0.0));
  const WalkerController controller(m, spec.walker, d);
  const int acc = sensor_address(m, "imu_acc"), gyro = sensor_address(m, "imu_gyro"),
            pos = sensor_address(m, "imu_pos"), quat = sensor_address(m, "imu_quat"),
            vel = sensor_address(m, "imu_vel");

  Truth truth;
  truth.gravity_mps2 = gravity_mps2;
  const TimeNs end_ns = from_seconds(spec.duration_s);
  const auto steps = static_cast<std::size_t>((end_ns + dt_ns - 1) / dt_ns);
  truth.samples.reserve(steps + 1);
  BoardThermal thermal(spec);
  double distance_m = 0.0;
  for (std::size_t n = 0; n <= steps; ++n) {
    const TimeNs t_ns = static_cast<TimeNs>(n) * dt_ns;
    d->time = to_seconds(t_ns);
    mj_step1(m, d);
    const JointReference r = reference.at(d->time);
    controller.apply(m, d, r);
    mj_step2(m, d);
    // after mj_step2 every sensor describes the state at t_ns (before the integration)
    const mjtNum* s = d->sensordata;
    TruthSample out;
    out.t_ns = t_ns;
    out.p_n = {s[pos], s[pos + 1], s[pos + 2]};
    out.v_n = {s[vel], s[vel + 1], s[vel + 2]};
    out.q_nb = Quat(s[quat], s[quat + 1], s[quat + 2], s[quat + 3]).normalized();
    out.f_b = {s[acc], s[acc + 1], s[acc + 2]};
    out.omega_b = {s[gyro], s[gyro + 1], s[gyro + 2]};
    out.temperature_degC = thermal.at(to_seconds(t_ns));
    out.stationary = r.stationary;
    out.distance_m = distance_m;
    distance_m += r.path_speed_mps * to_seconds(dt_ns);
    out.floor = static_cast<int>(std::lround((out.p_n.z() - spec.path.start.z()) / spec.floor_height_m));
    truth.samples.push_back(out);
  }
  return truth;
}

}  // namespace navbench::sim
