// Summary statistics of a sample of measurements, for the benchmarks and the run reports: the mean
// and the nearest-rank quantile (q in [0, 1]: element round(q * (n - 1)) of the sorted sample, so
// q = 0.5 is the median and q = 1 the maximum). Both are 0 for an empty sample.
#pragma once

#include <vector>

namespace toponav::app {

double Mean(const std::vector<double>& sample);
double Quantile(std::vector<double> sample, double q);

// A sample collected one value at a time.
struct Series {
  std::vector<double> v;
  void Add(double x) { v.push_back(x); }
  double Mean() const { return app::Mean(v); }
  double Q(double q) const { return Quantile(v, q); }
};

}  // namespace toponav::app
