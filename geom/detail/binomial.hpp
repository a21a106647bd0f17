#pragma once

namespace brep::geom::detail {

// Binomial coefficient for the small arguments of derivative formulas.
constexpr double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace brep::geom::detail
