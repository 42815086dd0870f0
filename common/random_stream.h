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

// A run's seed combined with a key (a scenario's name, a board unit's name): different keys
// give unrelated seeds, the same key and seed the same one.
std::uint64_t keyed_seed(std::uint64_t seed, std::string_view key);

// The two seeds of one recording. Everything that happens once per recording (the world's
// motion, white noise, bias processes, the turn-on bias of this power-up, GNSS, the
// recorder) draws from `recording`, keyed by the scenario and the seed, so no two
// recordings share noise. The board's manufacturing errors (scale, misalignment, soft iron,
// temperature coefficients) draw from `unit`, keyed by the board unit and the seed, so
// recordings made with one physical board share them; without a unit each recording has a
// board of its own.
struct RecordingSeeds {
  std::uint64_t recording = 0;
  std::uint64_t unit = 0;
};
RecordingSeeds recording_seeds(std::string_view scenario, std::string_view unit, std::uint64_t seed);

}  // namespace navbench
