#include "codegen/functions/general_6r_equations.hpp"

#include <kinegen/runtime/ik_general_6r_closure.hpp>
#include <vector>

#include "symbolic/kinematics.hpp"

namespace kinegen::emitters {

namespace {

namespace ik6r = runtime::ik6r;

// Code values as the closure algebra's values: the emitted statements.
struct CodeValueAlgebra {
  using Value = CodeValue;
  CodeBuilder& b;
  CodeValue zero() const { return CodeBuilder::num(0); }
  CodeValue one() const { return CodeBuilder::num(1); }
  CodeValue num(double x) const { return CodeBuilder::num(x); }
  CodeValue add(const CodeValue& x, const CodeValue& y) const { return b.add(x, y); }
  CodeValue sub(const CodeValue& x, const CodeValue& y) const { return b.sub(x, y); }
  CodeValue mul(const CodeValue& x, const CodeValue& y) const { return b.mul(x, y); }
  CodeValue neg(const CodeValue& x) const { return b.neg(x); }
  bool is_zero(const CodeValue& x) const { return x.is_zero(); }
};

ik6r::RigidOf<ex> rigid(const Transform& T) {
  ik6r::RigidOf<ex> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.R[i][j] = T.R[i][j];
    r.t[i] = T.p[i];
  }
  return r;
}

ik6r::RigidOf<ex> reduced(const Ring& ring, ik6r::RigidOf<ex> r) {
  for (auto& row : r.R)
    for (auto& e : row) e = ring.reduce(e);
  for (auto& e : r.t) e = ring.reduce(e);
  return r;
}

ik6r::RigidOf<CodeValue> lowered(const ik6r::RigidOf<ex>& r,
                                 const std::function<CodeValue(const ex&)>& lower) {
  ik6r::RigidOf<CodeValue> c;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c.R[i][j] = lower(r.R[i][j]);
    c.t[i] = lower(r.t[i]);
  }
  return c;
}

}  // namespace

EmittedEquations general_6r_equations(const Ring& ring, const IkGeometry& g,
                                      const std::function<CodeValue(const ex&)>& lower) {
  RingAlgebra x{ring};  // the exact links (compose and inverse need no is_zero)
  // The loop Rz(q1) C0 Rz(q2) ... C4 Rz(q6) C5 = I: C_j = F_j^-1 F_j+1 of the joints' frames, and
  // C5 = (F_0^-1 T M^-1 F_5)^-1 = (F_5^-1 M) T^-1 F_0, the pose's link.
  ik6r::RigidOf<ex> F[6];
  for (int j = 0; j < 6; ++j) F[j] = rigid(g.frame[j]);
  ik6r::RigidOf<CodeValue> arm[5];
  for (int j = 0; j < 5; ++j)
    arm[j] = lowered(reduced(ring, compose(x, inverse(x, F[j]), F[j + 1])), lower);
  const auto tool = lowered(reduced(ring, compose(x, inverse(x, F[5]), rigid(g.home))), lower);
  const auto base = lowered(reduced(ring, F[0]), lower);
  EmittedEquations out;
  out.call = "kinegen::runtime::ik6r::generated_equations(";
  for (int k = 0; k < 6; ++k) {
    const std::string name = "kg_eq" + std::to_string(k);
    CodeBuilder b("kg" + std::to_string(k) + "_");
    CodeValueAlgebra alg{b};
    ik6r::RigidOf<CodeValue> T, C[6], L[6];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        T.R[r][c] = CodeBuilder::sym("kg_T[" + std::to_string(4 * c + r) + "]", true);
      T.t[r] = CodeBuilder::sym("kg_T[" + std::to_string(12 + r) + "]", true);
    }
    for (int j = 0; j < 5; ++j) C[j] = arm[j];
    // One call at a time (see sum_of_products in the closure header).
    const auto pose_inverse = inverse(alg, T);
    const auto tool_from_pose = compose(alg, tool, pose_inverse);
    C[5] = compose(alg, tool_from_pose, base);
    ik6r::links_from(alg, C, k, L);
    const auto e = ik6r::closure_equations(alg, L);
    std::vector<std::string> assign;
    auto put = [&](const char* m, int r, int c, const CodeValue& v) {
      if (!v.is_zero())
        assign.push_back("kg_e." + std::string(m) + "[" + std::to_string(r) + "][" +
                         std::to_string(c) + "] = " + CodeBuilder::expression(v) + ";");
    };
    for (int r = 0; r < 14; ++r) {
      for (int c = 0; c < 9; ++c) put("P0", r, c, e.P0[r][c]);
      for (int c = 0; c < 9; ++c) put("Pc", r, c, e.Pc[r][c]);
      for (int c = 0; c < 9; ++c) put("Ps", r, c, e.Ps[r][c]);
      for (int c = 0; c < 8; ++c) put("Q", r, c, e.Q[r][c]);
    }
    out.lambdas += "  // The 14 equations of the closure started at joint " +
                   std::to_string(k + 1) + " (kinegen/runtime/ik_general_6r_closure.hpp).\n";
    out.lambdas += "  auto " + name +
                   " = [&](const double* kg_T, kinegen::runtime::ik6r::EquationsOf<double>& "
                   "kg_e) {\n";
    // Only what the start reads: its links' other columns go unused (the last two links give a
    // point and a direction of an axis).
    for (const auto& l : b.live_lines(assign)) out.lambdas += "    " + l + "\n";
    for (const auto& l : assign) out.lambdas += "    " + l + "\n";
    out.lambdas += "  };\n";
    out.call += (k ? ", " : "") + name;
  }
  out.call += ")";
  return out;
}

}  // namespace kinegen::emitters
