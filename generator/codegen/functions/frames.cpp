#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

std::string frames(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  const auto P = poses(b, low, a.chain);
  std::vector<std::string> out;
  for (int i = 0; i < a.model.dof(); ++i)
    for (auto& l : pose_outputs(b, P[a.chain.link_end[i]], "T", 16 * i))
      out.push_back(std::move(l));
  return templated_function(a, f, b, out);
}

}  // namespace kinegen::emitters
