#include "common/gnss.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include <GeographicLib/LocalCartesian.hpp>
#include <fmt/format.h>

#include "common/csv.h"
#include "common/error.h"

namespace navbench {
namespace {

constexpr double kKnotsPerMps = 3600.0 / 1852.0;

std::string time_field(double utc_s) {
  const long centis = std::lround(utc_s * 100.0) % (86400L * 100);
  const long h = centis / 360000, m = centis / 6000 % 60, s = centis / 100 % 60, c = centis % 100;
  return fmt::format("{:02}{:02}{:02}.{:02}", h, m, s, c);
}

// ddmm.mmmmmmm,N or dddmm.mmmmmmm,E
std::string angle_field(double deg, int degree_digits, char positive, char negative) {
  const char hemisphere = deg < 0 ? negative : positive;
  const double a = std::abs(deg);
  long whole = static_cast<long>(std::floor(a));
  double minutes = (a - static_cast<double>(whole)) * 60.0;
  if (std::lround(minutes * 1e7) >= 600000000L) {  // rounding reached 60'
    ++whole;
    minutes = 0.0;
  }
  return fmt::format("{:0{}}{:010.7f},{}", whole, degree_digits, minutes, hemisphere);
}

std::string sentence(const std::string& body) { return "$" + body + nmea_checksum(body) + "\r\n"; }

std::vector<std::string> split_fields(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

struct BadSentence {
  std::string reason;
};

double number(const std::string& text, const char* field) {
  try {
    return parse_number(text, "", 0, field);
  } catch (const InputError&) {
    throw BadSentence{fmt::format("field '{}': '{}' is not a number", field, printable_excerpt(text))};
  }
}

// A finite value inside [lo, hi], else the sentence is bad (naming the field).
double in_range(double v, double lo, double hi, const char* field) {
  if (!(v >= lo && v <= hi)) throw BadSentence{fmt::format("field '{}': {} is outside [{}, {}]", field, v, lo, hi)};
  return v;
}

double parse_time(const std::string& t) {
  if (t.size() < 6) throw BadSentence{fmt::format("field 'time': '{}' is not hhmmss.ss", printable_excerpt(t))};
  const double h = number(t.substr(0, 2), "time"), m = number(t.substr(2, 2), "time"), s = number(t.substr(4), "time");
  if (h > 23 || m > 59 || s >= 61) throw BadSentence{fmt::format("field 'time': '{}' out of range", printable_excerpt(t))};
  return h * 3600 + m * 60 + s;
}

double parse_angle(const std::string& value, const std::string& hemisphere, int degree_digits, const char* field,
                   char positive, char negative) {
  // (d)ddmm[.mmmm]: exactly two digits of whole minutes before the decimal point
  const std::size_t point = value.find('.');
  const std::size_t whole_digits = point == std::string::npos ? value.size() : point;
  if (whole_digits != static_cast<std::size_t>(degree_digits + 2))
    throw BadSentence{fmt::format("field '{}': '{}' is not {}mm.mmmm", field, printable_excerpt(value), degree_digits == 2 ? "dd" : "ddd")};
  const double deg = number(value.substr(0, static_cast<std::size_t>(degree_digits)), field);
  const double min = number(value.substr(static_cast<std::size_t>(degree_digits)), field);
  if (min >= 60) throw BadSentence{fmt::format("field '{}': minutes {} >= 60", field, min)};
  if (hemisphere.size() != 1 || (hemisphere[0] != positive && hemisphere[0] != negative))
    throw BadSentence{fmt::format("field '{}': hemisphere '{}' is not {} or {}", field, printable_excerpt(hemisphere), positive, negative)};
  const double a = deg + min / 60.0;
  const double limit = degree_digits == 2 ? 90.0 : 180.0;  // latitude, longitude
  if (!(min >= 0) || !(a <= limit)) throw BadSentence{fmt::format("field '{}': {} deg is outside [0, {}]", field, a, limit)};
  return hemisphere[0] == negative ? -a : a;
}

// Checks framing and checksum; returns the fields of the body.
std::vector<std::string> checked_fields(const std::string& line) {
  if (line.empty() || line[0] != '$') throw BadSentence{"does not start with '$'"};
  const auto star = line.rfind('*');
  if (star == std::string::npos || star + 3 != line.size()) throw BadSentence{"no '*HH' checksum at the end"};
  const std::string body = line.substr(1, star - 1);
  const std::string expected = nmea_checksum(body).substr(1);
  if (line.substr(star + 1) != expected)
    throw BadSentence{fmt::format("checksum {} does not match the sentence ({})", line.substr(star + 1), expected)};
  return split_fields(body);
}

GnssFix parse_gga(const std::vector<std::string>& f) {
  if (f.size() != 15) throw BadSentence{fmt::format("GGA has {} fields, expected 15", f.size())};
  GnssFix fix;
  fix.utc_time_of_day_s = parse_time(f[1]);
  fix.lat_deg = parse_angle(f[2], f[3], 2, "latitude", 'N', 'S');
  fix.lon_deg = parse_angle(f[4], f[5], 3, "longitude", 'E', 'W');
  if (f[6] == "0") throw BadSentence{"field 'quality': 0 (no fix)"};
  in_range(number(f[6], "quality"), 1, 8, "quality");
  fix.satellites = static_cast<int>(in_range(number(f[7], "satellites"), 0, 99, "satellites"));
  fix.hdop = in_range(number(f[8], "hdop"), 0, 99.99, "hdop");
  if (f[10] != "M" || f[12] != "M") throw BadSentence{"field 'units': heights must be in M"};
  // from the Dead Sea to above airliners; beyond that a fix is a fault, not a place
  fix.height_m = in_range(number(f[9], "altitude"), -1000, 20000, "altitude") + in_range(number(f[11], "geoid_separation"), -200, 200, "geoid_separation");
  return fix;
}

// RMC's fields, held until the GGA of its epoch is found.
struct Rmc {
  long line = 0;
  double utc_time_of_day_s = 0.0;
  bool has_velocity = false;
  double speed_mps = 0.0, course_deg = 0.0;
  int day = 1, month = 1, year = 2026;
};

Rmc parse_rmc(const std::vector<std::string>& f, long line) {
  if (f.size() != 13) throw BadSentence{fmt::format("RMC has {} fields, expected 13", f.size())};
  if (f[2] != "A") throw BadSentence{"field 'status': not A (valid)"};
  Rmc r;
  r.line = line;
  r.utc_time_of_day_s = parse_time(f[1]);
  r.has_velocity = !f[7].empty() && !f[8].empty();
  if (r.has_velocity) {
    r.speed_mps = in_range(number(f[7], "speed"), 0, 1000, "speed") / kKnotsPerMps;
    r.course_deg = in_range(number(f[8], "course"), 0, 360, "course");
  }
  if (f[9].size() != 6) throw BadSentence{fmt::format("field 'date': '{}' is not ddmmyy", printable_excerpt(f[9]))};
  r.day = static_cast<int>(in_range(number(f[9].substr(0, 2), "date"), 1, 31, "date"));
  r.month = static_cast<int>(in_range(number(f[9].substr(2, 2), "date"), 1, 12, "date"));
  r.year = 2000 + static_cast<int>(number(f[9].substr(4, 2), "date"));
  return r;
}

bool same_epoch(double a_s, double b_s) { return std::abs(a_s - b_s) < 1e-3; }

void apply_rmc(const Rmc& r, GnssFix& fix) {
  fix.has_velocity = r.has_velocity;
  fix.speed_mps = r.speed_mps;
  fix.course_deg = r.course_deg;
  fix.day = r.day;
  fix.month = r.month;
  fix.year = r.year;
}

void add_damage(NmeaLog& log, long line, std::string reason) {
  ++log.damaged;
  if (log.first_damages.size() < 20) log.first_damages.push_back({line, std::move(reason)});
}

}  // namespace

std::string nmea_checksum(const std::string& body) {
  unsigned char sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  return fmt::format("*{:02X}", sum);
}

std::string format_gga(const GnssFix& fix) {
  return sentence(fmt::format("GPGGA,{},{},{},1,{:02},{:.1f},{:.3f},M,0.0,M,,", time_field(fix.utc_time_of_day_s),
                              angle_field(fix.lat_deg, 2, 'N', 'S'), angle_field(fix.lon_deg, 3, 'E', 'W'), fix.satellites,
                              fix.hdop, fix.height_m));
}

std::string format_rmc(const GnssFix& fix) {
  return sentence(fmt::format("GPRMC,{},A,{},{},{:.3f},{:.2f},{:02}{:02}{:02},,,A", time_field(fix.utc_time_of_day_s),
                              angle_field(fix.lat_deg, 2, 'N', 'S'), angle_field(fix.lon_deg, 3, 'E', 'W'),
                              fix.speed_mps * kKnotsPerMps, fix.course_deg, fix.day, fix.month, fix.year % 100));
}

NmeaLog read_nmea(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open NMEA log");
  NmeaLog log;
  std::optional<Rmc> waiting;  // an RMC read before its GGA
  bool last_fix_has_rmc = true;
  const auto unpaired = [&](const Rmc& r) {
    add_damage(log, r.line, fmt::format("RMC at {} has no GGA of the same time: its speed and course set aside", time_field(r.utc_time_of_day_s)));
  };
  for_each_data_line(in, [&](long line_no, const std::string& line) {
    ++log.sentences;
    try {
      const auto fields = checked_fields(line);
      const std::string type = fields[0].size() == 5 ? fields[0].substr(2) : "";
      if (type == "GGA") {
        log.fixes.push_back(parse_gga(fields));
        last_fix_has_rmc = false;
        if (waiting && same_epoch(waiting->utc_time_of_day_s, log.fixes.back().utc_time_of_day_s)) {
          apply_rmc(*waiting, log.fixes.back());
          last_fix_has_rmc = true;
        } else if (waiting) {
          unpaired(*waiting);
        }
        waiting.reset();
      } else if (type == "RMC") {
        const Rmc r = parse_rmc(fields, line_no);
        if (waiting) unpaired(*waiting);
        waiting.reset();
        if (!log.fixes.empty() && !last_fix_has_rmc && same_epoch(r.utc_time_of_day_s, log.fixes.back().utc_time_of_day_s)) {
          apply_rmc(r, log.fixes.back());
          last_fix_has_rmc = true;
        } else {
          waiting = r;
        }
      } else {
        ++log.ignored;
      }
    } catch (const BadSentence& bad) {
      add_damage(log, line_no, bad.reason);
    }
  });
  if (waiting) unpaired(*waiting);
  return log;
}

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian frame;
};

LocalFrame::LocalFrame(double lat_deg, double lon_deg, double height_m)
    : impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(lat_deg, lon_deg, height_m)})) {}
LocalFrame::~LocalFrame() = default;

Vec3 LocalFrame::to_enu(double lat_deg, double lon_deg, double height_m) const {
  Vec3 p;
  impl_->frame.Forward(lat_deg, lon_deg, height_m, p.x(), p.y(), p.z());
  return p;
}

void LocalFrame::to_geodetic(const Vec3& p_n, double& lat_deg, double& lon_deg, double& height_m) const {
  impl_->frame.Reverse(p_n.x(), p_n.y(), p_n.z(), lat_deg, lon_deg, height_m);
}

}  // namespace navbench
