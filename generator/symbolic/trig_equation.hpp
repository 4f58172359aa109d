// A cos q + B sin q + E = 0 for one joint angle q: the primitive of the singular conditions and of
// analytic inverse kinematics. A numeric layer (the roots for numbers A, B, E) and a symbolic one
// (the closed form over expressions free of q, and its roots once A, B, E are numbers).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace kinegen {

struct TrigRoots {
  bool all = false;       // A = B = E = 0: every q is a solution (q is then empty)
  std::vector<double> q;  // otherwise every real solution in (-pi, pi], distinct, and no other
};

TrigRoots solve_trig_equation(double A, double B, double E);

// The closed form of the solutions. Zero tests are exact (GiNaC's is_zero): pass A, B, E in a
// normal form in which zero is 0.
struct TrigSolution {
  enum class Form {
    All,        // A = B = E = 0
    None,       // A = B = 0, E != 0
    PiValues,   // E = 0 and A = 0 (q in {0, pi}) or B = 0 (q = +-pi/2): exact multiples of pi
    ModPi,      // E = 0: q = atan2(-A, B) mod pi
    PlusMinus,  // q = atan2(B, A) +- acos(-E / sqrt(A^2 + B^2)), real where E^2 <= A^2 + B^2
  };
  Form form = Form::None;
  GiNaC::ex A, B, E;
  std::vector<GiNaC::numeric> pi_multiples;  // PiValues: q = k * pi for each k
  GiNaC::ex phase;                           // ModPi, PlusMinus: atan2(-A, B), atan2(B, A)
  GiNaC::ex half_width;                      // PlusMinus: acos(-E / sqrt(A^2 + B^2))
  std::vector<GiNaC::ex> exact() const;      // the solutions as expressions (PlusMinus: phase +- w)

  // The real solutions where A, B, E take the values a, b, e (theirs at some parameters), in
  // the order of `exact()`, wrapped into (-pi, pi].
  TrigRoots at(double a, double b, double e) const;
};

TrigSolution solve_trig_equation(const GiNaC::ex& A, const GiNaC::ex& B, const GiNaC::ex& E);

// x plus whole turns, in (-pi, pi].
double wrap_angle(double x);

}  // namespace kinegen
