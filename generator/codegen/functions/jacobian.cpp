#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

// The base frame, about the tool point.
std::string jacobian(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  const auto P = poses(b, low, a.chain);
  return templated_function(a, f, b, jacobian_outputs(b, low, a.chain, P, "J"));
}

}  // namespace kinegen::emitters
