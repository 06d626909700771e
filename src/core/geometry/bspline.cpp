// Construction of B-splines (paper §2, eqs. 7-9 as read in docs/paper-notes.md): clamped knot vectors,
// validation and normalisation of given knots, the Cox-de Boor basis (eq. 9, 0/0 = 0), chord-
// length parameters (eqs. 2 and 8 normalised by the total, eq. 11), and global interpolation
// (eq. 12: the spline passes through the given points at their parameters).
//  - Open interpolation follows Piegl & Tiller, The NURBS Book §9.2.1: chord-length parameters,
//    knots by averaging (eq. 9.8), and the collocation system, which is banded (each row holds
//    at most p + 1 neighbouring basis functions), solved by banded LU with partial pivoting.
//  - Closed interpolation uses a periodic knot sequence continued with period 1 from the closed
//    chord-length parameters: at the parameters themselves for odd degree, at their midpoints
//    for even degree (knots at the sites make the even-degree system singular, e.g. a uniform
//    quadratic with an even number of points). The collocation matrix is cyclic banded; it is
//    solved as banded + low-rank corners with the Sherman-Morrison-Woodbury formula. For even
//    degree the knot 0 is then inserted (Boehm) so the stored domain starts at a knot. The
//    result is stored unrolled as curve.hpp describes and is C^{p-1} across the seam.
#include "geometry/curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace hymesh {
namespace {

// ---- banded LU with partial pivoting (LAPACK gbtrf layout: row i keeps columns
// [i - kl, i + kl + ku], the extra kl columns absorbing fill from row interchanges) ----
class BandedLU {
 public:
  BandedLU(int n, int kl, int ku)
      : n_(n), kl_(kl), ku_(ku), width_(2 * kl + ku + 1),
        data_(static_cast<size_t>(n) * static_cast<size_t>(width_), 0.0),
        pivot_(static_cast<size_t>(n), 0) {}

  double& at(int i, int j) { return data_[index(i, j)]; }
  double at(int i, int j) const { return data_[index(i, j)]; }

  bool factor() {
    for (int k = 0; k < n_; ++k) {
      const int last_row = std::min(n_ - 1, k + kl_);
      const int last_col = std::min(n_ - 1, k + kl_ + ku_);
      int pivot = k;
      for (int r = k + 1; r <= last_row; ++r)
        if (std::fabs(at(r, k)) > std::fabs(at(pivot, k))) pivot = r;
      if (at(pivot, k) == 0.0) return false;
      pivot_[static_cast<size_t>(k)] = pivot;
      if (pivot != k)
        for (int j = k; j <= last_col; ++j) std::swap(at(k, j), at(pivot, j));
      const double diag = at(k, k);
      for (int i = k + 1; i <= last_row; ++i) {
        const double factor = at(i, k) / diag;
        at(i, k) = factor;
        if (factor == 0.0) continue;
        for (int j = k + 1; j <= last_col; ++j) at(i, j) -= factor * at(k, j);
      }
    }
    return true;
  }

  void solve(std::vector<double>& b) const {
    for (int k = 0; k < n_; ++k) {
      const int pivot = pivot_[static_cast<size_t>(k)];
      if (pivot != k) std::swap(b[static_cast<size_t>(k)], b[static_cast<size_t>(pivot)]);
      const int last_row = std::min(n_ - 1, k + kl_);
      for (int i = k + 1; i <= last_row; ++i)
        b[static_cast<size_t>(i)] -= at(i, k) * b[static_cast<size_t>(k)];
    }
    for (int i = n_ - 1; i >= 0; --i) {
      const int last_col = std::min(n_ - 1, i + kl_ + ku_);
      double s = b[static_cast<size_t>(i)];
      for (int j = i + 1; j <= last_col; ++j) s -= at(i, j) * b[static_cast<size_t>(j)];
      b[static_cast<size_t>(i)] = s / at(i, i);
    }
  }

