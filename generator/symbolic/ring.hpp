// The polynomial ring the symbolic core works in: one (c, s) symbol pair per revolute joint and per
// constant angle that is not a multiple of pi/2, a symbol per prismatic joint variable and per
// link parameter. Everything the core computes is a polynomial in these, kept in normal form
// modulo c^2 + s^2 - 1 (linear in every s): canonical, and an exact zero test.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "model/arm_model.hpp"

namespace kinegen {

using GiNaC::ex;
using GiNaC::symbol;

// How one symbol is written in each output format.
struct SymbolNames {
  std::string text;    // c2, s23, a2, q3
  std::string plain;   // cos(q2), sin(q2+q3), a2, q3: readable back by any CAS
  std::string latex;   // c_{2}, s_{23}, a_{2}, q_{3}
  int rank = 0;        // canonical order: parameters first, then joints base to tool
  bool joint = false;  // a joint variable: a revolute joint's or an angle sum's c or s, or a q
};

struct TrigPair {
  symbol c, s;
  int joint = -1;           // the revolute joint, or -1 for a constant angle
  std::vector<int> sum_of;  // for an angle-sum pair (printing only): the joints summed
  double value = 0;         // constant angles: the angle in radians (a radian group's base angle)
  std::string param;        // a parameter's angle (alpha: tw): the parameter; -tw shares the pair
  // A multiple of pi that is not a multiple of pi/12: its cos and sin are algebraic numbers whose
  // relations beyond c^2 + s^2 = 1 the ring does not know (the analysis says so).
  bool inexact = false;
};

// sqrt(2) or sqrt(3): the constants that the cos and sin of multiples of 15 degrees are made of,
// reduced with sqrt^2 = square so that every identity among them is known to the normal form.
struct AlgebraicConstant {
  symbol sym;
  int square = 0;
};

struct JointVariable {
  JointType type;
  std::string name;
  symbol c, s;  // revolute
  symbol q;     // prismatic: the variable itself
  symbol qd;    // the joint rate dq/dt (velocity propagation)
};

class Ring {
 public:
  explicit Ring(const ArmModel& model);

  const std::vector<JointVariable>& joints() const { return joints_; }
  const std::vector<TrigPair>& trig_pairs() const { return trig_; }
  const std::vector<AlgebraicConstant>& algebraic_constants() const { return algebraic_; }
  bool is_algebraic_constant(const ex& sym) const;
  // A number: rational, or in Q(sqrt(2), sqrt(3)) (no joint or parameter symbol in it).
  bool is_number(const ex& e) const;
  // cos and sin of m * 15 degrees, exactly (in sqrt(2), sqrt(3)).
  std::pair<ex, ex> multiple_of_15deg(int m);
  const symbol& parameter(const std::string& name) const;
  const std::vector<std::pair<symbol, GiNaC::numeric>>& parameters() const { return params_; }

  // A constant angle's (cos, sin), exact: multiples of pi/12 as numbers in Q(sqrt(2), sqrt(3));
  // rational radians as polynomials in one (c, s) pair per group of commensurable angles (0.3 and
  // 0.4 are 3 and 4 times 0.1: their identities hold in the ring); a parameter as its own pair.
  std::pair<ex, ex> cos_sin(const AngleValue& a);
  ex length(const LengthValue& v) const;

  // Adds an angle-sum pair c_{i..j}, s_{i..j} used only for readable printing.
  const TrigPair& angle_sum_pair(const std::vector<int>& joints);

  ex reduce(const ex& e) const;  // expand, then normal form modulo c^2 + s^2 - 1
  ex reduce_with(const ex& e, const std::vector<TrigPair>& pairs) const;

  const SymbolNames& names(const ex& sym) const;
  bool is_joint_symbol(const ex& sym) const;
  // Joints whose variable appears in e (revolute c/s, angle sums, prismatic q).
  std::vector<int> joints_in(const ex& e) const;
  bool has_joint_symbols(const ex& e) const { return !joints_in(e).empty(); }

  // Numeric values for every symbol at configuration q and the default parameters.
  GiNaC::exmap numeric_point(const std::vector<double>& q) const;
  double evaluate(const ex& e, const std::vector<double>& q) const;

 private:
  void name_symbol(const symbol& s, SymbolNames n) { names_[s] = std::move(n); }
  std::string joint_index_text(const std::vector<int>& js) const;
  const symbol& algebraic(int square);
  int constant_pair(const std::string& key, const std::string& arg, const std::string& latex_arg,
                    double value, const std::string& param, bool inexact);
  void group_radian_angles(const ArmModel& model);

  struct RadianGroup {
    GiNaC::numeric base;  // every member is an integer multiple of it
    std::vector<GiNaC::numeric> members;
    int pair = -1;
  };
  std::vector<RadianGroup> radian_groups_;
  std::vector<AlgebraicConstant> algebraic_;

  std::vector<JointVariable> joints_;
  std::vector<TrigPair> trig_;
  std::vector<std::pair<symbol, GiNaC::numeric>> params_;
  std::map<std::string, symbol> param_by_name_;
  std::map<ex, SymbolNames, GiNaC::ex_is_less> names_;
  std::map<std::string, int> constant_angle_by_text_;
  std::map<std::vector<int>, int> sum_pair_index_;
};

}  // namespace kinegen

namespace kinegen {
// GiNaC's own printing: only for numbers and messages (its term order is not deterministic).
std::string to_string(const GiNaC::ex& e);
}  // namespace kinegen
