#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

// One CodeBuilder for both outputs: one sin/cos per joint, and the chain's temporaries shared.
std::string forward_and_jacobian(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  const auto P = poses(b, low, a.chain);
  std::vector<std::string> out = pose_outputs(b, P.back(), "T", 0);
  for (auto& l : jacobian_outputs(b, low, a.chain, P, "J")) out.push_back(std::move(l));
  return templated_function(a, f, b, out);
}

}  // namespace kinegen::emitters