 private:
  size_t index(int i, int j) const {
    return static_cast<size_t>(i) * static_cast<size_t>(width_) + static_cast<size_t>(j - i + kl_);
  }
  int n_, kl_, ku_, width_;
  std::vector<double> data_;
  std::vector<int> pivot_;
};

// Dense Gaussian elimination with partial pivoting on a row-major n x n matrix, several
// right-hand sides (columns of rhs, each of size n). Returns false when singular.
bool dense_solve(int n, std::vector<double> a, std::vector<std::vector<double>>& rhs) {
  const auto A = [&a, n](int i, int j) -> double& {
    return a[static_cast<size_t>(i) * static_cast<size_t>(n) + static_cast<size_t>(j)];
  };
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int r = k + 1; r < n; ++r)
      if (std::fabs(A(r, k)) > std::fabs(A(pivot, k))) pivot = r;
    if (A(pivot, k) == 0.0) return false;
    if (pivot != k) {
      for (int j = 0; j < n; ++j) std::swap(A(k, j), A(pivot, j));
      for (auto& b : rhs) std::swap(b[static_cast<size_t>(k)], b[static_cast<size_t>(pivot)]);
    }
    for (int i = k + 1; i < n; ++i) {
      const double factor = A(i, k) / A(k, k);
      if (factor == 0.0) continue;
      for (int j = k; j < n; ++j) A(i, j) -= factor * A(k, j);
      for (auto& b : rhs) b[static_cast<size_t>(i)] -= factor * b[static_cast<size_t>(k)];
    }
  }
  for (auto& b : rhs) {
    for (int i = n - 1; i >= 0; --i) {
      double s = b[static_cast<size_t>(i)];
      for (int j = i + 1; j < n; ++j) s -= A(i, j) * b[static_cast<size_t>(j)];
      b[static_cast<size_t>(i)] = s / A(i, i);
    }
  }
  return true;
}

struct MatrixEntry {
  int row, col;
  double value;
};

// The p + 1 basis functions B_{span-p}, ..., B_{span} at t (Piegl & Tiller A2.2); knot(j) gives
// the j-th knot (possibly of a bi-infinite periodic sequence); knot(span) <= t < knot(span+1).
template <class KnotFn>
void basis_functions(const KnotFn& knot, int span, double t, int p, double* values) {
  double left[kMaxBSplineDegree + 1], right[kMaxBSplineDegree + 1];
  values[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knot(span + 1 - j);
    right[j] = knot(span + j) - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    values[j] = saved;
  }
}

void check_degree(int degree, const char* where) {
  if (degree < 1 || degree > kMaxBSplineDegree)
    throw std::invalid_argument(std::string(where) + ": degree must be in 1.." +
                                std::to_string(kMaxBSplineDegree) + ", got " +
                                std::to_string(degree));
}

