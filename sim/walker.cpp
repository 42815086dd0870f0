#include "sim/walker.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/random_stream.h"
#include "sim/gait.h"
#include "sim/mujoco_model.h"
#include "sim/path.h"
#include "sim/rk4_stepper.h"
#include "sim/wander.h"

namespace navbench::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kTorsoDofs = 4;  // slide x, y, z, hinge yaw
constexpr int kWristDofs = 3;  // hinge yaw, pitch, roll
constexpr double kTorsoTrackingHz = 4.0;  // bandwidth of the torso's tracking loop (Hz)
const Vec3 kHandOffset_m(0.35, -0.15, -0.25);  // hand relative to the torso centre (m)

constexpr int kDofs = kTorsoDofs + kWristDofs;
using MassMatrix = Eigen::Matrix<double, kDofs, kDofs, Eigen::RowMajor>;

// Reference for every joint: position, velocity, acceleration.
struct JointReference {
  Kin torso[kTorsoDofs];
  Kin wrist[kWristDofs];
  bool stationary = true;
  double path_speed_mps = 0.0;  // speed of the carrier along its path (m/s)
};

class WalkerReference {
 public:
  WalkerReference(const PhysicsSpec& spec, std::uint64_t seed)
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
    const Kin yaw = s.route_yaw ? *s.route_yaw : heading_.at(t);
    Kin offset[3];
    rotated_offset(yaw, offset[0], offset[1]);
    offset[2] = {board_offset_b_.z(), 0.0, 0.0};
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

