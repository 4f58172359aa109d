// URDF input through the real binary (issue 13): bad files each with their exact first line of
// stderr, exit 2 and nothing written; snapping decisions visible in the factored determinant.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

namespace kinegen {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::run_kinegen;
using test::shell_quote;

fs::path work_dir() {
  const fs::path d = fs::temp_directory_path() / ("kinegen_urdf_cli_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

// The files of this run go when it ends.
struct RemoveWorkDir {
  ~RemoveWorkDir() { fs::remove_all(work_dir()); }
} remove_work_dir;

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = work_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

const char* kJoint =
    "  <joint name=\"j1\" type=\"revolute\">\n    <parent link=\"a\"/>\n    <child link=\"b\"/>\n"
    "    <axis xyz=\"0 0 1\"/>\n  </joint>\n";

std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"bad\">\n  <link name=\"a\"/>\n  <link "
         "name=\"b\"/>\n" +
         body + "</robot>\n";
}

struct Bad {
  std::string name, text, args, expected;  // expected: after "FILE" (the path is prepended)
};

std::vector<Bad> bad_urdfs() {
  const std::string j1 = kJoint;
  auto joint = [](const std::string& type, const std::string& extra,
                  const std::string& parent = "a", const std::string& child = "b",
                  const std::string& name = "j1") {
    return "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
           "\"/>\n    <child link=\"" + child + "\"/>\n" + extra + "  </joint>\n";
  };
  return {
      {"malformed", robot(j1).substr(0, 60), "", ":2: malformed XML: XML_ERROR_PARSING"},
      {"no_robot", "<?xml version=\"1.0\"?>\n<robut name=\"x\"/>\n", "",
       ":2: the root element must be <robot>; found <robut>"},
      {"unknown_tip", robot(j1), "--tip c",
       ":2: --tip link 'c' is not a link of robot 'bad' (links: a, b)"},
      {"base_is_tip", robot(j1), "--base b --tip b",
       ":4: base and tip are the same link 'b'; the chain needs at least one joint"},
      {"climb_actuated", robot(j1), "--base b --tip a",
       ":5: the chain from 'b' to 'a' would climb through revolute joint 'j1' (from its child to "
       "its parent); only fixed joints can be climbed: choose a base above it"},
      {"two_parents", robot("  <link name=\"c\"/>\n" + j1 + joint("fixed", "", "c", "b", "j2")), "",
       ":11: link 'b' has two parent joints ('j1' and 'j2'); a URDF is a tree"},
      {"cycle", robot(j1 + joint("fixed", "", "b", "a", "j2")), "",
       ":10: the joints above link 'a' form a cycle; a URDF is a tree"},
      {"duplicate_link", robot("  <link name=\"a\"/>\n" + j1), "", ":5: a second <link> named 'a'"},
      {"duplicate_joint", robot(j1 + j1), "", ":10: a second <joint> named 'j1'"},
      {"floating", robot(joint("floating", "")), "",
       ":5: joint 'j1' is floating: a serial arm's chain may hold revolute, continuous, prismatic "
       "and fixed joints only"},
      {"planar", robot(joint("planar", "")), "",
       ":5: joint 'j1' is planar: a serial arm's chain may hold revolute, continuous, prismatic "
       "and fixed joints only"},
      {"mimic_missing", robot(joint("revolute", "    <mimic joint=\"nope\"/>\n")), "",
       ":8: joint 'j1' mimics joint 'nope', which does not exist"},
      {"zero_axis", robot(joint("revolute", "    <axis xyz=\"0 0 0\"/>\n")), "",
       ":8: joint 'j1' is revolute with a zero axis; an actuated joint needs a direction (e.g. '0 "
       "0 1')"},
      {"nan_axis", robot(joint("revolute", "    <axis xyz=\"nan 0 1\"/>\n")), "",
       ":8: joint 'j1' <axis> xyz must be 3 decimal numbers (e.g. '0 0.1 -1.5e-3', exponents up "
       "to 400); found 'nan 0 1'"},
      {"text_xyz", robot(joint("revolute", "    <origin xyz=\"0 a 0\"/>\n")), "",
       ":8: joint 'j1' <origin> xyz must be 3 decimal numbers (e.g. '0 0.1 -1.5e-3', exponents "
       "up to 400); found '0 a 0'"},
      // Found by the URDF fuzzer: 1e308 radians overflowed the reduction to a multiple of pi/12.
      {"huge_rpy", robot(joint("revolute", "    <origin rpy=\"0 1e308 0\"/>\n")), "",
       ":8: joint 'j1' <origin> rpy: '1e308' is too large; values are accepted up to 1e6 in "
       "magnitude (metres, radians)"},
      {"entity",
       "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY x \"1\">]>\n<robot name=\"r\"/>\n", "",
       ":2: DOCTYPE declarations are refused (no entities are expanded); a URDF needs none"},
      {"deep",
       "<robot name=\"r\">\n" +
           std::string(100, ' ').replace(0, 100,
                                         [] {
                                           std::string s;
                                           for (int i = 0; i < 70; ++i) s += "<a>";
                                           return s;
                                         }()) +
           "\n</robot>\n",
       "", ":2: elements nested more than 64 deep; a URDF robot needs a few levels"},
  };
}

TEST(UrdfBadFiles, EachIsRefusedWithItsMessageAndNothingIsWritten) {
  for (const Bad& b : bad_urdfs()) {
    SCOPED_TRACE(b.name);
    const std::string path = write(b.name + ".urdf", b.text);
    const fs::path out = work_dir() / ("out_" + b.name);
    const CliResult r = run_kinegen("generate " + shell_quote(path) + " " + b.args + " -o " +
                                    shell_quote(out.string()) + " --quiet");
    EXPECT_EQ(r.status, 2);
    const std::string expected = path + b.expected;
    EXPECT_EQ(first_line(r.err), expected);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(UrdfCli, PlotAndGenerateTakeAUrdf) {
  const std::string ur5 = std::string(KINEGEN_SOURCE_DIR) + "/../shared/urdf/ur5.urdf";
  const fs::path svg = work_dir() / "ur5.svg";
  CliResult r = run_kinegen("plot " + shell_quote(ur5) +
                            " --tip tool0 --x shoulder_lift_joint --y elbow_joint --fix "
                            "wrist_2_joint=30deg -o " +
                            shell_quote(svg.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(svg));
  const fs::path out = work_dir() / "gen";
  fs::remove_all(out);
  r = run_kinegen("generate " + shell_quote(ur5) + " --base base_link --tip tool0 --name arm " +
                  "--quiet -o " + shell_quote(out.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  const fs::path spec = out / "kinegen/robots/arm_spec.hpp";
  ASSERT_TRUE(fs::exists(out / "kinegen/robots/arm.hpp"));
  ASSERT_TRUE(fs::exists(spec));
  std::ifstream in(spec);
  std::string banner, again;
  std::getline(in, banner);
  std::getline(in, again);
  // The command that makes the same bytes again names the chain.
  EXPECT_EQ(again,
            "// Regenerate with: kinegen generate ur5.urdf --base base_link --tip tool0 --name arm "
            "-o <dir>");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("kinegen::runtime::ChainTable chain()"), std::string::npos);
  // A bad chain writes nothing.
  const fs::path bad = work_dir() / "gen_bad";
  r = run_kinegen("generate " + shell_quote(ur5) + " --tip no_such_link --quiet -o " +
                  shell_quote(bad.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(bad));
  // A YAML spec takes no URDF options.
  r = run_kinegen("analyze robots/ur5.yaml --tip tool0 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--base, --tip, --name and --snap apply to URDF files (*.urdf) only"),
            std::string::npos);
}

TEST(UrdfBadFiles, XacroHugeAndManyLinks) {
  const std::string xacro = write("arm.urdf.xacro", robot(kJoint));
  CliResult r = run_kinegen("analyze " + shell_quote(xacro) + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(first_line(r.err), xacro + ": a xacro file, not a URDF: run xacro first (xacro " +
                                   xacro + " > robot.urdf) and give kinegen the result");
  std::string many = "<robot name=\"r\">\n";
  for (int i = 0; i < 10000; ++i) many += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  const std::string links = write("many.urdf", many + "</robot>\n");
  r = run_kinegen("analyze " + shell_quote(links) + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(first_line(r.err),
            links + ":10001: 10000 links or more; a URDF is accepted with fewer than 10000");
  const std::string huge = (work_dir() / "huge.urdf").string();
  {
    std::ofstream f(huge, std::ios::binary);
    f << "<robot name=\"r\">\n";
    const std::string comment = "<!--" + std::string(1 << 20, 'x') + "-->\n";
    for (int i = 0; i < 50; ++i) f << comment;
    f << "</robot>\n";
  }
  r = run_kinegen("analyze " + shell_quote(huge) + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(first_line(r.err).substr(0, huge.size() + 14), huge + ": the file is ");
  fs::remove(huge);
}

// The PUMA 560's DH table (robots/puma560.yaml, lengths as numbers) as a URDF: joint i+1's
// origin is row i's Tz(d) Tx(a) Rx(alpha), every axis z; alpha = +-90deg written `right`.
std::string puma_urdf(const std::string& right, const std::string& name) {
  const char* a[] = {"0", "0.4318", "0.0203", "0", "0", "0"};
  const char* d[] = {"0", "0", "0.15005", "0.4318", "0", "0"};
  const int alpha[] = {1, 0, -1, 1, -1, 0};
  std::string u = "<robot name=\"puma\">\n  <link name=\"l0\"/>\n";
  for (int i = 0; i < 6; ++i) {
    std::string origin;
    if (i > 0) {
      const int k = alpha[i - 1];
      origin = "    <origin xyz=\"" + std::string(a[i - 1]) + " 0 " + d[i - 1] + "\" rpy=\"" +
               (k == 0 ? "0" : (k < 0 ? "-" : "") + right) + " 0 0\"/>\n";
    }
    u += "  <link name=\"l" + std::to_string(i + 1) + "\"/>\n  <joint name=\"j" +
         std::to_string(i + 1) + "\" type=\"continuous\">\n    <parent link=\"l" +
         std::to_string(i) + "\"/>\n    <child link=\"l" + std::to_string(i + 1) + "\"/>\n" +
         origin + "    <axis xyz=\"0 0 1\"/>\n  </joint>\n";
  }
  return write(name, u + "</robot>\n");
}

nlohmann::json analysis_of(const std::string& path, const std::string& options) {
  const CliResult r =
      run_kinegen("analyze " + shell_quote(path) + " --format json --quiet " + options);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::string factors(const nlohmann::json& j) {
  std::string s = std::to_string(j["determinant"]["sign"].get<int>());
  for (const auto& f : j["determinant"]["factors"])
    s += " | " + f["expr"].get<std::string>() + "^" + std::to_string(f["power"].get<int>());
  return s;
}

TEST(UrdfSnapping, SixteenDigitsGiveTheDeterminantOfExactRightAngles) {
  const std::string dh =
      write("puma_dh.yaml",
            "name: puma_dh\nconvention: standard\njoints:\n"
            "  - {name: j1, type: revolute, a: 0, alpha: pi/2, d: 0}\n"
            "  - {name: j2, type: revolute, a: 0.4318, alpha: 0, d: 0}\n"
            "  - {name: j3, type: revolute, a: 0.0203, alpha: -pi/2, d: 0.15005}\n"
            "  - {name: j4, type: revolute, a: 0, alpha: pi/2, d: 0.4318}\n"
            "  - {name: j5, type: revolute, a: 0, alpha: -pi/2, d: 0}\n"
            "  - {name: j6, type: revolute, a: 0, alpha: 0, d: 0}\n"
            "task_rows: [vx, vy, vz, wx, wy, wz]\n");
  const std::string exact = factors(analysis_of(dh, ""));
  const auto sixteen = analysis_of(puma_urdf("1.5707963267948966", "puma16.urdf"), "");
  EXPECT_EQ(factors(sixteen), exact);
  EXPECT_EQ(sixteen["snapped"].size(), 4u);
  EXPECT_EQ(sixteen["snapped"][0]["exact"], "pi/2");
  const std::string four = puma_urdf("1.5708", "puma4.urdf");
  const auto lax = analysis_of(four, "--snap 1e-5");
  EXPECT_EQ(factors(lax), exact);
  EXPECT_EQ(lax["snapped"][0]["written"], "1.5708");
  // Default settings: 1.5708 is 3.7e-6 from pi/2, read as written and named as a near miss.
  const auto strict = analysis_of(four, "");
  EXPECT_NE(factors(strict), exact);
  EXPECT_TRUE(strict["snapped"].empty());
  ASSERT_EQ(strict["snap_near_misses"].size(), 4u);
  EXPECT_EQ(strict["snap_near_misses"][0]["snap"], "1e-5");
}

}  // namespace
}  // namespace kinegen