void check_finite(const std::vector<Vec2>& pts, const char* where) {
  for (size_t i = 0; i < pts.size(); ++i)
    if (!is_finite(pts[i]))
      throw std::invalid_argument(std::string(where) + ": point " + std::to_string(i) +
                                  " is not finite");
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int floor_mod(int a, int b) { return a - floor_div(a, b) * b; }

// A periodic knot sequence knot(j) = base[j mod N] + floor(j / N) with base[0] = 0 < ... < 1.
struct PeriodicKnots {
  const std::vector<double>* base;
  double operator()(int j) const {
    const int n = static_cast<int>(base->size());
    return (*base)[static_cast<size_t>(floor_mod(j, n))] + floor_div(j, n);
  }
};

// Solves the cyclic collocation system sum_j A[m][j] x_j = rhs_m; entries with columns outside
// [0, n) wrap around. Banded part by banded LU, corners by Sherman-Morrison-Woodbury; dense
// elimination for small systems or if the banded part happens to be singular.
std::vector<Vec2> solve_cyclic(int n, const std::vector<MatrixEntry>& entries,
                               const std::vector<Vec2>& rhs) {
  std::vector<std::vector<double>> b(2, std::vector<double>(static_cast<size_t>(n)));
  for (int i = 0; i < n; ++i) {
    b[0][static_cast<size_t>(i)] = rhs[static_cast<size_t>(i)].x;
    b[1][static_cast<size_t>(i)] = rhs[static_cast<size_t>(i)].y;
  }
  const auto to_points = [n](const std::vector<std::vector<double>>& x) {
    std::vector<Vec2> out(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) out[static_cast<size_t>(i)] = {x[0][static_cast<size_t>(i)], x[1][static_cast<size_t>(i)]};
    return out;
  };
  const auto dense = [&]() {
    std::vector<double> a(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0);
    for (const auto& e : entries)
      a[static_cast<size_t>(e.row) * static_cast<size_t>(n) + static_cast<size_t>(floor_mod(e.col, n))] += e.value;
    auto x = b;
    if (!dense_solve(n, std::move(a), x))
      throw std::invalid_argument("interpolate_closed_bspline: singular interpolation system");
    return to_points(x);
  };

  int kl = 0, ku = 0;
  bool wraps_twice = false;
  std::vector<int> corner_rows;
  for (const auto& e : entries) {
    if (e.col >= 0 && e.col < n) {
      kl = std::max(kl, e.row - e.col);
      ku = std::max(ku, e.col - e.row);
    } else {
      if (e.col < -n || e.col >= 2 * n) wraps_twice = true;
      if (corner_rows.empty() || corner_rows.back() != e.row) corner_rows.push_back(e.row);
    }
  }
  const int q = static_cast<int>(corner_rows.size());
  if (wraps_twice || n < 4 * (kl + ku + 2) || q == 0) return dense();

  BandedLU band(n, kl, ku);
  for (const auto& e : entries)
    if (e.col >= 0 && e.col < n) band.at(e.row, e.col) += e.value;
  if (!band.factor()) return dense();

  // A = B + U V^T: U's columns are unit vectors at the corner rows, V^T's rows their corners.
  std::vector<std::vector<MatrixEntry>> corners(static_cast<size_t>(q));
  for (const auto& e : entries) {
    if (e.col >= 0 && e.col < n) continue;
    const auto k = static_cast<size_t>(std::lower_bound(corner_rows.begin(), corner_rows.end(), e.row) - corner_rows.begin());
    corners[k].push_back({e.row, floor_mod(e.col, n), e.value});
  }
  std::vector<std::vector<double>> z(static_cast<size_t>(q), std::vector<double>(static_cast<size_t>(n), 0.0));
  for (int k = 0; k < q; ++k) {
    z[static_cast<size_t>(k)][static_cast<size_t>(corner_rows[static_cast<size_t>(k)])] = 1.0;
    band.solve(z[static_cast<size_t>(k)]);
  }
  for (auto& col : b) band.solve(col);  // y = B^-1 rhs
  std::vector<double> capacitance(static_cast<size_t>(q) * static_cast<size_t>(q), 0.0);
  std::vector<std::vector<double>> w(2, std::vector<double>(static_cast<size_t>(q), 0.0));
  for (int k = 0; k < q; ++k) {
    for (int l = 0; l < q; ++l) {
      double s = k == l ? 1.0 : 0.0;
      for (const auto& e : corners[static_cast<size_t>(k)]) s += e.value * z[static_cast<size_t>(l)][static_cast<size_t>(e.col)];
      capacitance[static_cast<size_t>(k) * static_cast<size_t>(q) + static_cast<size_t>(l)] = s;
    }
    for (const auto& e : corners[static_cast<size_t>(k)])
      for (int c = 0; c < 2; ++c) w[static_cast<size_t>(c)][static_cast<size_t>(k)] += e.value * b[static_cast<size_t>(c)][static_cast<size_t>(e.col)];
  }
  if (!dense_solve(q, std::move(capacitance), w)) return dense();
  for (int c = 0; c < 2; ++c)
    for (int k = 0; k < q; ++k)
      for (int i = 0; i < n; ++i)
        b[static_cast<size_t>(c)][static_cast<size_t>(i)] -= z[static_cast<size_t>(k)][static_cast<size_t>(i)] * w[static_cast<size_t>(c)][static_cast<size_t>(k)];
  return to_points(b);
}

}  // namespace

std::vector<double> chord_length_parameters(const std::vector<Vec2>& pts) {
  if (pts.size() < 2) throw std::invalid_argument("chord_length_parameters: needs at least 2 points");
  std::vector<double> params(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) params[i] = params[i - 1] + dist(pts[i - 1], pts[i]);
  const double total = params.back();
  if (!(total > 0.0) || !std::isfinite(total))
    throw std::invalid_argument("chord_length_parameters: points have no (finite) length");
  for (double& t : params) t /= total;
  params.back() = 1.0;
  return params;
}

