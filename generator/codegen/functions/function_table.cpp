#include <map>
#include <stdexcept>
#include <string_view>

#include "codegen/functions/functions.hpp"

namespace kinegen {

std::string emitted_function(const Analysis& a, const api::Function& f) {
  using Emitter = std::string (*)(const Analysis&, const api::Function&);
  static const std::map<std::string_view, Emitter> table = {
      {"forward", emitters::forward},
      {"frames", emitters::frames},
      {"jacobian", emitters::jacobian},
      {"forward_and_jacobian", emitters::forward_and_jacobian},
      {"twist", emitters::twist},
      {"jacobian_dot", emitters::jacobian_dot},
      {"jacobian_dot_qd", emitters::jacobian_dot_qd},
      {"jacobian_hessian", emitters::jacobian_hessian},
      {"singular_factor_name", emitters::singular_factor_name},
      {"singular_factor_class", emitters::singular_factor_class},
      {"singular_factor_power", emitters::singular_factor_power},
      {"singular_factors", emitters::singular_factors},
      {"det_jacobian", emitters::det_jacobian},
      {"singular_factor_gradients", emitters::singular_factor_gradients},
      {"det_jacobian_gradient", emitters::det_jacobian_gradient},
      {"inverse", emitters::inverse},
  };
  const auto it = table.find(f.name);
  if (it == table.end())
    throw std::logic_error("no emitter for the generated function " + std::string(f.name));
  return it->second(a, f);
}

}  // namespace kinegen
