#pragma once
// The magnetic environment: a static, spatially correlated perturbation of the Earth field,
// as steel in floors, pipes, cables and furniture make it. Sources sit on horizontal layers
// (the ground outdoors; a floor slab per storey indoors): one dipole per cell of a square
// lattice, placed at random in its cell, with a random isotropic moment. The sum is curl- and
// divergence-free (a real field), stable in time, and its statistics are set by three
// lengths: the lattice spacing, the distance of the layer below the board's start height, and
// the storey height.
//
// `spread_uT` is the per-component standard deviation at the board's start height, over
// positions: for a layer of dipoles with per-axis moment sigma s at density 1 / spacing^2 and
// distance d, var(B_i) = (1/3) 0.01 * 6 s^2 * integral 2 pi rho / (rho^2 + d^2)^3 drho / spacing^2
// = 0.01 pi s^2 / (spacing^2 d^4) (uT^2, s in A m^2), summed over the layers; s is set from it.
// The field is correlated over about the distance to the sources (a dipole at depth d is
// seen over a width of about d); the test in tests/sensormodel measures both.
//
// Each source is softened over its size a (|r|^2 -> |r|^2 + a^2, a = a third of the spacing):
// a slab's steel is spread out, and a board passing a layer plane (a stairwell) meets no
// singular point; and the distance is softened by a further 0.8 m (|r|^2 -> |r|^2 + a^2 +
// 0.8^2): where the board climbs through a layer's plane there is a stairwell, not steel.
// Sources further than 3 spacings fade out smoothly (over the last spacing), and layers
// further than a storey by 1.5 storeys, so that the field stays continuous while the board
// moves and climbs.
//
// The lattice is laid out in the frame of the path's start (origin at the board's start
// position, x along its initial heading), and the field it gives is read as an ENU vector:
// a scenario turned to face another way meets the same perturbation at the same point of its
// path, with the same heading error for its compass. (Turning the vectors with the path would
// be a rigid turn of the world; its heading errors would differ with the angle between the
// perturbation and north, one realisation per heading. The field's statistics are isotropic,
// so either way it is a field of the same kind.) spread_uT is stated for a horizontal Earth field of 20 uT
// (central Europe, where the home survey and BROAD were measured); elsewhere the perturbation
// scales with the local horizontal field, as induced magnetisation scales with the inducing
// field, so that a compass is disturbed alike at any latitude.
//
// Presets (documented with their sources in docs/realism.md):
//   outdoor:    0.3 uT, spacing 2 m, 2.0 m below the board, one layer (buried pipes, cables)
//   indoor:     1.6 uT, spacing 1.0 m, 1.3 m below the board, storeys of 3.0 m: the survey of
//               55 UK homes (1.2 uT in room centres, 2.6 uT near corners, excursions to 10 uT)
//   industrial: 6.0 uT, spacing 2.0 m, 1.2 m below, storeys of 5.0 m (machinery, steel frames)
//   none:       no perturbation (the field is WMM's)
#include <array>
#include <cstdint>
#include <string>
#include <vector>
#include <limits>
#include <unordered_map>

#include "common/frames.h"

namespace navbench::sensormodel {

enum class EnvironmentKind { kNone, kOutdoor, kIndoor, kIndustrial };
constexpr auto enum_names(EnvironmentKind) {
  return std::array<std::pair<const char*, EnvironmentKind>, 4>{{{"none", EnvironmentKind::kNone},
                                                                 {"outdoor", EnvironmentKind::kOutdoor},
                                                                 {"indoor", EnvironmentKind::kIndoor},
                                                                 {"industrial", EnvironmentKind::kIndustrial}}};
}

// The environment's parameters, concrete.
struct EnvironmentParams {
  double spread_uT = 0.0;        // per-component standard deviation at the board's start height (uT)
  double spacing_m = 1.0;        // source lattice spacing (m)
  double distance_m = 1.0;       // from the board's start height down to the first source layer (m)
  double storey_m = 0.0;         // vertical spacing of source layers (m); 0 = one layer
};

// As a scenario states it: a kind, and any parameter set explicitly (NaN: the kind's value).
// `magnetic.environment: indoor` is short for `{kind: indoor}`.
struct EnvironmentSpec {
  EnvironmentKind kind = EnvironmentKind::kOutdoor;
  double spread_uT = std::numeric_limits<double>::quiet_NaN();
  double spacing_m = std::numeric_limits<double>::quiet_NaN();
  double distance_m = std::numeric_limits<double>::quiet_NaN();
  double storey_m = std::numeric_limits<double>::quiet_NaN();
  void from_scalar(const std::string& name);
  EnvironmentParams resolved() const;
  template <class V> void visit(V& v) {
    v("kind", kind, "magnetic environment preset");
    v("spread_uT", spread_uT, "per-component standard deviation at the board's start height (uT); default: the kind's", 0.0, 100.0);
    v("spacing_m", spacing_m, "spacing of the source lattice, about the correlation length (m); default: the kind's", 0.1, 100.0);
    v("distance_m", distance_m, "from the board's start height down to the first source layer (m); default: the kind's", 0.1, 100.0);
    v("storey_m", storey_m, "vertical spacing of source layers, a storey (m); 0 = one layer; default: the kind's", 0.0, 100.0);
  }
};

class MagneticEnvironment {
 public:
  // origin_n: the board's start position (ENU, m), the layers hang from its height; yaw0_rad:
  // the board's initial heading (ENU yaw from east); horizontal_field_uT: the local Earth
  // field's horizontal magnitude.
  MagneticEnvironment(const EnvironmentParams& params, const Vec3& origin_n, double yaw0_rad, double horizontal_field_uT,
                      std::uint64_t seed);
  static constexpr double kReferenceHorizontal_uT = 20.0;
  // The perturbation at p_n (ENU, uT).
  Vec3 field_uT(const Vec3& p_n);
  const EnvironmentParams& params() const { return params_; }

 private:
  struct Source {
    Vec3 position_m;
    Vec3 moment_Am2;
  };
  const Source& source(long layer, long i, long j);
  void gather(long storey, long ci, long cj);  // the sources that can reach the board's cell
  double layer_weight(double vertical_distance_m) const;
  Vec3 local(const Vec3& p_n) const;  // ENU -> the path's start frame
  EnvironmentParams params_;
  Vec3 origin_n_;
  double cos_yaw_ = 1.0, sin_yaw_ = 0.0, scale_ = 1.0;
  double z0_m_ = 0.0;
  std::uint64_t seed_;
  double moment_sigma_Am2_ = 0.0;
  std::unordered_map<std::uint64_t, Source> cache_;
  std::vector<Source> near_;
  std::array<long, 3> near_key_{};
  bool have_near_ = false;
};

}  // namespace navbench::sensormodel
