#include "urdf/dh_numbers.hpp"

#include <cmath>
#include <sstream>

namespace kinegen::urdf {

using GiNaC::numeric;

namespace {

const long double kSqrt[4] = {1.0L, 1.41421356237309504880168872420969808L,
                              1.73205080756887729352744634150587237L,
                              2.44948974278317809819728407470589139L};

long double value_of(const std::array<numeric, 4>& q) {
  long double v = 0;
  for (int i = 0; i < 4; ++i)
    if (!q[i].is_zero()) v += static_cast<long double>(q[i].to_double()) * kSqrt[i];
  return v;
}

Num make(const std::array<numeric, 4>& q) {
  Num n;
  n.q = q;
  n.v = value_of(q);
  return n;
}

// The conjugates over sqrt(3) (sqrt(3) -> -sqrt(3)) and over sqrt(2).
Num conj3(const Num& a) { return make({a.q[0], a.q[1], -a.q[2], -a.q[3]}); }
Num conj2(const Num& a) { return make({a.q[0], -a.q[1], a.q[2], -a.q[3]}); }

// The square root of a non-negative rational, where it is rational.
std::optional<numeric> rational_sqrt(const numeric& r) {
  if (r.is_zero()) return numeric(0);
  if (r < 0) return std::nullopt;
  const numeric n = r.numer(), d = r.denom();
  const numeric sn = GiNaC::isqrt(n), sd = GiNaC::isqrt(d);
  if (sn * sn != n || sd * sd != d) return std::nullopt;
  return sn / sd;
}

}  // namespace

Num Num::rational(const numeric& r) { return make({r, 0, 0, 0}); }

Num Num::approx(long double x) {
  Num n;
  n.exact = false;
  n.v = x;
  return n;
}

bool Num::is_zero(long double tol) const {
  if (exact) return q[0].is_zero() && q[1].is_zero() && q[2].is_zero() && q[3].is_zero();
  return std::fabs(v) <= tol;
}

std::string Num::exact_text() const {
  static const char* const kRoot[4] = {"", "*sqrt(2)", "*sqrt(3)", "*sqrt(6)"};
  std::ostringstream os;
  bool first = true;
  for (int i = 0; i < 4; ++i) {
    if (q[i].is_zero()) continue;
    if (!first && q[i] > 0) os << "+";
    os << q[i] << kRoot[i];
    first = false;
  }
  return first ? "0" : os.str();
}

Num operator+(const Num& a, const Num& b) {
  if (!a.exact || !b.exact) return Num::approx(a.v + b.v);
  return make({a.q[0] + b.q[0], a.q[1] + b.q[1], a.q[2] + b.q[2], a.q[3] + b.q[3]});
}

Num operator-(const Num& a) {
  if (!a.exact) return Num::approx(-a.v);
  return make({-a.q[0], -a.q[1], -a.q[2], -a.q[3]});
}

Num operator-(const Num& a, const Num& b) { return a + (-b); }

Num operator*(const Num& a, const Num& b) {
  if (!a.exact || !b.exact) return Num::approx(a.v * b.v);
  const auto& x = a.q;
  const auto& y = b.q;
  // Basis 1, r2, r3, r6: r2 r2 = 2, r3 r3 = 3, r6 r6 = 6, r2 r3 = r6, r2 r6 = 2 r3, r3 r6 = 3 r2.
  return make({x[0] * y[0] + 2 * x[1] * y[1] + 3 * x[2] * y[2] + 6 * x[3] * y[3],
               x[0] * y[1] + x[1] * y[0] + 3 * (x[2] * y[3] + x[3] * y[2]),
               x[0] * y[2] + x[2] * y[0] + 2 * (x[1] * y[3] + x[3] * y[1]),
               x[0] * y[3] + x[3] * y[0] + x[1] * y[2] + x[2] * y[1]});
}

Num operator/(const Num& a, const Num& b) {
  if (!a.exact || !b.exact) return Num::approx(a.v / b.v);
  // b conj3(b) lies in Q(sqrt(2)); times its conjugate over sqrt(2), in Q.
  const Num c3 = conj3(b);
  const Num m = b * c3;
  const Num c2 = conj2(m);
  const numeric norm = (m * c2).q[0];
  return a * c3 * c2 * Num::rational(1 / norm);
}

Num sqrt_of(const Num& a) {
  if (a.exact && a.is_rational()) {
    static const int kRoots[4] = {1, 2, 3, 6};
    for (int i = 0; i < 4; ++i)
      if (auto r = rational_sqrt(a.q[0] / kRoots[i])) {
        std::array<numeric, 4> q{0, 0, 0, 0};
        q[i] = *r;
        return make(q);
      }
  }
  return Num::approx(std::sqrt(std::max(a.v, 0.0L)));
}

std::pair<Num, Num> cos_sin_15deg(int k) {
  k = ((k % 24) + 24) % 24;
  // cos of 0, 15, ..., 90 degrees.
  auto first_quadrant = [](int m) -> Num {
    switch (m) {
      case 0:
        return 1;
      case 1:
        return make({0, numeric(1, 4), 0, numeric(1, 4)});
      case 2:
        return make({0, 0, numeric(1, 2), 0});
      case 3:
        return make({0, numeric(1, 2), 0, 0});
      case 4:
        return Num::rational(numeric(1, 2));
      case 5:
        return make({0, numeric(-1, 4), 0, numeric(1, 4)});
      default:
        return 0;
    }
  };
  auto cos_k = [&](int m) -> Num {  // m in 0..23
    if (m <= 6) return first_quadrant(m);
    if (m <= 12) return -first_quadrant(12 - m);
    if (m <= 18) return -first_quadrant(m - 12);
    return first_quadrant(24 - m);
  };
  return {cos_k(k), cos_k(((k - 6) % 24 + 24) % 24)};
}

Angle angle_of(const Num& x, const Num& y) {
  Angle a;
  a.rad = std::atan2(y.v, x.v);
  if (!x.exact || !y.exact) return a;
  const long double step = 3.141592653589793238462643383279502884L / 12;
  const long k = std::lround(static_cast<double>(a.rad / step));
  const auto [c, s] = cos_sin_15deg(static_cast<int>(k));
  if ((y * c - x * s).is_zero() && (x * c + y * s).v > 0) {
    long r = ((k % 24) + 24) % 24;
    if (r > 12) r -= 24;
    a.k = static_cast<int>(r);
    a.rad = static_cast<long double>(r) * step;
  }
  return a;
}

Angle angle_from_cos_sin(const Num& c, const Num& s) { return angle_of(c, s); }

Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec operator*(const Num& s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
Num dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool is_zero(const Vec& a, long double tol) {
  return a[0].is_zero(tol) && a[1].is_zero(tol) && a[2].is_zero(tol);
}

Pose Pose::identity() {
  Pose p;
  p.col = {Vec{1, 0, 0}, Vec{0, 1, 0}, Vec{0, 0, 1}};
  p.p = {0, 0, 0};
  return p;
}

Vec Pose::apply(const Vec& v) const { return v[0] * col[0] + v[1] * col[1] + v[2] * col[2]; }

Pose compose(const Pose& a, const Pose& b) {
  Pose c;
  for (int k = 0; k < 3; ++k) c.col[k] = a.apply(b.col[k]);
  c.p = a.p + a.apply(b.p);
  return c;
}

Pose inverse(const Pose& a) {
  Pose b;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) b.col[c][r] = a.col[r][c];
  b.p = -1 * b.apply(a.p);
  return b;
}

}  // namespace kinegen::urdf
