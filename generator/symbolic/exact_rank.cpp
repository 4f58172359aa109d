#include "symbolic/exact_rank.hpp"

#include <cmath>
#include <stdexcept>

namespace kinegen {

using namespace GiNaC;

exmap random_rational_point(const Ring& ring, std::mt19937_64& rng, const exmap& fixed) {
  exmap point;
  std::uniform_int_distribution<int> num(-40, 40), den(1, 23);
  auto rational = [&] { return numeric(num(rng), den(rng)); };
  for (const auto& [s, v] : ring.parameters()) point[s] = v;
  for (const auto& j : ring.joints())
    if (j.type == JointType::Prismatic) point[j.q] = rational();
  for (const auto& t : ring.trig_pairs()) {
    if (!t.sum_of.empty()) continue;
    // A constant angle's pair stands for a transcendental number (a rational count of radians,
    // by Lindemann) or a free parameter: no identity but c^2 + s^2 = 1 holds for it, so it takes a
    // random point of the circle like a joint. Never a point near its value: a 5e-7 rad twist
    // would round to 0 and lose a rank.
    const numeric tt = rational();
    point[t.c] = (1 - tt * tt) / (1 + tt * tt);
    point[t.s] = 2 * tt / (1 + tt * tt);
  }
  for (const auto& [k, v] : fixed) point[k] = v;
  return point;
}

namespace {

// An element of Q(sqrt(2)): a + b sqrt(2).
struct Q2 {
  numeric a = 0, b = 0;
  bool is_zero() const { return a.is_zero() && b.is_zero(); }
  Q2 operator+(const Q2& o) const { return {a + o.a, b + o.b}; }
  Q2 operator-(const Q2& o) const { return {a - o.a, b - o.b}; }
  Q2 operator*(const Q2& o) const { return {a * o.a + 2 * b * o.b, a * o.b + b * o.a}; }
  Q2 inverse() const {
    const numeric n = a * a - 2 * b * b;  // nonzero for x != 0: sqrt(2) is irrational
    return {a / n, -b / n};
  }
};

// An element of Q(sqrt(2), sqrt(3)): p + q sqrt(3) with p, q in Q(sqrt(2)). A field, so Gaussian
// elimination in it decides ranks exactly where constant angles are multiples of 15 degrees.
struct Q23 {
  Q2 p, q;
  bool is_zero() const { return p.is_zero() && q.is_zero(); }
  Q23 operator-(const Q23& o) const { return {p - o.p, q - o.q}; }
  Q23 operator*(const Q23& o) const { return {p * o.p + Q2{3, 0} * q * o.q, p * o.q + q * o.p}; }
  Q23 operator/(const Q23& o) const {
    const Q2 n = (o.p * o.p - Q2{3, 0} * o.q * o.q).inverse();
    return *this * Q23{o.p * n, Q2{0, 0} - o.q * n};
  }
};

Q23 to_field(const Ring& ring, const ex& value) {
  ex e = expand(value);
  symbol none;
  ex r2 = none, r3 = none;
  for (const auto& a : ring.algebraic_constants()) (a.square == 2 ? r2 : r3) = a.sym;
  auto rational = [&](const ex& x) {
    if (!is_a<numeric>(x) || !ex_to<numeric>(x).is_rational())
      throw std::logic_error("not a number of Q(sqrt(2), sqrt(3)): " + to_string(value));
    return ex_to<numeric>(x);
  };
  auto part = [&](int i, int j) { return rational(e.coeff(r2, i).coeff(r3, j)); };
  if (e.degree(r2) > 1 || e.degree(r3) > 1)
    throw std::logic_error("not in normal form: " + to_string(value));
  return {{part(0, 0), part(1, 0)}, {part(0, 1), part(1, 1)}};
}

// Row echelon form; returns pivot columns.
std::vector<int> pivots(std::vector<std::vector<Q23>> a) {
  const size_t rows = a.size(), cols = rows ? a[0].size() : 0;
  std::vector<int> piv_cols;
  size_t rank = 0;
  for (size_t c = 0; c < cols && rank < rows; ++c) {
    size_t piv = rank;
    while (piv < rows && a[piv][c].is_zero()) ++piv;
    if (piv == rows) continue;
    std::swap(a[piv], a[rank]);
    for (size_t r = rank + 1; r < rows; ++r) {
      if (a[r][c].is_zero()) continue;
      const Q23 f = a[r][c] / a[rank][c];
      for (size_t k = c; k < cols; ++k) a[r][k] = a[r][k] - f * a[rank][k];
    }
    piv_cols.push_back(static_cast<int>(c));
    ++rank;
  }
  return piv_cols;
}

}  // namespace

ExactRank exact_rank(const Ring& ring, const SymMatrix& m, const exmap& point) {
  const size_t rows = m.size(), cols = rows ? m[0].size() : 0;
  std::vector<std::vector<Q23>> a(rows, std::vector<Q23>(cols));
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < cols; ++c) a[r][c] = to_field(ring, ring.reduce(m[r][c].subs(point)));
  ExactRank out;
  out.cols = pivots(a);
  out.rank = static_cast<int>(out.cols.size());
  // Rows: pivots of the transpose restricted to the independent columns.
  std::vector<std::vector<Q23>> t(out.cols.size(), std::vector<Q23>(rows));
  for (size_t i = 0; i < out.cols.size(); ++i)
    for (size_t r = 0; r < rows; ++r) t[i][r] = a[r][out.cols[i]];
  out.rows = pivots(t);
  return out;
}

double joint_value_of(JointValue::Kind k) {
  switch (k) {
    case JointValue::Kind::Pi:
      return M_PI;
    case JointValue::Kind::HalfPi:
      return M_PI / 2;
    case JointValue::Kind::MinusHalfPi:
      return -M_PI / 2;
    case JointValue::Kind::Zero:
    case JointValue::Kind::ZeroExtension:
      return 0;
  }
  return 0;
}

exmap substitution(const Ring& ring, const std::vector<JointValue>& values) {
  exmap m;
  for (const auto& v : values) {
    const auto& j = ring.joints()[v.joint];
    switch (v.kind) {
      case JointValue::Kind::Zero:
        m[j.c] = 1, m[j.s] = 0;
        break;
      case JointValue::Kind::Pi:
        m[j.c] = -1, m[j.s] = 0;
        break;
      case JointValue::Kind::HalfPi:
        m[j.c] = 0, m[j.s] = 1;
        break;
      case JointValue::Kind::MinusHalfPi:
        m[j.c] = 0, m[j.s] = -1;
        break;
      case JointValue::Kind::ZeroExtension:
        m[j.q] = 0;
        break;
    }
  }
  return m;
}

}  // namespace kinegen
