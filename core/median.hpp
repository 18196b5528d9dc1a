#pragma once
// The upper median of a sample (the element at size / 2 once sorted), by partial sort: the robust
// centre the initializers, the map's descriptor choice and the wall fitters all take.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace mvp {

// `values` must not be empty.
template <typename T>
T upperMedian(std::vector<T> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace mvp
