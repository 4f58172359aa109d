#include <algorithm>

#include "codegen/functions/functions.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"

namespace kinegen::emitters {

// Link-by-link velocity propagation (the seed paper's method), base frame, tool point.
std::string twist(const Analysis& a, const api::Function& f) {
  CodeBuilder b;
  Lowering low(*a.ring, b);
  CodeAlgebra alg{b, low};
  const auto prop = propagate_chain_velocities(alg, a.chain);
  std::vector<std::string> out;
  for (int r = 0; r < 3; ++r) {
    out.push_back("v[" + std::to_string(r) + "] = " + b.as_output(prop.tool_twist[r]) + ";");
    out.push_back("v[" + std::to_string(3 + r) + "] = " + b.as_output(prop.tool_twist[3 + r]) +
                  ";");
  }
  std::sort(out.begin(), out.end());
  return templated_function(a, f, b, out);
}

}  // namespace kinegen::emitters
