#pragma once
// The GNSS receiver: truth position plus white and first-order Gauss-Markov errors (named
// streams gnss.white, gnss.correlated), at the scenario's rate, none during outages; the
// correlated error keeps evolving through an outage, as a real receiver's does. Its speed and
// course over ground (RMC) are the truth's horizontal velocity plus a white error (stream
// gnss.velocity): a receiver measures them from the carrier's Doppler shift, not from
// differenced positions, so they do not share the position's slow error.
#include <vector>

#include "common/gnss.h"
#include "common/truth.h"
#include "sensormodel/sensor_spec.h"

namespace navbench::sensormodel {

struct GnssRecord {
  std::vector<GnssFix> fixes;
  std::vector<TimeNs> t_ns;       // time of validity of each fix (since t = 0)
  std::vector<Vec3> error_n;      // true error of each fix, ENU (m): the answer key
};

GnssRecord simulate_gnss(const SensorSpec& sensors, const Truth& truth, std::uint64_t seed);

// UTC calendar date of a decimal year (day resolution).
void date_of_year(double decimal_year, int& year, int& month, int& day);

}  // namespace navbench::sensormodel
