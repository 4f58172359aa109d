#include "codegen/functions/factor_form.hpp"
#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

// From the factored form: each factor once (in its cheaper form), raised to its power by
// multiplication.
std::string det_jacobian(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  CodeValue det = CodeBuilder::num(a.identically_singular ? 0 : a.factorization.sign);
  if (!a.identically_singular)
    for (size_t k = 0; k < a.factorization.factors.size(); ++k) {
      const CodeValue v = low.value(factor_form(a, k));
      for (int i = 0; i < a.factorization.factors[k].power; ++i) det = b.mul(det, v);
    }
  return templated_function(a, f, b, {"return " + b.as_output(det) + ";"});
}

}  // namespace kinegen::emitters
