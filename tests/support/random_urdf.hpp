// A seeded random URDF for the URDF tests (urdf_import_test, urdf_convert_test): the text of a
// file and what it holds.
#pragma once

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace kinegen::test {

// A seeded random URDF: 3 to 8 actuated joints (revolute, continuous, prismatic), fixed joints
// between them, mimic joints, a side branch; origins with special angles written to 17 digits
// (they snap), odd ones with 4 to 17 digits, random and negative axes. Few odd constants per arm:
// each is a (cos, sin) pair of its own in the symbolic FK.
struct RandomUrdf {
  std::string text, tip;
  int dof = 0;
  bool has_mimic = false, has_odd_axis = false;
};

// mimic = false: no mimic joints (an arm a DH table can describe).
inline RandomUrdf random_urdf(unsigned seed, bool mimic = true) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto chance = [&](double p) { return uniform(0, 1) < p; };
  auto digits = [&] { return 4 + static_cast<int>(rng() % 14); };  // 4..17
  auto num = [&](double x, int d) {
    std::ostringstream os;
    os << std::setprecision(d) << x;
    return os.str();
  };
  // Angles other than right ones (odd, or multiples of 15 degrees) and axes off x, y, z make the
  // expanded FK dense (an axis off x, y, z is two constant (cos, sin) pairs, each in FK twice):
  // one per arm, and odd axes only on arms of up to 5 joints, keep each arm within a second.
  const int n = 3 + static_cast<int>(seed % 6);
  int odd_left = 1;
  auto angle = [&] {
    if (chance(0.5)) return std::string("0");
    if (odd_left > 0 && chance(0.15)) {
      --odd_left;
      return chance(0.5)
                 ? num(uniform(-3.1, 3.1), digits())
                 : num(static_cast<double>(static_cast<int>(rng() % 24) - 11) * M_PI / 12, 17);
    }
    return num(static_cast<double>(static_cast<int>(rng() % 4) - 1) * M_PI / 2, 17);
  };
  auto length = [&] { return chance(0.3) ? std::string("0") : num(uniform(-0.4, 0.4), digits()); };
  RandomUrdf out;
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n<robot name=\"random_" << seed << "\">\n";
  u << "  <link name=\"base\"/>\n";
  std::string parent = "base";
  int link = 0;
  std::vector<std::pair<std::string, bool>> coordinates;  // name, prismatic
  auto joint = [&](const std::string& type, const std::string& extra) {
    const std::string child = "l" + std::to_string(++link);
    const std::string name = "j" + std::to_string(link) + (type == "fixed" ? "_fixed" : "");
    u << "  <link name=\"" << child << "\"/>\n  <joint name=\"" << name << "\" type=\"" << type
      << "\">\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n"
      << "    <origin xyz=\"" << length() << " " << length() << " " << length() << "\" rpy=\""
      << angle() << " " << angle() << " " << angle() << "\"/>\n"
      << extra << "  </joint>\n";
    parent = child;
    return name;
  };
  auto axis = [&] {
    const int kind = static_cast<int>(rng() % 10);
    if (kind < 7 || odd_left == 0 || (kind == 9 && n > 5)) {  // +-x, +-y, +-z
      int v[3] = {0, 0, 0};
      v[rng() % 3] = chance(0.5) ? 1 : -1;
      return std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]);
    }
    --odd_left;
    if (kind < 8)  // a diagonal, written to 17 digits (snaps to sqrt(2)/2)
      return num(M_SQRT1_2, 17) + " 0 " + num(chance(0.5) ? M_SQRT1_2 : -M_SQRT1_2, 17);
    out.has_odd_axis = true;
    const int d = digits();
    return num(uniform(-1, 1), d) + " " + num(uniform(-1, 1), d) + " " + num(uniform(-1, 1), d);
  };
  for (int i = 0; i < n; ++i) {
    if (chance(0.3)) joint("fixed", "");
    const bool prismatic = chance(0.25);
    const std::string type = prismatic ? "prismatic" : chance(0.3) ? "continuous" : "revolute";
    const std::string limit = type == "continuous"
                                  ? ""
                                  : "    <limit lower=\"-2.5\" upper=\"2.5\" effort=\"1\" "
                                    "velocity=\"1\"/>\n";
    coordinates.push_back({joint(type, "    <axis xyz=\"" + axis() + "\"/>\n" + limit), prismatic});
    ++out.dof;
    if (mimic && chance(0.2)) {  // a mimic joint of an earlier coordinate, of its kind
      const auto& [master, slide] = coordinates[rng() % coordinates.size()];
      const std::string mult = slide ? (chance(0.5) ? "0.5" : "-2") : (chance(0.5) ? "1" : "-1");
      const std::string offset = slide ? "0.125" : num(M_PI / 2, 17);
      joint(slide ? "prismatic" : "revolute",
            "    <axis xyz=\"" + axis() +
                "\"/>\n    <limit lower=\"-9\" upper=\"9\" effort=\"1\" "
                "velocity=\"1\"/>\n    <mimic joint=\"" +
                master + "\" multiplier=\"" + mult + "\" offset=\"" + offset + "\"/>\n");
      out.has_mimic = true;
    }
  }
  joint("fixed", "");  // the tool flange
  out.tip = parent;
  u << "  <link name=\"side\"/>\n  <joint name=\"side_joint\" type=\"fixed\">\n    <parent "
       "link=\"base\"/>\n    <child link=\"side\"/>\n  </joint>\n</robot>\n";
  out.text = u.str();
  return out;
}

}  // namespace kinegen::test
