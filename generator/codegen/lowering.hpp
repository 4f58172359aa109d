// From the symbolic core's values to the emitter's: ring polynomials as folded code, the chain
// algorithm over code values, and the pose and Jacobian output statements every kinematic
// function writes.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "codegen/code_builder.hpp"
#include "symbolic/chain.hpp"
#include "symbolic/chain_algorithm.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

// Turns ring polynomials into folded code, walking terms in canonical order (never GiNaC's
// hash order) so that the same spec always gives the same code.
class Lowering {
 public:
  Lowering(const Ring& ring, CodeBuilder& b);

  CodeValue value(const GiNaC::ex& e);

 private:
  const Ring& ring_;
  CodeBuilder& b_;
  std::map<GiNaC::ex, std::pair<std::string, bool>, GiNaC::ex_is_less> names_;
};

// The code name of an angle sum's cosine or sine (c23, s234: 'c' or 's', then joint numbers), or
// "" where joint numbers would not be read back unambiguously (arms of 10 joints or more).
std::string angle_sum_name(char cs, const std::vector<int>& joints, int dof);

// The angle sums (joint lists) that evaluating the sums `used` selects takes, each with every
// shorter sum it is built from: c234 needs c23 and s23 (c234 = c23 * c4 - s23 * s4).
template <class Used>
std::set<std::vector<int>> angle_sums_needed(const Ring& ring, Used&& used) {
  std::set<std::vector<int>> sums;
  for (const auto& t : ring.trig_pairs())
    if (!t.sum_of.empty() && used(t))
      for (size_t n = 2; n <= t.sum_of.size(); ++n)
        sums.insert(std::vector<int>(t.sum_of.begin(), t.sum_of.begin() + static_cast<long>(n)));
  return sums;
}

// Code values as an algebra for the chain algorithm: every product and sum one folded temporary.
struct CodeAlgebra {
  using Value = CodeValue;
  CodeBuilder& b;
  Lowering& low;
  CodeValue zero() const { return CodeBuilder::num(0); }
  CodeValue one() const { return CodeBuilder::num(1); }
  CodeValue add(const CodeValue& x, const CodeValue& y) const { return b.add(x, y); }
  CodeValue sub(const CodeValue& x, const CodeValue& y) const { return b.sub(x, y); }
  CodeValue mul(const CodeValue& x, const CodeValue& y) const { return b.mul(x, y); }
  CodeValue neg(const CodeValue& x) const { return b.neg(x); }
  CodeValue finish(const CodeValue& x) const { return x; }
  CodeValue cos_of(const ElementaryTransform& e) const { return low.value(e.c); }
  CodeValue sin_of(const ElementaryTransform& e) const { return low.value(e.s); }
  CodeValue length_of(const ElementaryTransform& e) const { return low.value(e.length); }
  CodeValue scale_of(const ElementaryTransform& e) const { return low.value(e.scale); }
  CodeValue rate(int joint) const {
    return CodeBuilder::sym("qd[" + std::to_string(joint) + "]", false);
  }
};

using CPose = PoseOf<CodeValue>;

// All poses along the chain: pose m = after m ops.
std::vector<CPose> poses(CodeBuilder& b, Lowering& low, const Chain& ch);

// Output statements for a pose as a column-major 4x4 at array[offset..offset+15].
std::vector<std::string> pose_outputs(CodeBuilder& b, const CPose& T, const std::string& array,
                                      int offset);

// Output statements for the geometric Jacobian (world frame, tool point), 6 x dof column-major.
std::vector<std::string> jacobian_outputs(CodeBuilder& b, Lowering& low, const Chain& chain,
                                          const std::vector<CPose>& P, const std::string& array);

}  // namespace kinegen
