#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/pipeline.h"
#include "bench/svg_plot.h"
#include "common/atomic_file.h"
#include "common/truth_io.h"

namespace navbench::cli {

void add_plot(CLI::App& app, Action& action) {
  struct Options {
    std::string in, out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("plot", "Draw a recording's truth path (top view, height over time) as an SVG");
  sub->add_option("--in", opt->in, "a simulation's output, or its answer/ folder (truth.csv)")->required();
  sub->add_option("--out", opt->out, "SVG file to write (default: DIR/truth.svg)");
  sub->callback([opt, &action] {
    action = [opt] {
      const Truth truth = read_truth_csv(bench::resolve_answer_dir(opt->in) / "truth.csv");
      bench::Series top{"truth", {}, {}, bench::palette(0)}, up{"truth", {}, {}, bench::palette(0)};
      for (const auto& s : truth.samples) {
        top.x.push_back(s.p_n.x());
        top.y.push_back(s.p_n.y());
        up.x.push_back(to_seconds(s.t_ns));
        up.y.push_back(s.p_n.z());
      }
      const bench::Plot map{"Truth path from above", "east (m)", "north (m)", {top}, {}, true, 640, 480};
      const bench::Plot height{"Height", "time (s)", "up (m)", {up}, {}, false, 640, 480};
      // two plots side by side in one SVG document
      const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1290\" height=\"480\">\n<g>" +
                              bench::svg_plot(map) + "</g>\n<g transform=\"translate(650,0)\">" + bench::svg_plot(height) +
                              "</g>\n</svg>\n";
      const std::string out = opt->out.empty() ? (std::filesystem::path(opt->in) / "truth.svg").string() : opt->out;
      write_file_atomic(out, svg);
      std::cout << "truth path drawn: " << out << "\n";
      return 0;
    };
  });
}

}  // namespace navbench::cli
