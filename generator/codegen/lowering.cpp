#include "codegen/lowering.hpp"

#include "symbolic/canonical.hpp"

namespace kinegen {

using namespace GiNaC;

Lowering::Lowering(const Ring& ring, CodeBuilder& b) : ring_(ring), b_(b) {
  for (size_t i = 0; i < ring.joints().size(); ++i) {
    const auto& j = ring.joints()[i];
    if (j.type == JointType::Revolute) {
      names_[j.c] = {"c" + std::to_string(i + 1), false};
      names_[j.s] = {"s" + std::to_string(i + 1), false};
    } else {
      names_[j.q] = {"q[" + std::to_string(i) + "]", false};
    }
  }
  for (const auto& [s, v] : ring.parameters()) names_[s] = {"p." + s.get_name(), true};
  for (const auto& a : ring.algebraic_constants())
    names_[a.sym] = {"kr" + std::to_string(a.square), true};
  int k = 0;
  for (const auto& t : ring.trig_pairs()) {
    const int dof = static_cast<int>(ring.joints().size());
    if (!t.sum_of.empty() && !angle_sum_name('c', t.sum_of, dof).empty()) {  // c23, s234
      names_[t.c] = {angle_sum_name('c', t.sum_of, dof), false};
      names_[t.s] = {angle_sum_name('s', t.sum_of, dof), false};
    }
    if (t.joint >= 0 || !t.sum_of.empty()) continue;
    names_[t.c] = {"kc" + std::to_string(k), true};
    names_[t.s] = {"ks" + std::to_string(k), true};
    ++k;
  }
}

std::string angle_sum_name(char cs, const std::vector<int>& joints, int dof) {
  if (dof > 9) return "";
  std::string name(1, cs);
  for (int j : joints) name += std::to_string(j + 1);
  return name;
}

CodeValue Lowering::value(const ex& e) {
  CodeValue sum = CodeBuilder::num(0);
  for (const auto& t : canonical_terms(ring_, e)) {
    CodeValue term = CodeBuilder::num(t.coeff.to_double());
    for (const auto& [s, k] : t.symbols) {
      auto it = names_.find(s);
      CodeValue v = CodeBuilder::sym(it->second.first, it->second.second);
      for (int i = 0; i < k; ++i) term = b_.mul(term, v);
    }
    sum = b_.add(sum, term);
  }
  return sum;
}

std::vector<CPose> poses(CodeBuilder& b, Lowering& low, const Chain& ch) {
  CodeAlgebra alg{b, low};
  return chain_poses(alg, ch);
}

std::vector<std::string> pose_outputs(CodeBuilder& b, const CPose& T, const std::string& array,
                                      int offset) {
  std::vector<std::string> out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      const int k = offset + 4 * c + r;
      std::string v =
          r == 3 ? (c == 3 ? "kg_zero + 1.0" : "kg_zero") : b.as_output(c < 3 ? T.R[r][c] : T.p[r]);
      if (r == 3) b.as_output(CodeBuilder::num(0));
      out.push_back(array + "[" + std::to_string(k) + "] = " + v + ";");
    }
  return out;
}

std::vector<std::string> jacobian_outputs(CodeBuilder& b, Lowering& low, const Chain& chain,
                                          const std::vector<CPose>& P, const std::string& array) {
  CodeAlgebra alg{b, low};
  const auto cols = jacobian_columns(alg, chain, P, chain.tool_pose());
  std::vector<std::string> out;
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r)
      out.push_back(array + "[" + std::to_string(6 * j + r) + "] = " + b.as_output(cols[j][r]) +
                    ";");
  return out;
}

}  // namespace kinegen
