// Test support: the Jacobian straight from a DH table in quadruple precision (__float128, 113-bit
// mantissa, eps ~ 1e-34), and its rank by Gaussian elimination with complete pivoting. A twist of
// 5e-7 rad makes two columns of J differ by ~5e-7, and two such twists make minors of ~1e-13:
// double-precision SVD cannot tell those from round-off with any margin, quad precision can (by
// twenty orders). Nothing of the symbolic core is used: only the parsed spec's numbers.
#pragma once

#include <quadmath.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "spec/robot_spec.hpp"

namespace kinegen::test {

using quad = __float128;

inline quad to_quad(const GiNaC::numeric& x) {
  // A rational: numerator and denominator are exact as doubles for every spec value (at most 17
  // significant digits), and the quotient is rounded once, in quad precision.
  return static_cast<quad>(x.numer().to_double()) / static_cast<quad>(x.denom().to_double());
}

// M_PIq needs GNU literals (-std=gnu++20); acos(-1) in quad precision is pi to the last bit.
inline quad quad_pi() { return acosq(-1); }

struct QuadRow {
  bool revolute;
  quad a, alpha, d, theta;
};

// overrides: parameter name -> value (radians or metres) instead of the spec's default.
inline std::vector<QuadRow> quad_rows(const RobotSpec& spec) {
  auto param = [&](const std::string& n) { return to_quad(spec.find_parameter(n)->value); };
  auto len = [&](const LengthValue& v) {
    return v.param.empty() ? to_quad(v.number) : v.sign * param(v.param);
  };
  auto ang = [&](const AngleValue& v) -> quad {
    if (v.kind == AngleValue::Kind::Param) return v.sign * param(v.param);
    return v.kind == AngleValue::Kind::PiMultiple ? to_quad(v.number) * quad_pi()
                                                  : to_quad(v.number);
  };
  std::vector<QuadRow> rows;
  for (const auto& j : spec.joints)
    rows.push_back({j.type == JointType::Revolute, len(j.a), ang(j.alpha), len(j.d), ang(j.theta)});
  return rows;
}

using QuadMatrix = std::vector<std::vector<quad>>;

// The geometric Jacobian (base frame, tool origin), rows vx vy vz wx wy wz.
inline QuadMatrix quad_jacobian(const RobotSpec& spec, const std::vector<quad>& q) {
  using M4 = std::array<std::array<quad, 4>, 4>;
  auto mul = [](const M4& A, const M4& B) {
    M4 C{};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) C[r][c] += A[r][k] * B[k][c];
    return C;
  };
  auto eye = [] {
    M4 I{};
    for (int i = 0; i < 4; ++i) I[i][i] = 1;
    return I;
  };
  auto rz = [&](quad t) {
    M4 m = eye();
    m[0][0] = cosq(t), m[0][1] = -sinq(t), m[1][0] = sinq(t), m[1][1] = cosq(t);
    return m;
  };
  auto rx = [&](quad t) {
    M4 m = eye();
    m[1][1] = cosq(t), m[1][2] = -sinq(t), m[2][1] = sinq(t), m[2][2] = cosq(t);
    return m;
  };
  auto tz = [&](quad d) {
    M4 m = eye();
    m[2][3] = d;
    return m;
  };
  auto tx = [&](quad a) {
    M4 m = eye();
    m[0][3] = a;
    return m;
  };
  const auto rows = quad_rows(spec);
  const size_t n = rows.size();
  M4 T = eye();
  std::vector<std::array<quad, 3>> z(n), o(n);
  auto axis = [&](size_t i) {
    for (int k = 0; k < 3; ++k) z[i][k] = T[k][2], o[i][k] = T[k][3];
  };
  for (size_t i = 0; i < n; ++i) {
    const QuadRow& r = rows[i];
    const quad theta = r.theta + (r.revolute ? q[i] : 0), d = r.d + (r.revolute ? 0 : q[i]);
    if (spec.convention == Convention::Standard) {
      axis(i);
      T = mul(mul(mul(mul(T, rz(theta)), tz(d)), tx(r.a)), rx(r.alpha));
    } else {
      T = mul(mul(T, rx(r.alpha)), tx(r.a));
      axis(i);
      T = mul(mul(T, rz(theta)), tz(d));
    }
  }
  QuadMatrix J(6, std::vector<quad>(n, 0));
  for (size_t i = 0; i < n; ++i) {
    std::array<quad, 3> p{T[0][3] - o[i][0], T[1][3] - o[i][1], T[2][3] - o[i][2]};
    if (rows[i].revolute) {
      J[0][i] = z[i][1] * p[2] - z[i][2] * p[1];
      J[1][i] = z[i][2] * p[0] - z[i][0] * p[2];
      J[2][i] = z[i][0] * p[1] - z[i][1] * p[0];
      for (int k = 0; k < 3; ++k) J[3 + k][i] = z[i][k];
    } else {
      for (int k = 0; k < 3; ++k) J[k][i] = z[i][k];
    }
  }
  return J;
}

inline QuadMatrix quad_task_jacobian(const RobotSpec& spec, const std::vector<quad>& q) {
  const QuadMatrix J = quad_jacobian(spec, q);
  QuadMatrix out;
  for (int r : spec.task_rows) out.push_back(J[r]);
  return out;
}

// Rank with pivots below 1e-26 of the largest entry counted as zero: round-off in quad is ~1e-32
// here, a product of three 5e-7 twists ~1e-19.
inline int quad_rank(QuadMatrix a) {
  const size_t m = a.size(), n = m ? a[0].size() : 0;
  quad scale = 0;
  for (auto& row : a)
    for (quad x : row) scale = std::max(scale, fabsq(x));
  int rank = 0;
  for (size_t k = 0; k < std::min(m, n); ++k) {
    size_t pr = k, pc = k;
    quad best = 0;
    for (size_t r = k; r < m; ++r)
      for (size_t c = k; c < n; ++c)
        if (fabsq(a[r][c]) > best) best = fabsq(a[r][c]), pr = r, pc = c;
    if (best <= static_cast<quad>(1e-26) * std::max(scale, static_cast<quad>(1))) break;
    std::swap(a[k], a[pr]);
    for (auto& row : a) std::swap(row[k], row[pc]);
    for (size_t r = k + 1; r < m; ++r) {
      const quad f = a[r][k] / a[k][k];
      for (size_t c = k; c < n; ++c) a[r][c] -= f * a[k][c];
    }
    ++rank;
  }
  return rank;
}

inline quad quad_det(QuadMatrix a) {
  const size_t n = a.size();
  quad det = 1;
  for (size_t k = 0; k < n; ++k) {
    size_t p = k;
    for (size_t r = k + 1; r < n; ++r)
      if (fabsq(a[r][k]) > fabsq(a[p][k])) p = r;
    if (a[p][k] == 0) return 0;
    if (p != k) std::swap(a[k], a[p]), det = -det;
    det *= a[k][k];
    for (size_t r = k + 1; r < n; ++r) {
      const quad f = a[r][k] / a[k][k];
      for (size_t c = k; c < n; ++c) a[r][c] -= f * a[k][c];
    }
  }
  return det;
}

inline std::vector<quad> quad_random_q(const RobotSpec& spec, std::mt19937_64& rng) {
  std::vector<quad> q;
  for (const auto& j : spec.joints) {
    const double u = static_cast<double>(rng() >> 11) / 9007199254740992.0;  // [0, 1)
    q.push_back(j.type == JointType::Revolute ? static_cast<quad>((2 * u - 1) * M_PI)
                                              : static_cast<quad>(0.05 + 0.45 * u));
  }
  return q;
}

}  // namespace kinegen::test
