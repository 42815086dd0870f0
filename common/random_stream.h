#pragma once
// Named random streams. Every noise source draws from its own stream, seeded from the
// scenario seed and the stream's name, so adding a noise source never changes the draws of
// another, and results are byte-identical on every run, platform and thread count
// (no std:: distributions, whose output is implementation-defined).
#include <cstdint>
#include <string_view>

namespace navbench {

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::string_view name);

  std::uint64_t next_u64();
  double uniform();                     // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  double normal();                      // standard normal (Box-Muller)
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::uint64_t s_[4];
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

// FNV-1a 64-bit hash: stable across platforms, used to turn stream names into seeds.
std::uint64_t stable_hash(std::string_view text);

}  // namespace navbench
