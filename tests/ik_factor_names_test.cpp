// The committed generated headers name det J's factors (singular_factor_name) exactly as
// `kinegen analyze` prints them: the IK and monitor tests report singularities by those names.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "ik_robots.hpp"

namespace {

using namespace kinegen::test::ik;

std::string analyze_json(std::string_view robot) {
  const std::string command = std::string(KINEGEN_EXE) + " analyze --format json " +
                              KINEGEN_ROBOTS_DIR + "/" + std::string(robot) + ".yaml 2>/dev/null";
  // Only the JSON on stdout is read; the progress lines on stderr are dropped.
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0;) {
    out.append(buf.data(), n);
  }
  return out;
}

// The "text" of each factor of det J, in order (determinant.factors; the blocks of the report
// have factor lists of their own).
std::vector<std::string> factor_texts(const std::string& json) {
  std::vector<std::string> texts;
  const nlohmann::json report = nlohmann::json::parse(json);  // outlives the loop over its parts
  for (const auto& f : report.at("determinant").at("factors"))
    texts.push_back(f.at("text").get<std::string>());
  return texts;
}

template <class R>
void expect_names_match() {
  const std::vector<std::string> texts = factor_texts(analyze_json(R::name));
  ASSERT_EQ(texts.size(), static_cast<std::size_t>(R::num_singular_factors)) << R::name;
  for (int i = 0; i < R::num_singular_factors; ++i) {
    EXPECT_EQ(texts[static_cast<std::size_t>(i)], R::singular_factor_name(i)) << R::name;
  }
}

TEST(IkFactorNames, MatchTheAnalyzer) {
  expect_names_match<Planar3r>();
  expect_names_match<Puma560>();
  expect_names_match<Rx90>();
  expect_names_match<Scara>();
  expect_names_match<Stanford>();
  expect_names_match<Ur5>();
}

}  // namespace
