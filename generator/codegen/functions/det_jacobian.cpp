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
  for (const CodeValue& p : factor_values(a, b, low).powered) det = b.mul(det, p);
  return templated_function(a, f, b, {"return " + b.as_output(det) + ";"});
}

}  // namespace kinegen::emitters