std::vector<double> closed_chord_length_parameters(const std::vector<Vec2>& pts) {
  if (pts.size() < 2)
    throw std::invalid_argument("closed_chord_length_parameters: needs at least 2 points");
  std::vector<double> params(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) params[i] = params[i - 1] + dist(pts[i - 1], pts[i]);
  const double total = params.back() + dist(pts.back(), pts.front());
  if (!(total > 0.0) || !std::isfinite(total))
    throw std::invalid_argument("closed_chord_length_parameters: points have no (finite) length");
  for (double& t : params) t /= total;
  return params;
}

double bspline_basis(const std::vector<double>& knots, int i, int p, double t) {
  if (p < 0 || i < 0 || static_cast<size_t>(i) + static_cast<size_t>(p) + 1 >= knots.size()) return 0.0;
  const double last = knots.back();
  // values[j] = B_{i+j, degree} for the degree being built up.
  double values[kMaxBSplineDegree + 2];
  std::vector<double> big;
  double* v = values;
  if (p > kMaxBSplineDegree) {
    big.resize(static_cast<size_t>(p) + 1);
    v = big.data();
  }
  for (int j = 0; j <= p; ++j) {
    const double lo = knots[static_cast<size_t>(i + j)], hi = knots[static_cast<size_t>(i + j + 1)];
    v[j] = (lo <= t && t < hi) || (t == last && lo < hi && hi == last) ? 1.0 : 0.0;
  }
  for (int d = 1; d <= p; ++d) {
    for (int j = 0; j + d <= p; ++j) {
      const double ui = knots[static_cast<size_t>(i + j)];
      const double uid = knots[static_cast<size_t>(i + j + d)];
      const double ui1 = knots[static_cast<size_t>(i + j + 1)];
      const double uid1 = knots[static_cast<size_t>(i + j + d + 1)];
      const double left = uid > ui ? (t - ui) / (uid - ui) * v[j] : 0.0;
      const double right = uid1 > ui1 ? (uid1 - t) / (uid1 - ui1) * v[j + 1] : 0.0;
      v[j] = left + right;
    }
  }
  return v[0];
}

BSpline make_clamped_bspline(std::vector<Vec2> ctrl, int degree) {
  check_degree(degree, "make_clamped_bspline");
  if (ctrl.size() < static_cast<size_t>(degree) + 1)
    throw std::invalid_argument("make_clamped_bspline: degree " + std::to_string(degree) +
                                " needs at least " + std::to_string(degree + 1) +
                                " control points, got " + std::to_string(ctrl.size()));
  check_finite(ctrl, "make_clamped_bspline");
  const int n = static_cast<int>(ctrl.size());
  std::vector<double> knots(ctrl.size() + static_cast<size_t>(degree) + 1, 0.0);
  const int interior_spans = n - degree;
  for (int j = 1; j < interior_spans; ++j)
    knots[static_cast<size_t>(degree + j)] = static_cast<double>(j) / interior_spans;
  for (int j = n; j <= n + degree; ++j) knots[static_cast<size_t>(j)] = 1.0;
  return BSpline{degree, std::move(ctrl), std::move(knots), false};
}

