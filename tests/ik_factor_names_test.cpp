// The committed generated headers name det J's factors (singular_factor_name) exactly as
// `kinegen analyze` prints them: the IK and monitor tests report singularities by those names.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <regex>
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

// The "text" of each factor of det J, in order: the first "factors" array (later sections of the
// report, such as block determinants, have factor lists of their own).
std::vector<std::string> factor_texts(const std::string& json) {
  std::vector<std::string> texts;
  const std::size_t key = json.find("\"factors\"");
  const std::size_t open = key == std::string::npos ? key : json.find('[', key);
  if (open == std::string::npos) return texts;
  std::size_t close = open;
  bool in_string = false;
  for (int depth = 0; close < json.size(); ++close) {
    const char c = json[close];
    if (in_string) {
      if (c == '\\') {
        ++close;  // an escaped character, perhaps a quote
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']' && --depth == 0) {
      break;
    }
  }
  const std::string array = json.substr(open, close - open);
  const std::regex text(R"re("text": "([^"]*)")re");
  for (auto it = std::sregex_iterator(array.begin(), array.end(), text);
       it != std::sregex_iterator(); ++it) {
    texts.push_back((*it)[1]);
  }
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
