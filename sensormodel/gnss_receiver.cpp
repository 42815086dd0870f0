#include "sensormodel/gnss_receiver.h"

#include <cmath>

#include "common/frames.h"
#include "common/random_stream.h"

namespace navbench::sensormodel {

void date_of_year(double decimal_year, int& year, int& month, int& day) {
  year = static_cast<int>(std::floor(decimal_year));
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  const int lengths[12] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int day_of_year = static_cast<int>(std::floor((decimal_year - year) * (leap ? 366 : 365)));
  month = 1;
  while (month < 12 && day_of_year >= lengths[month - 1]) day_of_year -= lengths[month++ - 1];
  day = day_of_year + 1;
}

GnssRecord simulate_gnss(const SensorSpec& sensors, const Truth& truth, std::uint64_t seed) {
  GnssRecord out;
  const GnssSpec& g = sensors.gnss;
  if (!g.enabled) return out;
  RandomStream white(seed, "gnss.white"), correlated(seed, "gnss.correlated"), doppler(seed, "gnss.velocity");
  const LocalFrame frame(truth.origin.lat_deg, truth.origin.lon_deg, truth.origin.height_m);
  int year = 0, month = 0, day = 0;
  date_of_year(sensors.date_year, year, month, day);
  const double period_s = 1.0 / g.rate_hz;
  const double phi = std::exp(-period_s / g.correlation_time_s);
  const Vec3 sigma_gm(g.correlated_sigma_h_m, g.correlated_sigma_h_m, g.correlated_sigma_v_m);
  const Vec3 sigma_white(g.white_sigma_h_m, g.white_sigma_h_m, g.white_sigma_v_m);
  // The horizontal error is isotropic, so it is drawn in the frame of the path's start (x
  // along the board's initial heading) and turned into ENU: a scenario turned to face
  // another way gets the same error relative to its path, as it meets the same magnetic
  // environment (magnetic_environment.h).
  const Eigen::AngleAxisd path_to_enu(initial_yaw_rad(truth), Vec3::UnitZ());
  // the Gauss-Markov state starts in its steady state
  Vec3 gm;
  for (int i = 0; i < 3; ++i) gm[i] = sigma_gm[i] * correlated.normal();
  const auto epochs = static_cast<long>(std::floor(truth.duration_s * g.rate_hz + 1e-9));
  for (long k = 0; k <= epochs; ++k) {
    const double t = static_cast<double>(k) * period_s;
    if (k > 0)
      for (int i = 0; i < 3; ++i) gm[i] = phi * gm[i] + sigma_gm[i] * std::sqrt(1.0 - phi * phi) * correlated.normal();
    Vec3 error = gm;
    for (int i = 0; i < 3; ++i) error[i] += sigma_white[i] * white.normal();
    error = path_to_enu * error;
    // the Doppler velocity's error, horizontal, drawn like the position's (in the path's frame)
    const Vec3 velocity_error = path_to_enu * Vec3(g.velocity_sigma_mps * doppler.normal(), g.velocity_sigma_mps * doppler.normal(), 0.0);
    bool out_of_view = false;
    for (const auto& o : g.outages) out_of_view |= t >= o.start_s && t < o.end_s;
    if (out_of_view) continue;
    const TimeNs t_ns = from_seconds(t);
    // latency: the receiver tags at t the position it solved for at t - latency
    const TruthSample s = interpolate_truth(truth, from_seconds(std::max(t - g.latency_s, 0.0)));
    GnssFix fix;
    frame.to_geodetic(s.p_n + error, fix.lat_deg, fix.lon_deg, fix.height_m);
    fix.utc_time_of_day_s = std::fmod(g.start_utc_s + t, 86400.0);
    const Vec3 v_n = s.v_n + velocity_error;
    fix.speed_mps = std::hypot(v_n.x(), v_n.y());
    double course = std::atan2(v_n.x(), v_n.y()) * kDegPerRad;
    fix.course_deg = course < 0 ? course + 360.0 : course;
    fix.has_velocity = true;
    fix.hdop = 0.9;
    fix.satellites = 9;
    fix.year = year;
    fix.month = month;
    fix.day = day;
    out.fixes.push_back(fix);
    out.t_ns.push_back(t_ns);
    // the answer key: what the fix is off by at its tag (latency included)
    out.error_n.push_back(g.latency_s > 0 ? Vec3(s.p_n + error - interpolate_truth(truth, t_ns).p_n) : error);
  }
  return out;
}

}  // namespace navbench::sensormodel
