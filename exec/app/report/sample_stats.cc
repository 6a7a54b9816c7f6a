#include "exec/app/report/sample_stats.h"

#include <algorithm>
#include <cmath>

namespace toponav::app {

double Mean(const std::vector<double>& sample) {
  double sum = 0.0;
  for (double x : sample) sum += x;
  return sample.empty() ? 0.0 : sum / static_cast<double>(sample.size());
}

double Quantile(std::vector<double> sample, double q) {
  if (sample.empty()) return 0.0;
  std::sort(sample.begin(), sample.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(sample.size() - 1);
  return sample[static_cast<size_t>(std::llround(rank))];
}

}  // namespace toponav::app
