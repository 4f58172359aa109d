#include "codegen/functions/factor_form.hpp"
#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"
#include "symbolic/derivative.hpp"

namespace kinegen::emitters {

namespace {

// Factor k's partial derivatives, one per joint: exact symbolic derivatives of its expanded form.
std::vector<CodeValue> factor_gradient(const Analysis& a, Lowering& low, std::size_t k) {
  std::vector<CodeValue> g;
  for (int j = 0; j < a.model.dof(); ++j)
    g.push_back(low.value(joint_derivative(*a.ring, a.factorization.factors[k].expr, j)));
  return g;
}

}  // namespace

std::string singular_factor_gradients(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  std::vector<std::string> out;
  const int n = a.model.dof();
  if (!a.identically_singular)
    for (std::size_t k = 0; k < a.factorization.factors.size(); ++k) {
      const auto g = factor_gradient(a, low, k);
      for (int j = 0; j < n; ++j)
        out.push_back("grad_f[" + std::to_string(n * static_cast<int>(k) + j) +
                      "] = " + b.as_output(g[static_cast<std::size_t>(j)]) + ";");
    }
  if (out.empty()) out.push_back("(void)grad_f;");
  return templated_function(a, f, b, out);
}

// The product rule on the factored form, never d(det)/det: det = sign * prod f_k^p_k, so
// d det = sign * sum_k p_k f_k^(p_k - 1) (prod over m != k of f_m^p_m) d f_k, which stays right
// where a factor vanishes.
std::string det_jacobian_gradient(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  const int n = a.model.dof();
  std::vector<CodeValue> grad(static_cast<std::size_t>(n), CodeBuilder::num(0));
  if (!a.identically_singular) {
    const auto& fs = a.factorization.factors;
    const auto [value, powered] = factor_values(a, b, low);
    // prefix[k] * suffix[k + 1]: the product of every other factor's power.
    std::vector<CodeValue> prefix{CodeBuilder::num(a.factorization.sign)};
    for (const CodeValue& p : powered) prefix.push_back(b.mul(prefix.back(), p));
    std::vector<CodeValue> suffix(fs.size() + 1, CodeBuilder::num(1));
    for (std::size_t k = fs.size(); k-- > 0;) suffix[k] = b.mul(powered[k], suffix[k + 1]);
    for (std::size_t k = 0; k < fs.size(); ++k) {
      CodeValue w = b.mul(prefix[k], suffix[k + 1]);
      w = b.mul(w, CodeBuilder::num(fs[k].power));
      for (int i = 1; i < fs[k].power; ++i) w = b.mul(w, value[k]);
      const auto g = factor_gradient(a, low, k);
      for (int j = 0; j < n; ++j) {
        const auto u = static_cast<std::size_t>(j);
        grad[u] = b.add(grad[u], b.mul(w, g[u]));
      }
    }
  }
  std::vector<std::string> out;
  for (int j = 0; j < n; ++j)
    out.push_back("grad_det[" + std::to_string(j) +
                  "] = " + b.as_output(grad[static_cast<std::size_t>(j)]) + ";");
  return templated_function(a, f, b, out);
}

}  // namespace kinegen::emitters
