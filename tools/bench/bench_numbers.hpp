// Numbers as the benchmark tables print them, and the median the tables report.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace cagecheck::bench {

inline std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace cagecheck::bench
