// The BROAD importer. HDF5's own binary parser is not navbench's to harden (its file format
// reader has a long record of crashes on corrupted files, fixed upstream); what navbench owns
// is what it does with a well-formed HDF5 file of the wrong content. So the input describes a
// file, which is written with the HDF5 library and then imported: each dataset present or
// missing, of any rank, width, row count and element type, values including NaN and
// infinities, the sampling rate attribute of any type and value.
#include <fuzzer/FuzzedDataProvider.h>

#include <H5Cpp.h>

#include "bench/realdata/broad_import.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace {

void write_dataset(H5::H5File& h5, const char* name, int natural_cols, FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange(0, 9) == 0) return;  // missing
  const int rank = in.ConsumeIntegralInRange(0, 9) == 0 ? in.ConsumeIntegralInRange(1, 3) : (natural_cols == 1 ? 1 : 2);
  const int cols = in.ConsumeIntegralInRange(0, 9) == 0 ? in.ConsumeIntegralInRange(0, 5) : natural_cols;
  const hsize_t rows = in.ConsumeIntegralInRange<hsize_t>(0, 40);
  hsize_t dims[3] = {rows, static_cast<hsize_t>(cols), 2};
  const H5::DataSpace space(rank, dims);
  const hsize_t count = rows * (rank >= 2 ? static_cast<hsize_t>(cols) : 1) * (rank == 3 ? 2 : 1);
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0: {  // integers (the movement flags' natural type, or a wrong one elsewhere)
      std::vector<unsigned char> v(count);
      for (auto& x : v) x = in.ConsumeIntegralInRange<unsigned char>(0, 3);
      h5.createDataSet(name, H5::PredType::NATIVE_UCHAR, space).write(v.data(), H5::PredType::NATIVE_UCHAR);
      break;
    }
    case 1: {  // a one-byte enum as h5py writes booleans
      H5::EnumType type(sizeof(unsigned char));
      unsigned char f = 0, t = 1;
      type.insert("FALSE", &f);
      type.insert("TRUE", &t);
      std::vector<unsigned char> v(count);
      for (auto& x : v) x = in.ConsumeIntegralInRange<unsigned char>(0, 2);
      h5.createDataSet(name, type, space).write(v.data(), type);
      break;
    }
    case 2: {  // a string type
      const H5::StrType type(H5::PredType::C_S1, 4);
      std::vector<char> v(count * 4, 'x');
      h5.createDataSet(name, type, space).write(v.data(), type);
      break;
    }
    default: {  // doubles: any bit pattern, so NaN, infinities and huge values
      std::vector<double> v(count);
      for (auto& x : v) x = in.ConsumeBool() ? in.ConsumeFloatingPointInRange(-20.0, 20.0) : in.ConsumeFloatingPoint<double>();
      h5.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space).write(v.data(), H5::PredType::NATIVE_DOUBLE);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (H5::Exception::dontPrint(), true);  // the importer's errors say enough
  (void)quiet;
  FuzzedDataProvider in(data, size);
  const auto path = navbench::fuzz::input_file(nullptr, 0, "trial.hdf5");
  {
    H5::H5File h5(path.string(), H5F_ACC_TRUNC);
    for (const auto& [name, cols] : {std::pair{"imu_gyr", 3}, std::pair{"imu_acc", 3}, std::pair{"imu_mag", 3},
                                     std::pair{"opt_quat", 4}, std::pair{"opt_pos", 3}, std::pair{"movement", 1}})
      write_dataset(h5, name, cols, in);
    if (in.ConsumeIntegralInRange(0, 9) != 0) {
      if (in.ConsumeBool()) {
        const double rate = in.ConsumeBool() ? 286.0 : in.ConsumeFloatingPoint<double>();
        h5.createAttribute("sampling_rate", H5::PredType::NATIVE_DOUBLE, H5::DataSpace()).write(H5::PredType::NATIVE_DOUBLE, &rate);
      } else {
        const int rate = in.ConsumeIntegral<int>();
        h5.createAttribute("sampling_rate", H5::PredType::NATIVE_INT, H5::DataSpace()).write(H5::PredType::NATIVE_INT, &rate);
      }
    }
  }
  try {
    (void)navbench::realdata::read_broad_trial(path);
  } catch (const std::exception&) {
  }
  return 0;
}
