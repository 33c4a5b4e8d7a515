// The value of a filter scalar as a double: itself for an arithmetic type, the value part
// `a` of a ceres::Jet (its derivative part dropped). Decisions that must not depend on a
// derivative (the outlier test, the network's features) and the Jet -> double casts of a
// filter state are taken on it.
#pragma once

#include <type_traits>

namespace adsbtrack {

template <typename T>
double ScalarValue(const T& value) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(value);
  } else {
    return value.a;
  }
}

}  // namespace adsbtrack
