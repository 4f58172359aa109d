// inverse() of a seven-joint arm with a free joint (ik/free_joint.hpp): the closed-form solver of
// the six other joints inside the runtime's free-joint wrapper.
#pragma once

#include <string>

#include "analysis/analysis.hpp"
#include "api/generated_api.hpp"
#include "ik/ik_method.hpp"

namespace kinegen::emitters {

// Text as // comment lines of at most 100 columns, broken at spaces.
std::string comment_lines(const std::string& text);

// The free-joint inverse() after max_ik_solutions: fk_trig the arm's forward-from-trig lambda,
// geometry the six-joint arm's h, o, M (in the free joint's value), solve the six-joint solver's
// call on fk, jac, fk_trig writing at q.
std::string free_joint_inverse(const Analysis& a, const IkMethod& m, const api::Function& f,
                               const std::string& fk_trig, const std::string& geometry,
                               const std::string& solve);

}  // namespace kinegen::emitters
