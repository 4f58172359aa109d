// The generated API table (api/generated_api.hpp) against the generated headers themselves: every
// name a committed header declares, and every argument name of its functions, is reserved, so a
// spec cannot use it; every function of the table is emitted where it should be.
#include "api/generated_api.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "spec/spec_error.hpp"
#include "spec/spec_parser.hpp"

namespace kinegen {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> generated_headers() {
  std::vector<fs::path> out;
  for (const auto& e :
       fs::directory_iterator(fs::path(KINEGEN_SOURCE_DIR) / "generated/kinegen/robots"))
    if (e.path().extension() == ".hpp") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Names declared at the start of a line (namespace scope in the generated headers) and the
// argument names of the functions declared there.
std::set<std::string> declared_names(const std::string& text) {
  static const std::regex decl(
      R"(^(?:inline constexpr (?:const )?[\w:]+\*? |void |S |int |struct |using [\w:]+::)(\w+))");
  static const std::regex args(R"(^(?:void|S|int|inline constexpr const char\*) \w+\(([^)]*)\))");
  std::set<std::string> names;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, decl)) names.insert(m[1]);
    if (std::regex_search(line, m, args))
      for (const std::string& a : api::argument_names("f(" + m[1].str() + ")")) names.insert(a);
  }
  return names;
}

TEST(GeneratedApi, EveryNameTheHeadersDeclareIsReserved) {
  const auto headers = generated_headers();
  ASSERT_GE(headers.size(), 18u);
  int checked = 0;
  for (const auto& h : headers) {
    for (const std::string& n : declared_names(read(h))) {
      EXPECT_FALSE(api::clash_reason(n).empty()) << h.filename() << " declares '" << n << "'";
      ++checked;
    }
  }
  EXPECT_GT(checked, 250);  // the scan found the declarations
}

TEST(GeneratedApi, EachFunctionIsEmittedWhereItApplies) {
  for (const auto& h : generated_headers()) {
    if (h.filename().string().ends_with("_spec.hpp")) continue;
    const std::string text = read(h);
    const bool square =
        text.find("inline constexpr int num_singular_factors = ") != std::string::npos;
    for (const api::Function& f : api::functions()) {
      const bool ik = text.find("inline constexpr int max_ik_solutions = ") != std::string::npos;
      const bool free = text.find("inline constexpr int ik_free_joints[] = ") != std::string::npos;
      const bool expected = f.when == api::When::Always ||
                            (f.when == api::When::SquareTask && square) ||
                            (f.when == api::When::ClosedFormIk && ik && !free) ||
                            (f.when == api::When::FreeJointIk && free);
      EXPECT_EQ(text.find("\n" + std::string(f.signature) + " {\n") != std::string::npos, expected)
          << h.filename() << ": " << f.signature;
    }
  }
}

TEST(GeneratedApi, ArgumentNamesComeFromTheSignature) {
  EXPECT_EQ(api::argument_names("void twist(const S* q, const S* qd, const Params& p, S* v)"),
            (std::vector<std::string>{"q", "qd", "p", "v"}));
  EXPECT_EQ(api::argument_names("S det_jacobian(const S* q, const Params& p)"),
            (std::vector<std::string>{"q", "p"}));
  EXPECT_TRUE(api::argument_names("int f()").empty());
}

// Through the parser: a parameter may not take a function's name or one of its argument names
// (the hand-kept list this replaced missed twist, qd and v).
TEST(GeneratedApi, SpecsMayNotUseGeneratedNames) {
  std::set<std::string> names;
  for (const api::Function& f : api::functions()) {
    names.insert(std::string(f.name));
    for (const auto& a : api::argument_names(f.signature)) names.insert(a);
  }
  for (const auto& n : api::other_names()) names.insert(std::string(n.name));
  names.insert("kr2");
  for (const std::string& n : names) {
    const std::string spec = "name: arm\nparameters:\n  " + n +
                             ": 0.5\njoints:\n  - {type: revolute, a: " + n +
                             ", alpha: 0, d: 0, theta: 0}\n";
    std::string error;
    try {
      parse_robot_spec_text(spec, "clash.yaml");
    } catch (const SpecError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find("clash.yaml:3:3: parameter name '" + n + "'"), std::string::npos)
        << n << ": " << error;
  }
  EXPECT_EQ(api::clash_reason("a2"), "");
  EXPECT_EQ(api::clash_reason("tool_length"), "");
}

}  // namespace
}  // namespace kinegen
