// The text report of an arm with long factors (issue 12 step 10): within 100 columns, each long
// factor written once under its name and referred to by it in the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "analysis/analysis.hpp"
#include "report/report.hpp"
#include "report/text_layout.hpp"
#include "spec/spec_parser.hpp"
#include "support/analyze_spec.hpp"
#include "symbolic/canonical.hpp"

namespace kinegen {
namespace {

// Every a_i and d_i nonzero, twists +-90 degrees: no two axes meet or are parallel.
const char* kOffset6R = R"(name: offset6r
convention: standard
parameters:
  a1: 0.15
  a2: 0.43
  a3: 0.05
  a4: 0.04
  a5: 0.03
  a6: 0.02
  d1: 0.35
  d2: 0.12
  d3: 0.08
  d4: 0.41
  d5: 0.06
  d6: 0.09
joints:
  - {type: revolute, a: a1, alpha: 90deg, d: d1, theta: 0}
  - {type: revolute, a: a2, alpha: -90deg, d: d2, theta: 0}
  - {type: revolute, a: a3, alpha: 90deg, d: d3, theta: 0}
  - {type: revolute, a: a4, alpha: -90deg, d: d4, theta: 0}
  - {type: revolute, a: a5, alpha: 90deg, d: d5, theta: 0}
  - {type: revolute, a: a6, alpha: -90deg, d: d6, theta: 0}
)";

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string without_spaces(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

TEST(TextLayout, WrappedExpressionKeepsEveryCharacter) {
  std::string e = "x = ";
  for (int i = 0; i < 60; ++i) e += (i ? (i % 3 ? " + " : " - ") : "") + std::string("a2*c2*s34");
  e += " + " + std::string(150, 'z') + "*y";  // a term longer than a line
  for (size_t width : {30, 60, 100}) {
    const auto ls = report_detail::wrap_expression(e, width, 4);
    ASSERT_GT(ls.size(), 1u);
    std::string joined;
    for (const auto& l : ls) {
      EXPECT_LE(l.size(), width) << l;
      joined += l;
    }
    EXPECT_EQ(without_spaces(joined), without_spaces(e));
    // Breaks fall before a sum's sign where one fits: such lines start with it.
    EXPECT_TRUE(ls[1].compare(4, 2, "+ ") == 0 || ls[1].compare(4, 2, "- ") == 0) << ls[1];
  }
}

// One test: the analysis of this arm takes a while, and each test runs in a process of its own.
TEST(OffsetArmReport, FitsInOneHundredColumnsWithLongFactorsNamedOnce) {
#ifdef KINEGEN_SANITIZED
  // The report's layout, which the unsanitized stage checks; the analysis it needs takes about
  // 110 s under the sanitizers (14 s without), and the ExactAngles arms run that code there.
  GTEST_SKIP() << "report layout: checked in the unsanitized build";
#endif
  AnalysisOptions o;
  o.quiet = true;
  const Analysis a = analyze(parse_robot_spec_text(kOffset6R, "offset6r.yaml"), o);
  for (const auto& l : lines_of(render_report(a, ReportFormat::Text, {true, true})))
    EXPECT_LE(l.size(), 100u) << l;
  ASSERT_TRUE(a.square && !a.identically_singular);
  const auto ls = lines_of(render_report(a, ReportFormat::Text));
  const std::string md = render_report(a, ReportFormat::Markdown);
  int named = 0;
  for (size_t i = 0; i < a.conditions.size(); ++i) {
    const auto& c = a.conditions[i];
    const std::string poly = print_polynomial(*a.ring, c.display, Notation::Text);
    if (print_factor(*a.ring, c.display, c.factor.power, Notation::Text).size() <= 40) continue;
    ++named;
    const std::string name = "F" + std::to_string(i + 1);
    // The definition: once, and its continuation lines are the factor (wrapped).
    int defs = 0;
    for (size_t k = 0; k < ls.size(); ++k) {
      if (ls[k].rfind("  " + name + " = ", 0) != 0) continue;
      ++defs;
      std::string def = ls[k].substr(name.size() + 5);
      for (size_t m = k + 1;
           m < ls.size() && ls[m].rfind(std::string(name.size() + 5, ' '), 0) == 0; ++m)
        def += ls[m];
      EXPECT_EQ(without_spaces(def), without_spaces(poly)) << name;
    }
    EXPECT_EQ(defs, 1) << name;
    // The table's row for the factor names it (Markdown's too).
    const std::regex row("^  " + std::to_string(i + 1) + " +" + name + "(\\^[0-9]+)? .*");
    EXPECT_TRUE(std::any_of(ls.begin(), ls.end(), [&](const std::string& l) {
      return std::regex_match(l, row);
    })) << name;
    EXPECT_NE(md.find("| " + name), std::string::npos) << name;
  }
  EXPECT_GT(named, 0) << "the arm has no long factor: the test checks nothing";
}

}  // namespace
}  // namespace kinegen
