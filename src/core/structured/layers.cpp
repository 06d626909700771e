// Layer distributions v_j of a structured ring (paper §3.1, eq. 17; see layers.hpp).
#include "structured/layers.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hymesh {

namespace {

// (r^j - 1)/(r^k - 1) with x = ln r, written with expm1 so it stays accurate as r -> 1.
double geometric_fraction(double x, int j, int k) {
  if (x == 0.0) return static_cast<double>(j) / k;
  return std::expm1(j * x) / std::expm1(k * x);
}

double log_ratio_for_first_layer(double v1, int k) {
  if (!(v1 > 0.0 && v1 < 1.0)) throw std::invalid_argument("first layer fraction must be in (0, 1)");
  if (k < 2) throw std::invalid_argument("first height needs at least 2 layers");
  const double uniform = 1.0 / k;
  if (v1 == uniform) return 0.0;
  // f(x) = geometric_fraction(x, 1, k) falls strictly from 1 (x -> -inf) through 1/k (x = 0)
  // to 0 (x -> +inf); bracket the root, then bisect.
  double lo = 0, hi = 0;
  if (v1 < uniform) {
    hi = 1.0;
    while (geometric_fraction(hi, 1, k) > v1 && hi < 700.0) hi *= 2.0;
  } else {
    lo = -1.0;
    while (geometric_fraction(lo, 1, k) < v1 && lo > -700.0) lo *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (geometric_fraction(mid, 1, k) > v1) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double geometric_ratio_for_first_layer(double v1, int k) {
  return std::exp(log_ratio_for_first_layer(v1, k));
}

std::vector<double> layer_params(const LayerSpec& spec, double ring_width) {
  const int k = spec.layers;
  if (k < 1) throw std::invalid_argument("a structured zone needs at least one layer");
  std::vector<double> v(static_cast<size_t>(k) + 1);
  switch (spec.kind) {
    case LayerKind::Uniform:
      for (int j = 0; j <= k; ++j) v[static_cast<size_t>(j)] = static_cast<double>(j) / k;
      break;
    case LayerKind::Geometric: {
      double x = 0;
      if (spec.first_height) {
        const double h1 = *spec.first_height;
        if (!(h1 > 0.0)) throw std::invalid_argument("first layer height must be positive");
        if (!(ring_width > 0.0)) throw std::invalid_argument("ring width must be positive");
        if (k == 1) {
          if (h1 != ring_width)
            throw std::invalid_argument("one layer: its height is the ring width");
        } else {
          if (h1 >= ring_width)
            throw std::invalid_argument("first layer height " + std::to_string(h1) +
                                        " is not below the ring width " +
                                        std::to_string(ring_width));
          x = log_ratio_for_first_layer(h1 / ring_width, k);
        }
      } else {
        if (!(spec.ratio > 0.0)) throw std::invalid_argument("growth ratio must be positive");
        x = std::log(spec.ratio);
      }
      for (int j = 0; j <= k; ++j) v[static_cast<size_t>(j)] = geometric_fraction(x, j, k);
      break;
    }
    case LayerKind::Tanh: {
      const double beta = spec.tanh_beta;
      if (!(beta > 0.0)) throw std::invalid_argument("tanh stretching needs beta > 0");
      const double denom = std::tanh(0.5 * beta);
      for (int j = 0; j <= k; ++j)
        v[static_cast<size_t>(j)] =
            0.5 * (1.0 + std::tanh(beta * (static_cast<double>(j) / k - 0.5)) / denom);
      break;
    }
  }
  v.front() = 0.0;
  v.back() = 1.0;
  for (size_t j = 1; j < v.size(); ++j)
    if (!(v[j] > v[j - 1])) throw std::invalid_argument("layer parameters not increasing");
  return v;
}

std::vector<std::vector<double>> column_layer_params(const RingMap& map, const LayerSpec& spec) {
  std::vector<std::vector<double>> out;
  out.reserve(static_cast<size_t>(map.columns()));
  const bool per_column = spec.kind == LayerKind::Geometric && spec.first_height.has_value();
  const std::vector<double> shared = per_column ? std::vector<double>{} : layer_params(spec, 1.0);
  for (int i = 0; i < map.columns(); ++i)
    out.push_back(per_column ? layer_params(spec, map.column_width(i)) : shared);
  return out;
}

}  // namespace hymesh
