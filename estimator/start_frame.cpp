#include "estimator/start_frame.h"

#include <cmath>
#include <numbers>

#include "common/earth_field.h"

namespace navbench::estimator {

StartFrame::StartFrame(const Vec3& origin_n, double heading_rad)
    : origin_n_(origin_n),
      heading_rad_(heading_rad),
      q_ns_(Eigen::AngleAxisd(heading_rad, Vec3::UnitZ())),
      R_ns_(q_ns_.toRotationMatrix()) {}

double field_direction_enu_rad(const SessionInfo& session) {
  if (!session.has_origin) return std::numbers::pi / 2.0;
  const Vec3 field_n_uT =
      EarthField().field_n_uT(session.origin_lat_deg, session.origin_lon_deg, session.origin_height_m, session.date_year);
  return std::atan2(field_n_uT.y(), field_n_uT.x());
}

double start_heading_rad(const Vec3& mean_f_b, const Vec3& mean_b_b, const SessionInfo& session, bool level) {
  const Vec3 level_field = level ? Vec3(Quat::FromTwoVectors(mean_f_b.normalized(), Vec3::UnitZ()) * mean_b_b) : mean_b_b;
  const double field_in_start_frame = std::atan2(level_field.y(), level_field.x());
  return std::remainder(field_direction_enu_rad(session) - field_in_start_frame, 2.0 * std::numbers::pi);
}

}  // namespace navbench::estimator
