// min_median.h — the min and the median of a set of timings (bench, render --runs).
#pragma once
#include <algorithm>
#include <vector>

namespace bl::app {

struct MinMedian {
  double min = 0, median = 0;
};

inline MinMedian minMedian(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  const size_t n = v.size();
  return {v[0], n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2])};
}

}  // namespace bl::app
