#include "symbolic/trig_equation.hpp"

#include <cmath>
#include <limits>

namespace kinegen {

using namespace GiNaC;

double wrap_angle(double x) {
  while (x > M_PI) x -= 2 * M_PI;
  while (x <= -M_PI) x += 2 * M_PI;
  return x;
}

namespace {

// A c + B s = 0, A and B not both zero: the two roots, half a turn apart.
std::vector<double> mod_pi_roots(double a, double b) {
  const double q0 = std::atan2(-a, b);
  return {wrap_angle(q0), wrap_angle(q0 + M_PI)};
}

// The roots phi +- w with R cos(q - phi) = -E. |E| above R by a rounding of hypot is a double
// root (the residual there is one rounding of R); a double root is returned once.
std::vector<double> plus_minus_roots(double a, double b, double e) {
  const double R = std::hypot(a, b);
  const double slack = 4 * std::numeric_limits<double>::epsilon() * R;
  if (std::fabs(e) > R + slack) return {};
  const double phi = std::atan2(b, a);
  const double w = std::fabs(e) <= R ? std::acos(-e / R) : (e > 0 ? M_PI : 0.0);
  if (w == 0 || w == M_PI) return {wrap_angle(phi + w)};
  return {wrap_angle(phi + w), wrap_angle(phi - w)};
}

}  // namespace

TrigRoots solve_trig_equation(double A, double B, double E) {
  if (A == 0 && B == 0) return {E == 0, {}};
  if (E == 0) {
    if (A == 0) return {false, {0.0, M_PI}};
    if (B == 0) return {false, {M_PI / 2, -M_PI / 2}};
    return {false, mod_pi_roots(A, B)};
  }
  return {false, plus_minus_roots(A, B, E)};
}

TrigSolution solve_trig_equation(const ex& A, const ex& B, const ex& E) {
  TrigSolution s;
  s.A = A, s.B = B, s.E = E;
  using F = TrigSolution::Form;
  if (A.is_zero() && B.is_zero()) {
    s.form = E.is_zero() ? F::All : F::None;
  } else if (E.is_zero() && (A.is_zero() || B.is_zero())) {
    s.form = F::PiValues;
    // B sin q = 0 or A cos q = 0.
    s.pi_multiples = A.is_zero() ? std::vector<numeric>{0, 1}
                                 : std::vector<numeric>{numeric(1, 2), numeric(-1, 2)};
  } else if (E.is_zero()) {
    s.form = F::ModPi;
    s.phase = atan2(-A, B);
  } else {
    s.form = F::PlusMinus;
    s.phase = atan2(B, A);
    s.half_width = acos(-E / sqrt(pow(A, 2) + pow(B, 2)));
  }
  return s;
}

std::vector<ex> TrigSolution::exact() const {
  switch (form) {
    case Form::All:
    case Form::None:
      return {};
    case Form::PiValues: {
      std::vector<ex> v;
      for (const numeric& k : pi_multiples) v.push_back(k * Pi);
      return v;
    }
    case Form::ModPi:
      return {phase, phase + Pi};
    case Form::PlusMinus:
      return {phase + half_width, phase - half_width};
  }
  return {};
}

TrigRoots TrigSolution::at(double a, double b, double e) const {
  switch (form) {
    case Form::All:
      return {true, {}};
    case Form::None:
      return {};
    case Form::PiValues: {
      // k * pi with k a half or a whole: exact scalings of M_PI, as the numeric layer writes them.
      TrigRoots r;
      for (const numeric& k : pi_multiples) r.q.push_back(k.is_zero() ? 0.0 : k.to_double() * M_PI);
      return r;
    }
    case Form::ModPi:
      return {false, mod_pi_roots(a, b)};
    case Form::PlusMinus:
      return {false, plus_minus_roots(a, b, e)};
  }
  return {};
}

}  // namespace kinegen
