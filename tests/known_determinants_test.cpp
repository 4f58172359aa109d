// Published determinants (the list; each was also checked numerically against an
// independent DH implementation when the specs were written) are reproduced exactly, factor by
// factor, up to sign and order.
#include <gtest/gtest.h>

#include <map>

#include "analysis/analysis.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"

namespace kinegen::test {
namespace {

using namespace GiNaC;

// c23 -> cos(q2 + q3) in the ring's c/s symbols, by the angle-addition formulas.
symtab table_for(const Ring& ring) {
  symtab t;
  for (const auto& [s, v] : ring.parameters()) t[s.get_name()] = s;
  const auto& js = ring.joints();
  for (size_t i = 0; i < js.size(); ++i)
    if (js[i].type == JointType::Prismatic) t[js[i].name] = js[i].q;
  std::function<void(std::string, ex, ex, size_t)> sums = [&](std::string idx, ex c, ex s,
                                                              size_t next) {
    if (!idx.empty()) {
      t["c" + idx] = expand(c);
      t["s" + idx] = expand(s);
    }
    for (size_t j = next; j < js.size() && j < 9; ++j) {
      if (js[j].type != JointType::Revolute) continue;
      ex cj = js[j].c, sj = js[j].s;
      if (idx.empty())
        sums(std::to_string(j + 1), cj, sj, j + 1);
      else
        sums(idx + std::to_string(j + 1), c * cj - s * sj, s * cj + c * sj, j + 1);
    }
  };
  sums("", 1, 0, 0);
  return t;
}

struct Known {
  std::string robot;
  std::vector<std::string> factors;
};

class KnownDeterminant : public ::testing::TestWithParam<Known> {};

TEST_P(KnownDeterminant, FactorsMatch) {
  const Known& k = GetParam();
  Analysis a = analyze(parse_robot_spec_file(robot_path(k.robot)), {true});
  ASSERT_TRUE(a.square);
  ASSERT_FALSE(a.identically_singular);
  parser read(table_for(*a.ring), true);
  std::vector<ex> expected;
  ex product = 1;
  for (const auto& f : k.factors) {
    expected.push_back(read(f));
    product *= expected.back();
  }
  const Ring& ring = *a.ring;
  const bool same = ring.reduce(a.det - product).is_zero();
  const bool opposite = ring.reduce(a.det + product).is_zero();
  EXPECT_TRUE(same || opposite) << "det J differs from the published form";

  // Factor by factor (powers expanded), up to sign.
  std::vector<ex> got;
  for (const auto& f : a.factorization.factors)
    for (int p = 0; p < f.power; ++p)
      if (!is_a<numeric>(f.expr)) got.push_back(f.expr);
  ASSERT_EQ(got.size(), expected.size()) << "number of factors";
  for (const auto& e : expected) {
    auto it = std::find_if(got.begin(), got.end(), [&](const ex& g) {
      return ring.reduce(g - e).is_zero() || ring.reduce(g + e).is_zero();
    });
    ASSERT_NE(it, got.end()) << "missing factor " << e;
    got.erase(it);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Published, KnownDeterminant,
    ::testing::Values(Known{"stanford", {"q3", "q3", "s2", "s5"}},
                      Known{"puma560", {"a2", "s5", "d4*c3 + a3*s3", "a2*c2 + a3*c23 - d4*s23"}},
                      Known{"ur5", {"a2", "a3", "s3", "s5", "a2*c2 + a3*c23 + d5*s234"}},
                      Known{"rx90", {"D3", "RL4", "c3", "s5", "D3*c2 + RL4*s23"}},
                      Known{"scara", {"L1", "L2", "s2"}}, Known{"planar3r", {"L1", "L2", "s2"}}),
    [](const auto& info) { return info.param.robot; });

}  // namespace
}  // namespace kinegen::test
