#include "bench/realdata/broad_import.h"

#include <cmath>

#include <H5Cpp.h>
#include <fmt/format.h>

#include "common/error.h"
#include "common/imu_io.h"

namespace navbench::realdata {
namespace {

struct Table {
  std::vector<double> values;  // row-major
  hsize_t rows = 0, cols = 0;
};

std::string where(const std::filesystem::path& file, const std::string& name) { return fmt::format("{}: dataset '{}'", file.string(), name); }

H5::DataSet open_dataset(const H5::H5File& h5, const std::filesystem::path& file, const std::string& name) {
  if (!h5.nameExists(name)) throw InputError(where(file, name) + " is missing");
  return h5.openDataSet(name);
}

Table read_doubles(const H5::H5File& h5, const std::filesystem::path& file, const std::string& name, hsize_t cols) {
  const H5::DataSet ds = open_dataset(h5, file, name);
  if (ds.getTypeClass() != H5T_FLOAT) throw InputError(where(file, name) + " is not floating point");
  const H5::DataSpace space = ds.getSpace();
  hsize_t dims[2] = {0, 0};
  const int rank = space.getSimpleExtentNdims();
  if (rank != 2) throw InputError(where(file, name) + fmt::format(" has rank {}, expected N x {}", rank, cols));
  space.getSimpleExtentDims(dims);
  if (dims[1] != cols) throw InputError(where(file, name) + fmt::format(" is {} x {}, expected N x {}", dims[0], dims[1], cols));
  Table t{std::vector<double>(dims[0] * dims[1]), dims[0], dims[1]};
  ds.read(t.values.data(), H5::PredType::NATIVE_DOUBLE);
  return t;
}

// BROAD's `movement` is a one-byte boolean enum (h5py's FALSE = 0, TRUE = 1).
std::vector<bool> read_flags(const H5::H5File& h5, const std::filesystem::path& file, const std::string& name) {
  const H5::DataSet ds = open_dataset(h5, file, name);
  const H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 1) throw InputError(where(file, name) + " is not a vector");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  std::vector<unsigned char> raw(n);
  const H5T_class_t cls = ds.getTypeClass();
  if (cls == H5T_ENUM) {
    const H5::EnumType type = ds.getEnumType();
    if (type.getSize() != 1) throw InputError(where(file, name) + " is an enum wider than one byte");
    ds.read(raw.data(), type);
  } else if (cls == H5T_INTEGER) {
    ds.read(raw.data(), H5::PredType::NATIVE_UCHAR);
  } else {
    throw InputError(where(file, name) + " is neither a boolean enum nor an integer");
  }
  std::vector<bool> flags(n);
  for (hsize_t i = 0; i < n; ++i) {
    if (raw[i] > 1) throw InputError(where(file, name) + fmt::format(" holds {} at row {}; expected 0 or 1", int(raw[i]), i));
    flags[i] = raw[i] == 1;
  }
  return flags;
}

double read_rate(const H5::H5File& h5, const std::filesystem::path& file) {
  if (!h5.attrExists("sampling_rate")) throw InputError(file.string() + ": attribute 'sampling_rate' is missing");
  const H5::Attribute a = h5.openAttribute("sampling_rate");
  double rate = 0.0;
  a.read(H5::PredType::NATIVE_DOUBLE, &rate);
  if (!std::isfinite(rate) || rate <= 0 || rate > 1e5) throw InputError(file.string() + fmt::format(": attribute 'sampling_rate' is {}", rate));
  return rate;
}

Vec3 row3(const Table& t, hsize_t r) { return {t.values[r * 3], t.values[r * 3 + 1], t.values[r * 3 + 2]}; }

}  // namespace

BroadTrial read_broad_trial(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": no such file");
  try {
    H5::Exception::dontPrint();
    const H5::H5File h5(file.string(), H5F_ACC_RDONLY);
    const double rate_hz = read_rate(h5, file);
    const Table gyr = read_doubles(h5, file, "imu_gyr", 3), acc = read_doubles(h5, file, "imu_acc", 3), mag = read_doubles(h5, file, "imu_mag", 3);
    const Table quat = read_doubles(h5, file, "opt_quat", 4), pos = read_doubles(h5, file, "opt_pos", 3);
    const std::vector<bool> movement = read_flags(h5, file, "movement");
    const hsize_t n = gyr.rows;
    for (const auto& [name, rows] : {std::pair{"imu_acc", acc.rows}, std::pair{"imu_mag", mag.rows}, std::pair{"opt_quat", quat.rows},
                                     std::pair{"opt_pos", pos.rows}, std::pair{"movement", hsize_t(movement.size())}})
      if (rows != n) throw InputError(where(file, name) + fmt::format(" has {} rows, imu_gyr has {}", rows, n));
    if (n < 2) throw InputError(where(file, "imu_gyr") + " has fewer than two samples");
    BroadTrial trial;
    trial.recording.session = {"BROAD", kBroadCitation, rate_hz, true};
    trial.recording.samples.resize(n);
    trial.answer.samples.resize(n);
    for (hsize_t k = 0; k < n; ++k) {
      const TimeNs t_ns = from_seconds(static_cast<double>(k) / rate_hz);
      ImuSample& s = trial.recording.samples[k];
      s.t_ns = t_ns;
      s.omega_b_rads = row3(gyr, k);
      s.f_b_mps2 = row3(acc, k);
      s.b_b_uT = row3(mag, k);
      s.valid = s.omega_b_rads.allFinite() && s.f_b_mps2.allFinite() && s.b_b_uT->allFinite();
      OrientationTruthSample& a = trial.answer.samples[k];
      a.t_ns = t_ns;
      a.scored = movement[k];
      const Quat q(quat.values[k * 4], quat.values[k * 4 + 1], quat.values[k * 4 + 2], quat.values[k * 4 + 3]);
      if (q.coeffs().allFinite() && q.norm() > 0.5) a.q_nb = q.normalized();  // NaN: markers hidden
      if (const Vec3 p = row3(pos, k); p.allFinite()) a.p_n_m = p;
    }
    return trial;
  } catch (const H5::Exception& e) {
    throw InputError(fmt::format("{}: not a readable HDF5 file ({})", file.string(), e.getDetailMsg()));
  }
}

void write_imported(const std::filesystem::path& out, const ImuRecording& recording, const OrientationTruth* answer) {
  std::filesystem::create_directories(out / "recording");
  write_imu_csv(out / "recording" / "imu.csv", recording, "navbench imu.csv imported from " + recording.session.source);
  write_imu_session(out / "recording" / "imu_session.json", recording.session);
  std::filesystem::create_directories(out / "answer");
  if (answer) write_orientation_truth(out / "answer" / "orientation.csv", *answer);
}

}  // namespace navbench::realdata
