#include "common/gnss.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/random_stream.h"

namespace navbench {
namespace {

std::filesystem::path write_nmea_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The textbook GGA sentence (NMEA 0183 documentation), checksum 47.
TEST(Nmea, ReadsTheTextbookSentence) {
  EXPECT_EQ(nmea_checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "*47");
  const auto log = read_nmea(write_nmea_file("nb_textbook.nmea", "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n"));
  ASSERT_EQ(log.fixes.size(), 1u) << (log.first_damages.empty() ? "" : log.first_damages[0].reason);
  EXPECT_NEAR(log.fixes[0].lat_deg, 48 + 7.038 / 60, 1e-12);
  EXPECT_NEAR(log.fixes[0].lon_deg, 11 + 31.0 / 60, 1e-12);
  EXPECT_NEAR(log.fixes[0].height_m, 545.4 + 46.9, 1e-9);
  EXPECT_NEAR(log.fixes[0].utc_time_of_day_s, 12 * 3600 + 35 * 60 + 19, 1e-9);
}

// Written fixes pass the strict reader and come back within 1 mm in ENU.
TEST(Nmea, RoundTripsWithin1mmInEnu) {
  const LocalFrame frame(47.3769, 8.5417, 408.0);
  RandomStream rng(11, "nmea.round_trip");
  std::string text;
  std::vector<Vec3> written;
  for (int i = 0; i < 500; ++i) {
    const Vec3 p(rng.uniform(-5000, 5000), rng.uniform(-5000, 5000), rng.uniform(-50, 300));
    GnssFix fix;
    frame.to_geodetic(p, fix.lat_deg, fix.lon_deg, fix.height_m);
    fix.utc_time_of_day_s = 36000 + i;
    fix.speed_mps = rng.uniform(0, 30);
    fix.course_deg = rng.uniform(0, 359.99);
    text += format_gga(fix) + format_rmc(fix);
    written.push_back(p);
  }
  const NmeaLog log = read_nmea(write_nmea_file("nb_round_trip.nmea", text));
  EXPECT_EQ(log.damaged, 0) << (log.first_damages.empty() ? "" : log.first_damages[0].reason);
  ASSERT_EQ(log.fixes.size(), written.size());
  double worst = 0;
  for (std::size_t i = 0; i < written.size(); ++i) {
    const auto& f = log.fixes[i];
    worst = std::max(worst, (frame.to_enu(f.lat_deg, f.lon_deg, f.height_m) - written[i]).norm());
  }
  EXPECT_LT(worst, 1e-3);
  RandomStream again(11, "nmea.round_trip");
  for (std::size_t i = 0; i < written.size(); ++i) {
    for (int k = 0; k < 3; ++k) again.uniform(0, 1);
    const double speed = again.uniform(0, 30), course = again.uniform(0, 359.99);
    ASSERT_TRUE(log.fixes[i].has_velocity) << i;
    EXPECT_NEAR(log.fixes[i].speed_mps, speed, 0.0005 / 1.9438445) << i;  // 3 decimals of knots
    EXPECT_NEAR(log.fixes[i].course_deg, course, 0.005) << i;
  }
  EXPECT_EQ(log.fixes[0].day, 1);
  EXPECT_EQ(log.fixes[0].year, 2026);
}

TEST(Nmea, DamagedSentencesAreCountedWithTheirLineAndSkipped) {
  GnssFix fix;
  fix.lat_deg = 47.5;
  fix.lon_deg = -8.25;
  const std::string good = format_gga(fix);
  std::string bad_checksum = good;
  bad_checksum[good.size() - 3] = bad_checksum[good.size() - 3] == '0' ? '1' : '0';
  const std::string text = good + bad_checksum + "$GPGGA,100000.00,4730.0000000,X,00815.0000000,W,1,08,0.9,1.0,M,0.0,M,,*00\r\n" +
                           "$GPGSV,1,1,00*79\r\n" + good;
  const NmeaLog log = read_nmea(write_nmea_file("nb_damaged.nmea", text));
  EXPECT_EQ(log.fixes.size(), 2u);
  EXPECT_EQ(log.damaged, 2);
  EXPECT_EQ(log.ignored, 1);
  ASSERT_EQ(log.first_damages.size(), 2u);
  EXPECT_EQ(log.first_damages[0].line, 2);
  EXPECT_NE(log.first_damages[0].reason.find("checksum"), std::string::npos);
  EXPECT_EQ(log.first_damages[1].line, 3);
  EXPECT_NEAR(log.fixes[0].lon_deg, -8.25, 1e-9);
}

std::string rmc(double utc_s, const std::string& speed_knots, const std::string& course_deg) {
  GnssFix fix;
  fix.utc_time_of_day_s = utc_s;
  std::string text = format_rmc(fix);
  // the written speed and course fields (8th and 9th) replaced, the checksum made again
  std::vector<std::string> fields;
  std::string body = text.substr(1, text.find('*') - 1);
  for (std::size_t start = 0, comma; ; start = comma + 1) {
    comma = body.find(',', start);
    fields.push_back(body.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
  }
  fields[7] = speed_knots;
  fields[8] = course_deg;
  body.clear();
  for (std::size_t i = 0; i < fields.size(); ++i) body += (i ? "," : "") + fields[i];
  return "$" + body + nmea_checksum(body) + "\r\n";
}

std::string gga_at(double utc_s) {
  GnssFix fix;
  fix.utc_time_of_day_s = utc_s;
  fix.lat_deg = 47.5;
  return format_gga(fix);
}

// Receivers send RMC before or after GGA: the velocity joins the fix of the same time either
// way, never the neighbouring epoch's; an RMC whose GGA is missing is damage, named.
TEST(Nmea, RmcJoinsTheGgaOfTheSameTimeWhicheverComesFirst) {
  const std::string text = rmc(100, "2.000", "90.00") + gga_at(100) +   // RMC first
                           gga_at(101) + rmc(101, "4.000", "180.00") +  // GGA first
                           rmc(102, "6.000", "270.00") +                // its GGA lost
                           gga_at(103) + rmc(103, "", "") +             // at rest, no course
                           gga_at(104);                                 // no RMC at all
  const NmeaLog log = read_nmea(write_nmea_file("nb_rmc_order.nmea", text));
  ASSERT_EQ(log.fixes.size(), 4u);
  EXPECT_TRUE(log.fixes[0].has_velocity);
  EXPECT_NEAR(log.fixes[0].speed_mps, 2.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_DOUBLE_EQ(log.fixes[0].course_deg, 90.0);
  EXPECT_TRUE(log.fixes[1].has_velocity);
  EXPECT_DOUBLE_EQ(log.fixes[1].course_deg, 180.0);
  EXPECT_FALSE(log.fixes[2].has_velocity);  // 103: the empty fields say nothing
  EXPECT_FALSE(log.fixes[3].has_velocity);
  EXPECT_DOUBLE_EQ(log.fixes[3].utc_time_of_day_s, 104.0);
  ASSERT_EQ(log.damaged, 1);
  EXPECT_EQ(log.first_damages[0].line, 5);
  EXPECT_NE(log.first_damages[0].reason.find("no GGA of the same time"), std::string::npos) << log.first_damages[0].reason;
}

TEST(Nmea, MinutesMustHaveTwoWholeDigits) {
  const std::string body = "GPGGA,100000.00,47022.6139696,N,008032.5009066,E,1,09,0.9,411.766,M,0.0,M,,";
  const NmeaLog log = read_nmea(write_nmea_file("nb_minutes.nmea", "$" + body + nmea_checksum(body) + "\r\n"));
  EXPECT_EQ(log.fixes.size(), 0u);
  ASSERT_EQ(log.first_damages.size(), 1u);
  EXPECT_NE(log.first_damages[0].reason.find("latitude"), std::string::npos);
}

// Fields with a valid checksum but impossible values (a receiver's fault, a hand-edited file)
// are damaged sentences naming the field, never a fix at latitude 99.
TEST(Nmea, ValuesOutsideTheirRangeAreDamagedSentences) {
  auto gga = [](const std::string& lat, const std::string& lon, const std::string& quality, const std::string& hdop,
                const std::string& altitude) {
    const std::string body = "GPGGA,100000.00," + lat + ",N," + lon + ",E," + quality + ",09," + hdop + "," + altitude + ",M,0.0,M,,";
    return "$" + body + nmea_checksum(body) + "\r\n";
  };
  const std::string good_lat = "4722.6139696", good_lon = "00832.5009066";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {gga("9900.0000000", good_lon, "1", "0.9", "411.0"), "latitude"},
      {gga("9000.5000000", good_lon, "1", "0.9", "411.0"), "latitude"},
      {gga(good_lat, "18100.0000000", "1", "0.9", "411.0"), "longitude"},
      {gga(good_lat, good_lon, "9", "0.9", "411.0"), "quality"},
      {gga(good_lat, good_lon, "1", "-1.0", "411.0"), "hdop"},
      {gga(good_lat, good_lon, "1", "nan", "411.0"), "hdop"},
      {gga(good_lat, good_lon, "1", "0.9", "1e9"), "altitude"},
  };
  for (const auto& [text, field] : cases) {
    const NmeaLog log = read_nmea(write_nmea_file("nb_range.nmea", text));
    EXPECT_EQ(log.fixes.size(), 0u) << text;
    ASSERT_EQ(log.first_damages.size(), 1u) << text;
    EXPECT_NE(log.first_damages[0].reason.find(field), std::string::npos) << log.first_damages[0].reason;
  }
  EXPECT_EQ(read_nmea(write_nmea_file("nb_range_ok.nmea", gga(good_lat, good_lon, "1", "0.9", "411.0"))).fixes.size(), 1u);
}

}  // namespace
}  // namespace navbench
