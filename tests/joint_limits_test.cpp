// Singular sets against the joint limits (issue 19 item 3): every printed sample lies inside the
// limits and is singular by the runtime's numeric reference J; a set is marked outside the limits
// only where no value of it (any turn) lies inside them, checked here by an independent wrap and a
// dense scan. On SCARA, Stanford and iiwa7 variants and on seeded random arms with limits.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <kinegen/runtime/measures.hpp>
#include <kinegen/runtime/reference.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "analysis/analysis.hpp"
#include "report/report.hpp"
#include "report/solution_text.hpp"
#include "support/analyze_spec.hpp"
#include "support/random_limited_arm.hpp"
#include "support/robots.hpp"
#include "symbolic/numeric_eval.hpp"

namespace kinegen::test {
namespace {

// The smallest value v + 2 pi k at or above lo (revolute), or v (prismatic), within [lo, hi]:
// written here apart from the generator's value_within_limits.
bool some_turn_inside(double v, std::pair<double, double> lim, bool revolute) {
  const double tol = 1e-12;
  if (!revolute) return v >= lim.first - tol && v <= lim.second + tol;
  const double r = std::fmod(v - lim.first, 2 * M_PI);
  const double w = lim.first + (r < 0 ? r + 2 * M_PI : r);  // in [lo, lo + 2 pi)
  return w <= lim.second + tol || w - 2 * M_PI >= lim.first - tol;
}

bool inside_limits(const RobotSpec& spec, const std::vector<double>& q) {
  for (int j = 0; j < spec.dof(); ++j)
    if (spec.joints[j].limits &&
        (q[j] < spec.joints[j].limits->first || q[j] > spec.joints[j].limits->second))
      return false;
  return true;
}

std::string show(const std::vector<double>& q) {
  std::ostringstream s;
  s.precision(17);
  for (double x : q) s << x << " ";
  return s.str();
}

struct Checked {
  int samples = 0, outside = 0, no_sample = 0, inside = 0, implicit_inside = 0;
};

class LimitsCheckFixture {
 public:
  explicit LimitsCheckFixture(const std::string& spec_text, bool rank_drop = true)
      : robot(numeric_robot_of(parse_robot_spec_text(spec_text, "variant.yaml"))) {
    AnalysisOptions o;
    o.quiet = true;
    o.rank_drop = rank_drop;
    analysis = analyze(robot.spec, o);
  }
  Eigen::MatrixXd ref_J(const std::vector<double>& q) const {
    return runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows);
  }
  // sigma_min ~ 0 relative to the scale of J there (sigma_max, at least 1).
  void expect_singular(const std::vector<double>& q, const std::string& what) const {
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(ref_J(q)).singularValues();
    EXPECT_LT(runtime::sigma_min(ref_J(q)), 1e-9 * std::max(1.0, s[0]))
        << what << " at " << show(q);
  }
  // Every sample in the JSON report and in the text report: inside the limits, singular.
  void check_printed_samples(Checked& c) const {
    Analysis& a = const_cast<Analysis&>(analysis);
    const nlohmann::json js = nlohmann::json::parse(render_report(a, ReportFormat::Json));
    for (const auto& s : js.at("samples")) {
      const auto q = s.at("q").get<std::vector<double>>();
      ASSERT_EQ(q.size(), static_cast<size_t>(robot.spec.dof()));
      EXPECT_TRUE(inside_limits(robot.spec, q))
          << "JSON sample outside the limits: " << s.at("condition").get<std::string>() << " at "
          << show(q);
      if (analysis.rank_drop) {
        EXPECT_LT(runtime::numeric_rank(ref_J(q)), analysis.generic_rank)
            << s.at("condition").get<std::string>() << " at " << show(q);
      } else {
        expect_singular(q, s.at("condition").get<std::string>());
      }
      ++c.samples;
    }
    const std::string text = render_report(a, ReportFormat::Text);
    for (size_t p = text.find("q = ["); p != std::string::npos; p = text.find("q = [", p + 1)) {
      std::istringstream in(text.substr(p + 5, text.find(']', p) - p - 5));
      std::vector<double> q;
      for (double x; in >> x;) q.push_back(x);
      ASSERT_EQ(q.size(), static_cast<size_t>(robot.spec.dof()));
      // Printed with 6 decimals: inside the limits to that rounding.
      for (int j = 0; j < robot.spec.dof(); ++j)
        if (const auto& l = robot.spec.joints[j].limits) {
          EXPECT_GE(q[j], l->first - 5e-7) << "text sample " << show(q);
          EXPECT_LE(q[j], l->second + 5e-7) << "text sample " << show(q);
        }
    }
  }
  // Each condition of `conds` (factors of det J, or of a block or locked-joint determinant): the
  // mark agrees with the limits, and a set marked outside has no point inside them.
  void check_conditions(const std::vector<SingularCondition>& conds, Checked& c) const {
    NumericEvaluator ev(*analysis.ring);
    std::mt19937_64 rng(404);
    for (const auto& cond : conds) {
      const std::string what = solution_statement(*analysis.ring, cond.solution).text;
      const auto js = analysis.ring->joints_in(cond.factor.expr);
      bool limited = false;
      for (int j : js) limited |= robot.spec.joints[j].limits.has_value();
      if (!limited || js.empty()) {
        EXPECT_EQ(cond.limits, LimitsCheck::NotLimited) << what;
        continue;
      }
      if (cond.solution.kind == SolutionSet::Kind::JointValues) {
        const int j = cond.solution.joint;
        const bool revolute = robot.spec.joints[j].type == JointType::Revolute;
        bool meets = false;
        for (double v : cond.solution.values)
          meets |= some_turn_inside(v, *robot.spec.joints[j].limits, revolute);
        EXPECT_EQ(cond.limits, meets ? LimitsCheck::Inside : LimitsCheck::Outside) << what;
        if (!meets) {
          // Numerically: along the joint's whole range of limits the factor keeps one sign, far
          // from zero (it depends on that joint only).
          const auto f = ev.compile(cond.factor.expr);
          const auto [lo, hi] = *robot.spec.joints[j].limits;
          std::vector<double> q = robot.random_q(rng);
          double scale = 0, least = 1e300;
          int sign_changes = 0;
          double prev = 0;
          for (int k = 0; k <= 4000; ++k) {
            q[j] = revolute ? -M_PI + 2 * M_PI * k / 4000 : lo - 1 + (hi - lo + 2) * k / 4000;
            scale = std::max(scale, std::fabs(NumericEvaluator::eval(f, ev.slots(q))));
          }
          for (int k = 0; k <= 4000; ++k) {
            q[j] = lo + (hi - lo) * k / 4000;
            const double x = NumericEvaluator::eval(f, ev.slots(q));
            least = std::min(least, std::fabs(x));
            if (k > 0 && (x < 0) != (prev < 0)) ++sign_changes;
            prev = x;
          }
          EXPECT_EQ(sign_changes, 0) << what;
          EXPECT_GT(least, 1e-9 * scale) << what;
          ++c.outside;
        }
      } else if (cond.solution.kind == SolutionSet::Kind::Implicit) {
        EXPECT_NE(cond.limits, LimitsCheck::Outside) << "an implicit set is never proven outside";
        c.no_sample += cond.limits == LimitsCheck::NoSampleInside;
        c.implicit_inside += cond.limits == LimitsCheck::Inside;
        if (cond.limits == LimitsCheck::NoSampleInside) {
          // Not claimed outside; but where the search found nothing inside the limits, a dense
          // scan of the box finds no sign change nor near-zero of the factor either.
          const auto f = ev.compile(cond.factor.expr);
          std::uniform_real_distribution<double> u(0, 1);
          auto point = [&](bool box) {
            std::vector<double> q = robot.random_q(rng);
            for (int j : js) {
              const auto& l = robot.spec.joints[j].limits;
              const bool rev = robot.spec.joints[j].type == JointType::Revolute;
              const double lo = box && l ? l->first : rev ? -M_PI : -2.0;
              const double hi = box && l ? l->second : rev ? M_PI : 2.0;
              q[j] = lo + (hi - lo) * u(rng);
            }
            return NumericEvaluator::eval(f, ev.slots(q));
          };
          double scale = 0;
          for (int k = 0; k < 1000; ++k) scale = std::max(scale, std::fabs(point(false)));
          const double first = point(true);
          bool sign_change = false;
          double least = std::fabs(first);
          for (int k = 0; k < 100000; ++k) {
            const double x = point(true);
            sign_change |= (x < 0) != (first < 0);
            least = std::min(least, std::fabs(x));
          }
          EXPECT_FALSE(sign_change) << what << ": a point inside the limits was missed";
          EXPECT_GT(least, 1e-6 * scale) << what;
        }
      }
      if (cond.limits == LimitsCheck::Inside) {
        ASSERT_FALSE(cond.sample.empty()) << what;
        EXPECT_TRUE(inside_limits(robot.spec, cond.sample)) << what << " at " << show(cond.sample);
        ++c.inside;
      }
    }
  }