  // the x and y components of Rz(yaw) * board_offset_b with their derivatives: the hand
  // swings round the torso when the walker turns
  void rotated_offset(const Kin& yaw, Kin& x, Kin& y) const {
    const double c = std::cos(yaw.p), s = std::sin(yaw.p), ox = board_offset_b_.x(), oy = board_offset_b_.y();
    const double px = c * ox - s * oy, py = s * ox + c * oy;
    const double dx = -py, dy = px;  // d/dyaw
    x = {px, yaw.v * dx, yaw.a * dx - yaw.v * yaw.v * px};
    y = {py, yaw.v * dy, yaw.a * dy - yaw.v * yaw.v * py};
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
  WalkerController(const mjModel* m, const WalkerSpec& spec, const mjData* d) {
    if (m->nv != kDofs) throw std::logic_error("walker model: expected 7 degrees of freedom");
    for (int i = 0; i < kTorsoDofs; ++i) torso_dof_[i] = joint_dof(m, kTorsoJoints[i]);
    for (int i = 0; i < kWristDofs; ++i) wrist_dof_[i] = joint_dof(m, kWristJoints[i]);
    MassMatrix mass;
    mj_fullM(m, mass.data(), d->qM);
    const double omega = 2.0 * std::numbers::pi * spec.wrist_natural_hz;
    for (int i = 0; i < kWristDofs; ++i) {
      const double inertia = mass(wrist_dof_[i], wrist_dof_[i]);
      stiffness_[i] = inertia * omega * omega;
      damping_[i] = 2.0 * spec.wrist_damping_ratio * inertia * omega;
    }
  }

  // Writes qfrc_applied, and into d->qacc the accelerations it produces (the torso's
  // commanded ones and the wrist's response: the solution of M qacc = applied - bias); call
  // after the position and velocity stages (mass matrix and bias forces are current).
  void apply(const mjModel* m, mjData* d, const JointReference& r) const {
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
      spring[i] = stiffness_[i] * (r.wrist[i].p - d->qpos[m->jnt_qposadr[m->dof_jntid[k]]]) +
                  damping_[i] * (r.wrist[i].v - d->qvel[k]);
      qacc_ref_w[i] = r.wrist[i].a;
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

std::string walker_mjcf(const WalkerSpec& spec, double physics_dt_s, double gravity_mps2) {
  const double lever = spec.board_lever_m;
  // bodies without geoms: nothing collides, and kinematics then has no geom frames to place
  // (a tenth of the physics' cost); the inertias are those of a 70 kg torso box and the board
  const Vec3 box = box_inertia(70.0, Vec3(0.15, 0.2, 0.3)), board = box_inertia(spec.board_mass_kg, Vec3(0.05, 0.03, 0.01));
  return fmt::format(fmt::runtime(walker_mjcf_template()),
                     fmt::arg("dt", physics_dt_s), fmt::arg("gz", -gravity_mps2), fmt::arg("hx", kHandOffset_m.x()),
                     fmt::arg("hy", kHandOffset_m.y()), fmt::arg("hz", kHandOffset_m.z()), fmt::arg("lever", lever),
                     fmt::arg("mass", spec.board_mass_kg), fmt::arg("ti_x", box.x()), fmt::arg("ti_y", box.y()),
                     fmt::arg("ti_z", box.z()), fmt::arg("bi_x", board.x()), fmt::arg("bi_y", board.y()), fmt::arg("bi_z", board.z()));
}

namespace {

// The board's temperature: a first-order lag (time constant tau) behind the ambient
// profile, integrated exactly over each step; without a profile it stays at its start value.
class BoardThermal {
 public:
  explicit BoardThermal(const PhysicsSpec& spec)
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

// The reference at the last two times asked for: RK4 asks at t, t + h/2 twice and t + h,
// which is the next step's t, so half of the evaluations are repeats.
class CachedReference {
 public:
  explicit CachedReference(const WalkerReference& reference) : reference_(reference) {}
  const JointReference& at(double t_s) {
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
    JointReference value;
    bool valid = false;
  };
  const WalkerReference& reference_;
  Entry entries_[2];
  int next_ = 0;
};

// Reads the board's truth from MuJoCo's sensors (which describe d->time).
class TruthReader {
 public:
  TruthReader(const mjModel* m, const PhysicsSpec& spec)
      : acc_(sensor_address(m, "imu_acc")), gyro_(sensor_address(m, "imu_gyro")), pos_(sensor_address(m, "imu_pos")),
        quat_(sensor_address(m, "imu_quat")), vel_(sensor_address(m, "imu_vel")), thermal_(spec),
        z0_m_(spec.path.start.z()), floor_height_m_(spec.floor_height_m) {}

  TruthSample read(const mjData* d, TimeNs t_ns, const JointReference& r) {
    const mjtNum* s = d->sensordata;
    TruthSample out;
    out.t_ns = t_ns;
    out.p_n = {s[pos_], s[pos_ + 1], s[pos_ + 2]};
    out.v_n = {s[vel_], s[vel_ + 1], s[vel_ + 2]};
    out.q_nb = Quat(s[quat_], s[quat_ + 1], s[quat_ + 2], s[quat_ + 3]).normalized();
    out.f_b = {s[acc_], s[acc_ + 1], s[acc_ + 2]};
    out.omega_b = {s[gyro_], s[gyro_ + 1], s[gyro_ + 2]};
    const double t_s = to_seconds(t_ns);
    out.temperature_degC = thermal_.at(t_s);
    out.stationary = r.stationary;
    // the path's speed integrated with the trapezoid rule
    if (t_ns > 0) distance_m_ += 0.5 * (speed_mps_ + r.path_speed_mps) * (t_s - last_s_);
    speed_mps_ = r.path_speed_mps;
    last_s_ = t_s;
    out.distance_m = distance_m_;
    out.floor = static_cast<int>(std::lround((out.p_n.z() - z0_m_) / floor_height_m_));
    return out;
  }

 private:
  int acc_, gyro_, pos_, quat_, vel_;
  BoardThermal thermal_;
  double z0_m_, floor_height_m_;
  double distance_m_ = 0.0, speed_mps_ = 0.0, last_s_ = 0.0;
};

}  // namespace

Truth simulate_walker(const PhysicsSpec& spec, std::uint64_t seed, double gravity_mps2) {
  const TimeNs dt_ns = from_seconds(spec.physics_dt_s);
  const ModelPtr model = load_mjcf_string(walker_mjcf(spec.walker, to_seconds(dt_ns), gravity_mps2), "walker.xml");
  const DataPtr data(mj_makeData(model.get()));
  mjModel* m = model.get();
  mjData* d = data.get();

  const WalkerReference reference(spec, seed);
  set_initial_state(m, d, reference.at(0.0));
  const WalkerController controller(m, spec.walker, d);
  CachedReference cached(reference);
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
      const JointReference& r = cached.at(d->time);
      controller.apply(m, d, r);
      mj_step2(m, d);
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
    truth.samples.push_back(reader.read(d, t_ns, cached.at(d->time)));
    if (n < steps) stepper.step(to_seconds(dt_ns), to_seconds(t_ns + dt_ns));
  }
  return truth;
}

}  // namespace navbench::sim
