#include "exec/rng.h"

#include <cmath>

#include "exec/hash.h"

namespace toponav::exec {

uint64_t Rng::DeriveSeed(uint64_t run_seed, std::string_view name) {
  Hasher h;
  h.Add(run_seed);
  h.Add(name);
  return h.digest();
}

double Rng::Normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = Uniform(-1.0, 1.0);
    v = Uniform(-1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * scale;
  has_spare_ = true;
  return u * scale;
}

}  // namespace toponav::exec
