#pragma once
// A scenario's CI gate, owned by the bench: the medians over seeds it must hold, per
// estimator (docs/ci.md). Read by the scenario loader (bench/scenario.h).
#include <map>
#include <string>

namespace navbench::bench {

struct GateSpec {
  // estimator -> metric -> largest accepted median over seeds (unit of the metric); a metric
  // named min_METRIC is the smallest accepted median
  std::map<std::string, std::map<std::string, double>> expect;
  template <class V> void visit(V& v) {
    v("expect", expect, "CI gate: estimator -> metric -> largest accepted median over seeds", 0.0, 1e9);
  }
};

}  // namespace navbench::bench
