#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "common/atomic_file.h"
#include "common/earth_field.h"

namespace navbench::cli {

void add_convert_wmm(CLI::App& app, Action& action) {
  struct Options {
    std::string cof, out, name = "wmm2025";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("convert-wmm", "Convert NOAA's WMM.COF into GeographicLib's magnetic model files");
  sub->add_option("--cof", opt->cof, "NOAA coefficient file (e.g. ../shared/data/wmm/WMM2025.COF)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "output directory (the project's is data/magnetic)")->required();
  sub->add_option("--name", opt->name, "model name (files NAME.wmm, NAME.wmm.cof)");
  sub->callback([opt, &action] {
    action = [opt] {
      const auto files = convert_wmm_cof(opt->cof, opt->name);
      const std::filesystem::path dir(opt->out);
      write_file_atomic(dir / (opt->name + ".wmm"), files.metadata);
      write_file_atomic(dir / (opt->name + ".wmm.cof"), files.coefficients);
      std::cout << fmt::format("{} -> {}/{}.wmm (+ .cof, {} bytes)\n", opt->cof, opt->out, opt->name, files.coefficients.size());
      return 0;
    };
  });
}

}  // namespace navbench::cli