  NumericRobot robot;
  Analysis analysis;
};

// The SCARA of robots/ (q3 prismatic, limits [0, 0.2]) with elbow limits that leave out the
// stretched and folded elbow (q2 in {0, pi}), and with limits that keep q2 = 0.
std::string scara_variant(const std::string& q2_limits) {
  return "name: scara_limits\nconvention: standard\n"
         "parameters: {L1: 0.325, L2: 0.275, d4: 0.1}\n"
         "joints:\n"
         "  - {type: revolute, a: L1, alpha: 0, d: 0, theta: 0}\n"
         "  - {type: revolute, a: L2, alpha: 180deg, d: 0, theta: 0, limits: " +
         q2_limits +
         "}\n"
         "  - {type: prismatic, a: 0, alpha: 0, d: 0, theta: 0, limits: [0, 0.2]}\n"
         "  - {type: revolute, a: 0, alpha: 0, d: d4, theta: 0}\n"
         "task_rows: [vx, vy, vz, wz]\n";
}

TEST(JointLimits, ScaraElbowOutsideItsLimitsIsMarkedAndItsSampleIsNotPrinted) {
  LimitsCheckFixture f(scara_variant("[0.2, 3.0]"));
  Checked c;
  f.check_conditions(f.analysis.conditions, c);
  f.check_printed_samples(c);
  EXPECT_EQ(c.outside, 1);  // sin(q2): q2 in {0, pi}, 3.14159 > 3.0
  Analysis& a = f.analysis;
  const std::string text = render_report(a, ReportFormat::Text);
  EXPECT_NE(text.find("q2 in {0, pi} (outside the joint limits)"), std::string::npos) << text;
  EXPECT_NE(text.find("none: outside the joint limits"), std::string::npos) << text;
  const nlohmann::json js = nlohmann::json::parse(render_report(a, ReportFormat::Json));
  int marked = 0;
  for (const auto& fac : js.at("determinant").at("factors"))
    if (fac.contains("within_limits")) {
      EXPECT_EQ(fac.at("solution").at("joint").get<std::string>(), "q2");
      EXPECT_FALSE(fac.at("within_limits").get<bool>());
      EXPECT_EQ(fac.at("limits_note").get<std::string>(), "outside the joint limits");
      ++marked;
    }
  EXPECT_EQ(marked, 1);
  for (const auto& s : js.at("samples")) EXPECT_NE(s.at("condition").get<std::string>(), "sin(q2)");
}

TEST(JointLimits, ScaraSamplesLieInsideTheLimitsWhereTheSetMeetsThem) {
  LimitsCheckFixture f(scara_variant("[-170deg, 170deg]"));
  Checked c;
  f.check_conditions(f.analysis.conditions, c);
  f.check_printed_samples(c);
  EXPECT_EQ(c.outside, 0);
  EXPECT_EQ(c.inside, 1);   // q2 = 0 is inside +-170deg (pi is not, nor -pi)
  EXPECT_EQ(c.samples, 1);  // the SCARA's one joint factor, sin(q2)
  for (const auto& cond : f.analysis.conditions)
    if (!cond.sample.empty()) {
      EXPECT_EQ(cond.sample[1], 0.0);
      EXPECT_GE(cond.sample[2], 0.0);  // the issue: q3 = 0.316 with limits [0, 0.2]
      EXPECT_LE(cond.sample[2], 0.2);
    }
  Analysis& a = f.analysis;
  const nlohmann::json js = nlohmann::json::parse(render_report(a, ReportFormat::Json));
  for (const auto& fac : js.at("determinant").at("factors"))
    if (fac.contains("within_limits")) {
      EXPECT_TRUE(fac.at("within_limits").get<bool>());
    }
}

TEST(JointLimits, RobotsSamplesInsideTheirLimits) {
  for (const std::string name : {"scara", "stanford", "iiwa7", "seed_rrrrrp"}) {
    SCOPED_TRACE(name);
    LimitsCheckFixture f(numeric_robot(name).spec.source_text);
    Checked c, det;
    f.check_conditions(f.analysis.conditions, det);
    if (f.analysis.blocks) {
      f.check_conditions(f.analysis.blocks->J11_conditions, c);
      f.check_conditions(f.analysis.blocks->J22_conditions, c);
    }
    if (f.analysis.rank_drop)
      for (const auto& lj : f.analysis.rank_drop->locked) f.check_conditions(lj.conditions, c);
    f.check_printed_samples(c);
    // Stanford: q3 = 0 (zero extension) with limits [0.1, 1.0].
    EXPECT_EQ(det.outside, name == "stanford" ? 1 : 0);
  }
}

// The spec text with joint k's limits (0-based) replaced by `lim`.
std::string with_limits(std::string spec, int k, const std::string& lim) {
  size_t p = 0;
  for (int i = 0; i <= k; ++i) p = spec.find("  - {type: ", p + 1);
  const size_t end = spec.find('}', p);
  std::string line = spec.substr(p, end - p);
  if (const size_t l = line.find(", limits: "); l != std::string::npos) line.erase(l);
  return spec.replace(p, end - p, line + ", limits: " + lim);
}

// The iiwa7 (7 joints: the rank-drop search, with joint-value conjunctions such as q2 in {0, pi}
// and q6 in {0, pi}) with limits that leave out q6 in {0, pi} and q3 = -pi/2: conjunctions with
// q6 in {0, pi} are marked outside, the others sampled inside the limits.
TEST(JointLimits, RankDropJointValueSearchSamplesInsideLimitsAndMarksTheRest) {
  std::string spec = numeric_robot("iiwa7").spec.source_text;
  spec = with_limits(spec, 2, "[0.2, 3.0]");  // q3: pi/2 inside, -pi/2 outside
  spec = with_limits(spec, 5, "[0.2, 3.0]");  // q6: 0 and pi outside
  LimitsCheckFixture f(spec);
  ASSERT_TRUE(f.analysis.rank_drop.has_value());
  Checked c;
  f.check_printed_samples(c);
  int outside = 0, inside = 0;
  for (const auto& d : f.analysis.rank_drop->drops) {
    if (d.source != "joint-value search") continue;
    bool limited = false, meets = true;
    for (size_t i = 0; i < d.values.size(); ++i) {
      const int j = d.values[i].joint;
      const auto& l = f.robot.spec.joints[j].limits;
      if (!l) continue;
      limited = true;
      bool any = false;
      for (auto k : d.value_sets[i]) {
        const double v = k == JointValue::Kind::Pi            ? M_PI
                         : k == JointValue::Kind::HalfPi      ? M_PI / 2
                         : k == JointValue::Kind::MinusHalfPi ? -M_PI / 2
                                                              : 0.0;
        any |= some_turn_inside(v, *l, f.robot.spec.joints[j].type == JointType::Revolute);
      }
      meets &= any;
    }
    const LimitsCheck want = !limited ? LimitsCheck::NotLimited
                             : meets  ? LimitsCheck::Inside
                                      : LimitsCheck::Outside;
    EXPECT_EQ(d.limits, want) << drop_conditions(*f.analysis.ring, d).front().text;
    outside += d.limits == LimitsCheck::Outside;
    if (d.limits != LimitsCheck::Outside) {
      ++inside;
      EXPECT_TRUE(inside_limits(f.robot.spec, d.sample)) << show(d.sample);
      EXPECT_LT(runtime::numeric_rank(f.ref_J(d.sample)), f.analysis.generic_rank);
    }
  }
  EXPECT_GT(outside, 0);
  EXPECT_GT(inside, 0);
  Analysis& a = f.analysis;
  EXPECT_NE(render_report(a, ReportFormat::Text).find("(outside the joint limits)"),
            std::string::npos);
}

TEST(JointLimits, WithoutLimitsNothingIsMarked) {
  for (const std::string name : {"puma560", "planar3r"}) {
    LimitsCheckFixture f(numeric_robot(name).spec.source_text);
    Analysis& a = f.analysis;
    for (const auto& c : a.conditions) EXPECT_EQ(c.limits, LimitsCheck::NotLimited);
    EXPECT_EQ(render_report(a, ReportFormat::Json).find("within_limits"), std::string::npos);
    EXPECT_EQ(render_report(a, ReportFormat::Text).find("joint limits)"), std::string::npos);
  }
}

TEST(JointLimits, ValueWithinLimitsTakesAnyTurn) {
  const JointBox box = {std::make_pair(-170 * M_PI / 180, 170 * M_PI / 180),
                        std::make_pair(0.2, 3.0), std::make_pair(3.0, 9.0), std::nullopt,
                        std::make_pair(0.0, 0.2)};
  const auto R = JointType::Revolute, P = JointType::Prismatic;
  EXPECT_FALSE(value_within_limits(box, R, 0, M_PI));  // 180deg, and -180deg, outside +-170deg
  EXPECT_EQ(*value_within_limits(box, R, 0, 2 * M_PI), 0.0);
  EXPECT_FALSE(value_within_limits(box, R, 1, M_PI));  // 3.14159 > 3.0
  EXPECT_FALSE(value_within_limits(box, R, 1, 0.0));
  EXPECT_NEAR(*value_within_limits(box, R, 1, M_PI / 2 - 2 * M_PI), M_PI / 2, 1e-15);
  EXPECT_FALSE(value_within_limits(box, R, 1, -M_PI / 2));           // 3 pi / 2 > 3.0 too
  EXPECT_NEAR(*value_within_limits(box, R, 2, -M_PI), M_PI, 1e-15);  // -pi + 2pi
  EXPECT_NEAR(*value_within_limits(box, R, 2, 0.0), 2 * M_PI, 1e-15);
  EXPECT_EQ(*value_within_limits(box, R, 3, 7.0), 7.0);          // no limits: as given
  EXPECT_EQ(*value_within_limits(box, P, 4, 0.0), 0.0);          // on the limit
  EXPECT_EQ(*value_within_limits(box, P, 4, -1e-13), 0.0);       // rounding: moved onto it
  EXPECT_FALSE(value_within_limits(box, P, 4, 0.2 + 2 * M_PI));  // no turns for prismatic
}

// Random arms with limits on most joints: every claim of the property. Each arm is analysed in a
// fresh process (a death test that must exit 0, re-running this binary): the time GiNaC's factor
// takes depends on the symbols a process made before, and after a few dozen arms in one process
// a 1 s factorisation can take minutes.
class RandomLimitedArm : public ::testing::TestWithParam<int> {};

void check_random_limited_arm(int seed) {
  const std::string text = random_limited_arm_spec(static_cast<uint64_t>(seed));
  SCOPED_TRACE("the arm:\n" + text);
  // The rank-drop search is left out, as for the random arms of symbolic_core_test: its run time
  // in GiNaC's factor varies with the memory layout. The iiwa7 test above covers it.
  LimitsCheckFixture f(text, false);
  if (!f.analysis.square || f.analysis.identically_singular) return;  // no det J
  Checked c;
  f.check_conditions(f.analysis.conditions, c);
  if (f.analysis.blocks) {
    f.check_conditions(f.analysis.blocks->J11_conditions, c);
    f.check_conditions(f.analysis.blocks->J22_conditions, c);
  }
  f.check_printed_samples(c);
}

TEST_P(RandomLimitedArm, SamplesInsideLimitsAndMarksProven) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        check_random_limited_arm(GetParam());
        std::exit(::testing::Test::HasFailure() ? 1 : 0);
      },
      ::testing::ExitedWithCode(0), "");
}

// About a third of the arms have a det J to factor (the others are singular everywhere or not
// square): 37 arms checked. Seed 100 is left out: factoring its det J takes 15 s.
INSTANTIATE_TEST_SUITE_P(Seeds, RandomLimitedArm, ::testing::Range(1, 100));

}  // namespace
}  // namespace kinegen::test
