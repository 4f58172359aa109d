// The numbers DH extraction computes with: exact elements of Q(sqrt(2), sqrt(3)) (what rational
// lengths and the cos/sin of multiples of 15 degrees are made of) where the URDF's values are
// exact, and long doubles where they are not (an angle that is not a multiple of pi/12, an axis
// that no rotation by such angles gives). Every zero test on exact numbers is exact.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>

namespace kinegen::urdf {

// a + b*sqrt(2) + c*sqrt(3) + d*sqrt(6), or an approximation `v` alone (exact == false). `v` is
// the value in both cases.
struct Num {
  bool exact = true;
  std::array<GiNaC::numeric, 4> q{0, 0, 0, 0};
  long double v = 0;

  Num() = default;
  Num(int i) : q{i, 0, 0, 0}, v(i) {}  // NOLINT: integers are exact numbers
  static Num rational(const GiNaC::numeric& r);
  static Num approx(long double x);
  bool is_rational() const { return exact && q[1].is_zero() && q[2].is_zero() && q[3].is_zero(); }
  // Exactly zero; an inexact number within tol of zero.
  bool is_zero(long double tol = 1e-12L) const;
  std::string exact_text() const;  // "1/2*sqrt(2)+1/10"; exact numbers only
};

Num operator+(const Num& a, const Num& b);
Num operator-(const Num& a, const Num& b);
Num operator-(const Num& a);
Num operator*(const Num& a, const Num& b);
Num operator/(const Num& a, const Num& b);  // b nonzero
// The square root of a >= 0: exact where it lies in the field (r, r*sqrt(2), r*sqrt(3),
// r*sqrt(6) for rational r), else approximate.
Num sqrt_of(const Num& a);

// cos and sin of k * 15 degrees, exactly.
std::pair<Num, Num> cos_sin_15deg(int k);

// An angle: k * 15 degrees exactly, or `rad` radians approximately.
struct Angle {
  std::optional<int> k;  // in (-12, 12]
  long double rad = 0;
  bool exact() const { return k.has_value(); }
};

// The angle of the direction (x, y) (not necessarily of length 1; not both zero): exact where it
// is a multiple of 15 degrees exactly.
Angle angle_of(const Num& x, const Num& y);
Angle angle_from_cos_sin(const Num& c, const Num& s);  // the same, named for readability

using Vec = std::array<Num, 3>;
Vec operator+(const Vec& a, const Vec& b);
Vec operator-(const Vec& a, const Vec& b);
Vec operator*(const Num& s, const Vec& a);
Num dot(const Vec& a, const Vec& b);
Vec cross(const Vec& a, const Vec& b);
bool is_zero(const Vec& a, long double tol = 1e-12L);

// A rotation (columns are the frame's axes) and an origin, in the frame it is given in.
struct Pose {
  std::array<Vec, 3> col;  // x, y, z axes
  Vec p;
  static Pose identity();
  Num r(int row, int c) const { return col[c][row]; }
  Vec apply(const Vec& v) const;  // R v (a direction)
};
Pose compose(const Pose& a, const Pose& b);  // a * b
Pose inverse(const Pose& a);

}  // namespace kinegen::urdf
