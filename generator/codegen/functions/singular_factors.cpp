#include "codegen/functions/factor_form.hpp"
#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

std::string singular_factors(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  std::vector<std::string> out;
  if (!a.identically_singular) {
    std::vector<CodeValue> vals;
    for (size_t k = 0; k < a.factorization.factors.size(); ++k)
      vals.push_back(low.value(factor_form(a, k)));
    for (size_t k = 0; k < vals.size(); ++k)
      out.push_back("f[" + std::to_string(k) + "] = " + b.as_output(vals[k]) + ";");
  }
  if (out.empty()) out.push_back("(void)f;");
  return templated_function(a, f, b, out);
}

}  // namespace kinegen::emitters
