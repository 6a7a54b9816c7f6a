// The seeded generator the executive hands to each task (design: no task reads a random source).
// std::mt19937_64 is specified bit for bit by the standard; the distributions below are our own
// because std::normal_distribution differs between standard libraries.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace toponav::exec {

class Rng {
 public:
  explicit Rng(uint64_t seed = 1) : engine_(seed) {}

  // Seed for a named consumer derived from the run seed, so adding a task does not shift the
  // streams of the others.
  static uint64_t DeriveSeed(uint64_t run_seed, std::string_view name);

  uint64_t NextU64() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Standard normal by the Marsaglia polar method.
  double Normal();
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace toponav::exec
