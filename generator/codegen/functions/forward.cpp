#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

std::string forward(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  const auto P = poses(b, low, a.chain);
  return templated_function(a, f, b, pose_outputs(b, P.back(), "T", 0));
}

}  // namespace kinegen::emitters