BSpline make_bspline(std::vector<Vec2> ctrl, std::vector<double> knots, int degree) {
  check_degree(degree, "make_bspline");
  const size_t p = static_cast<size_t>(degree);
  if (ctrl.size() < p + 1)
    throw std::invalid_argument("make_bspline: degree " + std::to_string(degree) +
                                " needs at least " + std::to_string(degree + 1) +
                                " control points, got " + std::to_string(ctrl.size()));
  if (knots.size() != ctrl.size() + p + 1)
    throw std::invalid_argument("make_bspline: " + std::to_string(ctrl.size()) +
                                " control points of degree " + std::to_string(degree) + " need " +
                                std::to_string(ctrl.size() + p + 1) + " knots, got " +
                                std::to_string(knots.size()));
  check_finite(ctrl, "make_bspline");
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i]))
      throw std::invalid_argument("make_bspline: knot " + std::to_string(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1])
      throw std::invalid_argument("make_bspline: knots must be non-decreasing (knot " +
                                  std::to_string(i) + " < knot " + std::to_string(i - 1) + ")");
  }
  const size_t n = ctrl.size();
  const double lo = knots[p], hi = knots[n];
  if (!(lo < hi)) throw std::invalid_argument("make_bspline: empty parameter domain");
  if (!(knots[p] < knots[p + 1]) || !(knots[n - 1] < knots[n]))
    throw std::invalid_argument("make_bspline: end knots repeated more than degree+1 times");
  for (size_t i = p + 1, run = 1; i < n; ++i) {
    run = knots[i] == knots[i - 1] ? run + 1 : 1;
    if (run > p)
      throw std::invalid_argument("make_bspline: interior knot " + std::to_string(knots[i]) +
                                  " repeated more than degree times (curve would break)");
  }
  for (double& u : knots) u = (u - lo) / (hi - lo);
  knots[p] = 0.0;
  knots[n] = 1.0;
  return BSpline{degree, std::move(ctrl), std::move(knots), false};
}

BSpline interpolate_bspline(const std::vector<Vec2>& pts, int degree) {
  check_degree(degree, "interpolate_bspline");
  if (pts.size() < 2) throw std::invalid_argument("interpolate_bspline: needs at least 2 points");
  check_finite(pts, "interpolate_bspline");
  for (size_t i = 1; i < pts.size(); ++i)
    if (pts[i] == pts[i - 1])
      throw std::invalid_argument("interpolate_bspline: consecutive points " + std::to_string(i - 1) +
                                  " and " + std::to_string(i) + " coincide");
  const int n = static_cast<int>(pts.size());
  const int p = std::min(degree, n - 1);
  const std::vector<double> params = chord_length_parameters(pts);

  std::vector<double> knots(static_cast<size_t>(n + p + 1), 0.0);
  for (int j = 1; j <= n - 1 - p; ++j) {
    double sum = 0.0;
    for (int i = j; i < j + p; ++i) sum += params[static_cast<size_t>(i)];
    knots[static_cast<size_t>(j + p)] = sum / p;
  }
  for (int j = n; j <= n + p; ++j) knots[static_cast<size_t>(j)] = 1.0;

  const auto knot = [&knots](int j) { return knots[static_cast<size_t>(j)]; };
  std::vector<MatrixEntry> entries;
  int kl = 0, ku = 0;
  for (int k = 0; k < n; ++k) {
    const double t = params[static_cast<size_t>(k)];
    int span = static_cast<int>(std::upper_bound(knots.begin() + p + 1, knots.begin() + n, t) - knots.begin()) - 1;
    double values[kMaxBSplineDegree + 1];
    basis_functions(knot, span, t, p, values);
    for (int j = 0; j <= p; ++j) {
      if (values[j] == 0.0) continue;
      const int col = span - p + j;
      entries.push_back({k, col, values[j]});
      kl = std::max(kl, k - col);
      ku = std::max(ku, col - k);
    }
  }
  BandedLU band(n, kl, ku);
  for (const auto& e : entries) band.at(e.row, e.col) += e.value;
  if (!band.factor()) throw std::invalid_argument("interpolate_bspline: singular interpolation system");
  std::vector<double> xs(static_cast<size_t>(n)), ys(static_cast<size_t>(n));
  for (size_t i = 0; i < pts.size(); ++i) {
    xs[i] = pts[i].x;
    ys[i] = pts[i].y;
  }
  band.solve(xs);
  band.solve(ys);
  std::vector<Vec2> ctrl(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) ctrl[i] = {xs[i], ys[i]};
  ctrl.front() = pts.front();  // exact ends: the clamped spline starts and ends at a control point
  ctrl.back() = pts.back();
  return BSpline{p, std::move(ctrl), std::move(knots), false};
}

