#include "symbolic/angle_sums.hpp"

#include "symbolic/kinematics.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

size_t size_of(const ex& e) {
  // Fewer terms first; among equal term counts, fewer symbol occurrences.
  size_t terms = term_count(e), atoms = 0;
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<symbol>(*it)) ++atoms;
  return terms * 1000 + atoms;
}

}  // namespace

ex rewrite_angle_sums(Ring& ring, const ex& input) {
  ex e = ring.reduce(input);
  const auto& joints = ring.joints();
  const int n = static_cast<int>(joints.size());
  for (int i = 0; i < n; ++i) {
    if (joints[i].type != JointType::Revolute) continue;
    std::vector<int> run{i};
    ex cA = joints[i].c, sA = joints[i].s;
    for (int j = i + 1; j < n && joints[j].type == JointType::Revolute; ++j) {
      if (!e.has(joints[j].c) && !e.has(joints[j].s)) break;
      if (!e.has(cA) && !e.has(sA)) break;
      std::vector<int> next = run;
      next.push_back(j);
      const TrigPair& S = ring.angle_sum_pair(next);
      // q_j = (q_A + q_j) - q_A
      exmap m{{joints[j].c, S.c * cA + S.s * sA}, {joints[j].s, S.s * cA - S.c * sA}};
      ex candidate = ring.reduce(e.subs(m));
      if (size_of(candidate) >= size_of(e)) break;
      e = candidate;
      run = next;
      cA = S.c;
      sA = S.s;
    }
  }
  return e;
}

}  // namespace kinegen
