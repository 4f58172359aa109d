// Test support: a spec whose analysis runs for a long time (for limits, kills and signals).
#pragma once

#include <string>

namespace kinegen::test {

// A 9R arm, fully symbolic, with twists that are not multiples of 90 degrees: its rank-drop
// search (84 maximal minors, each far larger than anything in robots/) runs for minutes, until a
// limit (--max-seconds, --max-terms) stops it with status 3. (The 6R arm of this kind used
// before is analysed in under two seconds since the core moved to FLINT.)
inline std::string slow_symbolic_6r_spec(const std::string& name) {
  return "name: " + name +
         "\nparameters:\n"
         "  a1: 0.11\n  a2: 0.43\n  a3: 0.07\n  a4: 0.05\n  a5: 0.03\n  a6: 0.02\n"
         "  d1: 0.35\n  d2: 0.13\n  d3: 0.09\n  d4: 0.41\n  d5: 0.06\n  d6: 0.08\n  tw: 0.3\n"
         "  a7: 0.04\n  d7: 0.05\n  a8: 0.06\n  d8: 0.07\n  a9: 0.03\n  d9: 0.02\n"
         "joints:\n"
         "  - {type: revolute, a: a1, alpha: tw, d: d1, theta: 0}\n"
         "  - {type: revolute, a: a2, alpha: -tw, d: d2, theta: 0}\n"
         "  - {type: revolute, a: a3, alpha: tw, d: d3, theta: 0}\n"
         "  - {type: revolute, a: a4, alpha: -tw, d: d4, theta: 0}\n"
         "  - {type: revolute, a: a5, alpha: tw, d: d5, theta: 0}\n"
         "  - {type: revolute, a: a6, alpha: -tw, d: d6, theta: 0}\n"
         "  - {type: revolute, a: a7, alpha: tw, d: d7, theta: 0}\n"
         "  - {type: revolute, a: a8, alpha: -tw, d: d8, theta: 0}\n"
         "  - {type: revolute, a: a9, alpha: tw, d: d9, theta: 0}\n";
}

}  // namespace kinegen::test
