#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/realdata/broad_import.h"
#include "bench/realdata/xio_import.h"

namespace navbench::cli {

void add_import(CLI::App& app, Action& action) {
  struct Options {
    std::string file, out;
  };
  CLI::App* sub = app.add_subcommand("import", "Turn another data set's recording into a navbench recording (OUT/recording) and answer key (OUT/answer)");
  sub->require_subcommand(1);
  for (const std::string kind : {"broad", "xio"}) {
    auto opt = std::make_shared<Options>();
    CLI::App* s = sub->add_subcommand(kind, kind == "broad" ? "a BROAD trial (HDF5): imu.csv, imu_session.json; answer/orientation.csv"
                                                            : "an x-io gait recording (CSV): imu.csv, imu_session.json");
    s->add_option("file", opt->file, kind == "broad" ? "the trial's .hdf5 file" : "the walk's .csv file")->required();
    s->add_option("--out", opt->out, "output directory")->required();
    s->callback([opt, kind, &action] {
      action = [opt, kind] {
        if (kind == "broad") {
          const auto trial = realdata::read_broad_trial(opt->file);
          realdata::write_imported(opt->out, trial.recording, &trial.answer);
          std::cout << fmt::format("imported {} samples at {:.3f} Hz into {}\n", trial.recording.samples.size(),
                                   trial.recording.session.sample_rate_hz, opt->out);
        } else {
          const auto walk = realdata::read_xio_walk(opt->file);
          realdata::write_imported(opt->out, walk.recording, nullptr);
          std::cout << fmt::format("imported {} samples (about {:.1f} Hz; {} repeated rows dropped) into {}\n", walk.recording.samples.size(),
                                   walk.recording.session.sample_rate_hz, walk.repeated_rows, opt->out);
        }
        return 0;
      };
    });
  }
}

}  // namespace navbench::cli
