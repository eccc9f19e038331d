#pragma once
// The median of a bench's repeated timings (the upper of the two middle values for an even count).

#include <algorithm>
#include <vector>

namespace bendcap {

inline double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace bendcap