// The checks of interpolate_closed_bspline's points, in the order its messages were always given.
static void check_closed_interpolation(const std::vector<Vec2>& pts, int degree) {
  check_degree(degree, "interpolate_closed_bspline");
  if (pts.size() < 3) throw std::invalid_argument("interpolate_closed_bspline: needs at least 3 points");
  check_finite(pts, "interpolate_closed_bspline");
  const int n = static_cast<int>(pts.size());
  for (int i = 0; i < n; ++i)
    if (pts[static_cast<size_t>(i)] == pts[static_cast<size_t>((i + 1) % n)])
      throw std::invalid_argument("interpolate_closed_bspline: consecutive points " +
                                  std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                                  " coincide");
}

BSpline interpolate_closed_bspline(const std::vector<Vec2>& pts, int degree) {
  check_closed_interpolation(pts, degree);
  return interpolate_closed_bspline(pts, degree, closed_chord_length_parameters(pts));
}

BSpline interpolate_closed_bspline(const std::vector<Vec2>& pts, int degree, const std::vector<double>& params) {
  check_closed_interpolation(pts, degree);
  const int n = static_cast<int>(pts.size());
  const int p = std::min(degree, n - 1);
  if (params.size() != pts.size() || params[0] != 0.0 || !(params.back() < 1.0))
    throw std::invalid_argument("interpolate_closed_bspline: parameters must be one per point, from 0, below 1");
  for (size_t i = 1; i < params.size(); ++i)
    if (!(params[i] > params[i - 1])) throw std::invalid_argument("interpolate_closed_bspline: parameters not increasing");
  const bool odd = p % 2 == 1;

  std::vector<double> base(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double next = i + 1 < n ? params[static_cast<size_t>(i + 1)] : 1.0;
    base[static_cast<size_t>(i)] = odd ? params[static_cast<size_t>(i)] : 0.5 * (params[static_cast<size_t>(i)] + next);
  }
  const PeriodicKnots knot{&base};

  // Row m: the basis functions nonzero at params[m]; unknown column c holds P_{c - shift}, which
  // centres the band on the diagonal.
  const int shift = odd ? (p + 1) / 2 : 1 + p / 2;
  std::vector<MatrixEntry> entries;
  for (int m = 0; m < n; ++m) {
    const double t = params[static_cast<size_t>(m)];
    const int span = odd ? m : m - 1;
    double values[kMaxBSplineDegree + 1];
    basis_functions(knot, span, t, p, values);
    for (int j = 0; j <= p; ++j)
      if (values[j] != 0.0) entries.push_back({m, span - p + j + shift, values[j]});
  }
  const std::vector<Vec2> x = solve_cyclic(n, entries, pts);
  const auto control = [&x, n, shift](int j) { return x[static_cast<size_t>(floor_mod(j + shift, n))]; };

  // One period of knots (starting at 0) and the matching control points P_0, ..., P_{M-1}.
  std::vector<double> period_knots;
  std::vector<Vec2> period_ctrl;
  if (odd) {
    period_knots = base;
    for (int j = 0; j < n; ++j) period_ctrl.push_back(control(j));
  } else {
    // Boehm insertion of the knot 0 into [knot(-1), knot(0)): coefficients -p..-1 blend, the
    // ones from 0 on shift by one index.
    period_knots.push_back(0.0);
    period_knots.insert(period_knots.end(), base.begin(), base.end());
    const int m = n + 1;
    period_ctrl.resize(static_cast<size_t>(m));
    for (int j = 0; j <= n - p; ++j) period_ctrl[static_cast<size_t>(j)] = control(j - 1);
    for (int j = -p; j <= -1; ++j) {
      const double alpha = (0.0 - knot(j)) / (knot(j + p) - knot(j));
      period_ctrl[static_cast<size_t>(j + m)] = (1.0 - alpha) * control(j - 1) + alpha * control(j);
    }
  }

  const int m = static_cast<int>(period_knots.size());
  const PeriodicKnots final_knot{&period_knots};
  BSpline s;
  s.degree = p;
  s.periodic = true;
  for (int i = 0; i < m + p; ++i) s.ctrl.push_back(period_ctrl[static_cast<size_t>(floor_mod(i - p, m))]);
  for (int i = 0; i <= m + 2 * p; ++i) s.knots.push_back(final_knot(i - p));
  return s;
}

}  // namespace hymesh
