// The shortest decimal that reads back as the same double: exact round trips, stable bytes.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace kinegen {

inline std::string shortest_double(double x) {
  if (x == 0) return "0";  // never "-0"
  char buf[40];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace kinegen
