#pragma once
// GNSS fixes as a receiver reports them (geodetic, UTC time of day), the NMEA 0183 GGA and
// RMC sentences that carry them, and their conversion into the local ENU frame.
//
// Sentences: $GPGGA,hhmmss.ss,ddmm.mmmmmmm,N,dddmm.mmmmmmm,E,1,ss,h.h,alt,M,0.0,M,,*CS
//            $GPRMC,hhmmss.ss,A,ddmm.mmmmmmm,N,dddmm.mmmmmmm,E,knots,course,ddmmyy,,,A*CS
// Latitude and longitude carry 7 decimals of minutes (0.2 mm), heights 3 decimals. The GGA
// altitude is written as the ellipsoidal height with a geoid separation of 0 (navbench has
// no geoid model; a reader adds both fields, so the height round-trips).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/frames.h"
#include "common/time.h"

namespace navbench {

struct GnssFix {
  double utc_time_of_day_s = 0.0;  // time of validity (s since midnight UTC)
  double lat_deg = 0.0, lon_deg = 0.0, height_m = 0.0;  // WGS84, ellipsoidal height (m)
  bool has_velocity = false;       // an RMC of the same time gave speed and course
  double speed_mps = 0.0;          // over ground (m/s)
  double course_deg = 0.0;         // over ground, from north clockwise (deg)
  int satellites = 8;
  double hdop = 1.0;
  int day = 1, month = 1, year = 2026;  // UTC date (RMC)
};

// "*HH": XOR of the characters between '$' and '*'.
std::string nmea_checksum(const std::string& body);
std::string format_gga(const GnssFix& fix);  // with CR LF
std::string format_rmc(const GnssFix& fix);  // with CR LF

struct NmeaDamage {
  long line = 0;
  std::string reason;
};

struct NmeaLog {
  std::vector<GnssFix> fixes;  // one per GGA (with the speed, course and date of the RMC of the same time, before or after it)
  long sentences = 0, damaged = 0, ignored = 0;  // ignored: other sentence types
  std::vector<NmeaDamage> first_damages;         // up to 20
};

// Strict reader: '$', checksum, field count and every field checked; a damaged sentence is
// counted, reported with its line number and skipped. An RMC joins the GGA of the same time
// (receivers send either first); one without such a GGA is damaged (its velocity would
// otherwise be given to another moment's position). Empty speed or course fields (a receiver
// at rest may leave the course empty) give the fix no velocity.
NmeaLog read_nmea(const std::filesystem::path& path);

// Geodetic <-> local ENU at an origin (GeographicLib::LocalCartesian).
class LocalFrame {
 public:
  LocalFrame(double lat_deg, double lon_deg, double height_m);
  ~LocalFrame();
  LocalFrame(const LocalFrame&) = delete;
  LocalFrame& operator=(const LocalFrame&) = delete;
  Vec3 to_enu(double lat_deg, double lon_deg, double height_m) const;
  void to_geodetic(const Vec3& p_n, double& lat_deg, double& lon_deg, double& height_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace navbench
