// The rank-drop curves of a plot (J not square or singular everywhere) come from the analysis'
// rank-drop results: on every curve the rank of J is below the generic rank (checked with the
// runtime's DH reference, which shares nothing with the analysis), and a conjunction of joint
// values gives a line only where the view's fixed joints hold their values.
#include <gtest/gtest.h>

#include <kinegen/runtime/reference.hpp>
#include <set>
#include <string>

#include "analysis/analysis.hpp"
#include "plot/plot.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"

namespace kinegen::test {
namespace {

struct Case {
  NumericRobot robot;
  Analysis a;
};

Case case_of(const std::string& name) {
  Case c{numeric_robot(name), {}};
  AnalysisOptions o;
  o.quiet = true;
  c.a = analyze(c.robot.spec, o);
  return c;
}

plot::PlotResult plot_of(Case& c, int x, int y, const std::vector<std::optional<double>>& fixed) {
  plot::PlotRequest req;
  req.x = x;
  req.y = y;
  req.fixed = fixed;
  req.nx = req.ny = 40;
  req.avoid_singular_view = false;
  return plot::make_plot(c.a, req);
}

std::set<std::string> formulas(const plot::PlotResult& r) {
  std::set<std::string> out;
  for (const auto& c : r.curves) out.insert(c.formula);
  return out;
}

// Every vertex of every curve: the reference J there has rank below the generic rank.
void expect_rank_drops_on_curves(Case& c, const plot::PlotResult& r) {
  std::vector<int> rows(c.robot.spec.task_rows.begin(), c.robot.spec.task_rows.end());
  for (const auto& curve : r.curves) {
    ASSERT_TRUE(curve.rank_drop);
    for (const auto& line : curve.lines)
      for (const auto& p : line) {
        std::vector<double> q = r.view.q;
        q[r.view.x] = p[0];
        q[r.view.y] = p[1];
        const Eigen::MatrixXd J = runtime::task_jacobian(c.robot.table(), q.data(), rows);
        EXPECT_LT(runtime::numeric_rank(J, 1e-8), c.a.generic_rank) << curve.formula;
      }
  }
}

TEST(PlotRankDrop, Iiwa7ElbowLineAlwaysAndShoulderLineWhereTheWristHoldsItsValue) {
  Case c = case_of("iiwa7");  // 7 joints: J is 6 x 7, generic rank 6
  ASSERT_FALSE(c.a.square);
  // q6 = 0: the conjunction q2 in {0, pi} and q6 in {0, pi} holds along q2 = 0 as well.
  const plot::PlotResult at_zero = plot_of(c, 1, 3, {0.3, {}, 0.4, {}, 0.2, 0.0, 0.1});
  EXPECT_EQ(formulas(at_zero), (std::set<std::string>{"s2", "s4"}));
  expect_rank_drops_on_curves(c, at_zero);
  // q6 = 0.5 and q3 = 0.4: no conjunction holds, only the common factor s4 of the minors.
  const plot::PlotResult off = plot_of(c, 1, 3, {0.3, {}, 0.4, {}, 0.2, 0.5, 0.1});
  EXPECT_EQ(formulas(off), (std::set<std::string>{"s4"}));
  expect_rank_drops_on_curves(c, off);
}

TEST(PlotRankDrop, SeedArmConjunctionIsALineOnlyWhereItsOtherJointHolds) {
  Case c = case_of("seed_rrrrrr");  // rank drops where q4 and q5 are both in {0, pi}
  ASSERT_TRUE(c.a.identically_singular);
  const plot::PlotResult on = plot_of(c, 3, 0, {{}, 0.3, 0.2, {}, 0.0, 0.4});
  EXPECT_EQ(formulas(on), (std::set<std::string>{"s4"}));
  expect_rank_drops_on_curves(c, on);
  const plot::PlotResult off = plot_of(c, 3, 0, {{}, 0.3, 0.2, {}, 0.4, 0.4});
  EXPECT_TRUE(off.curves.empty());
  // Both joints of the conjunction plotted: isolated points, not drawn.
  const plot::PlotResult both = plot_of(c, 3, 4, {0.1, 0.3, 0.2, {}, {}, 0.4});
  EXPECT_TRUE(both.curves.empty());
}

TEST(PlotRankDrop, WholeViewOnACommonFactorIsOneEverywhereCurve) {
  Case c = case_of("seed_rrrrrp");  // common factor sin(q4) of the 5 x 5 minors
  const plot::PlotResult r = plot_of(c, 0, 1, {{}, {}, 0.2, 0.0, 0.3, 0.2});
  ASSERT_EQ(r.curves.size(), 1u);
  EXPECT_TRUE(r.curves[0].everywhere);
  EXPECT_EQ(r.curves[0].formula, "every 5 x 5 minor");
  const plot::PlotResult lines = plot_of(c, 3, 0, {{}, 0.1, 0.2, {}, 0.3, 0.2});
  EXPECT_EQ(formulas(lines), (std::set<std::string>{"s4"}));
  expect_rank_drops_on_curves(c, lines);
}

}  // namespace
}  // namespace kinegen::test
