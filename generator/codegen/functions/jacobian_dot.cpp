#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"
#include "symbolic/dual_algebra.hpp"

namespace kinegen::emitters {

namespace {

using Dual = DualAlgebra<CodeAlgebra>;

// One function's code values, and the Jacobian's columns with their derivatives along rates.
struct DualEmitter {
  CodeBuilder b;
  Lowering low;
  CodeAlgebra alg;

  explicit DualEmitter(const Analysis& a) : low(*a.ring, b), alg{b, low} {}

  std::vector<CodeValue> joint_rates(int dof) const {
    std::vector<CodeValue> qd;
    for (int j = 0; j < dof; ++j) qd.push_back(alg.rate(j));
    return qd;
  }

  std::vector<std::array<Dual::Value, 6>> columns(const Chain& chain,
                                                  std::vector<CodeValue> rates) {
    Dual dual{alg, std::move(rates)};
    const auto P = chain_poses(dual, chain);
    return jacobian_columns(dual, chain, P, chain.tool_pose());
  }
};

}  // namespace

// dJ/dt along qd: the chain algorithm over values that carry their derivative.
std::string jacobian_dot(const Analysis& a, const api::Function& f) {
  DualEmitter e(a);
  const auto cols = e.columns(a.chain, e.joint_rates(a.model.dof()));
  std::vector<std::string> out;
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r)
      out.push_back("Jdot[" + std::to_string(6 * j + r) + "] = " + e.b.as_output(cols[j][r].d) +
                    ";");
  return templated_function(a, f, e.b, out);
}

// J-dot * qd: the columns' derivatives summed with the rates (fewer operations than the
// derivative of the propagated twist, which needs the derivative of the whole tool rotation).
std::string jacobian_dot_qd(const Analysis& a, const api::Function& f) {
  DualEmitter e(a);
  const auto qd = e.joint_rates(a.model.dof());
  const auto cols = e.columns(a.chain, qd);
  std::vector<std::string> out;
  for (int r = 0; r < 6; ++r) {
    CodeValue sum = e.alg.zero();
    for (size_t j = 0; j < cols.size(); ++j) sum = e.alg.add(sum, e.alg.mul(cols[j][r].d, qd[j]));
    out.push_back("Jdot_qd[" + std::to_string(r) + "] = " + e.b.as_output(sum) + ";");
  }
  return templated_function(a, f, e.b, out);
}

// dJ/dq_k for each k: the derivative along the unit rate e_k; the poses' values are the same
// expressions for every k, and the builder shares them.
std::string jacobian_hessian(const Analysis& a, const api::Function& f) {
  DualEmitter e(a);
  const int n = a.model.dof();
  std::vector<std::string> out;
  for (int k = 0; k < n; ++k) {
    std::vector<CodeValue> unit(n, CodeBuilder::num(0));
    unit[k] = CodeBuilder::num(1);
    const auto cols = e.columns(a.chain, unit);
    for (int j = 0; j < n; ++j)
      for (int r = 0; r < 6; ++r)
        out.push_back("dJdq[" + std::to_string(6 * n * k + 6 * j + r) +
                      "] = " + e.b.as_output(cols[j][r].d) + ";");
  }
  return templated_function(a, f, e.b, out);
}

}  // namespace kinegen::emitters
