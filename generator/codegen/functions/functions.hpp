// One emitter per function of the generated API (api/generated_api.hpp): the function's section
// of <name>.hpp, its documentation included. emitted_function() finds the one for an API entry.
#pragma once

#include <string>

#include "analysis/analysis.hpp"
#include "api/generated_api.hpp"

namespace kinegen::emitters {

std::string forward(const Analysis& a, const api::Function& f);
std::string frames(const Analysis& a, const api::Function& f);
std::string jacobian(const Analysis& a, const api::Function& f);
std::string forward_and_jacobian(const Analysis& a, const api::Function& f);
std::string twist(const Analysis& a, const api::Function& f);
std::string jacobian_dot(const Analysis& a, const api::Function& f);
std::string jacobian_dot_qd(const Analysis& a, const api::Function& f);
std::string jacobian_hessian(const Analysis& a, const api::Function& f);
std::string singular_factor_name(const Analysis& a, const api::Function& f);
std::string singular_factor_class(const Analysis& a, const api::Function& f);
std::string singular_factor_power(const Analysis& a, const api::Function& f);
std::string singular_factors(const Analysis& a, const api::Function& f);
std::string det_jacobian(const Analysis& a, const api::Function& f);
std::string singular_factor_gradients(const Analysis& a, const api::Function& f);
std::string det_jacobian_gradient(const Analysis& a, const api::Function& f);
std::string inverse(const Analysis& a, const api::Function& f);

}  // namespace kinegen::emitters

namespace kinegen {

// The text of API function f for the analysed arm; throws std::logic_error if the API table has
// a function no emitter implements.
std::string emitted_function(const Analysis& a, const api::Function& f);

}  // namespace kinegen
