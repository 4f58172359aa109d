// A generated function's text from its output statements: the temporaries they need (and no
// other), the sines and cosines and constants those use, in a template on the scalar type S.
#pragma once

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "api/generated_api.hpp"
#include "codegen/code_builder.hpp"

namespace kinegen {

std::string render_function(const Analysis& a, const std::string& signature, CodeBuilder& b,
                            const std::vector<std::string>& outputs);

// A function of the API as the header writes it: its documentation, then the function.
std::string templated_function(const Analysis& a, const api::Function& f, CodeBuilder& b,
                               const std::vector<std::string>& outputs);

}  // namespace kinegen
