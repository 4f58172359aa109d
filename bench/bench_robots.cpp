// The benchmarks' configurations: generated once per robot with the project's default flags.
#include "bench_robots.hpp"

#include <cmath>
#include <kinegen/runtime/sampling.hpp>
#include <map>
#include <random>
#include <utility>

namespace kinegen::bench {

namespace rt = kinegen::runtime;

const std::vector<double>& configurations(const char* robot, const rt::DhTable& table,
                                          const bool* has_limits, const double (*limits)[2]) {
  static std::map<std::string, std::vector<double>> cache;
  auto it = cache.find(robot);
  if (it != cache.end()) return it->second;
  rt::JointLimits lim;
  for (int i = 0; i < table.dof; ++i) {
    const bool prismatic = table.rows[i].type == rt::JointType::Prismatic;
    lim.emplace_back(has_limits[i] ? std::make_pair(limits[i][0], limits[i][1])
                     : prismatic   ? std::make_pair(0.05, 0.5)
                                   : std::make_pair(-M_PI, M_PI));
  }
  std::mt19937_64 rng(20240917);
  std::vector<double> all;
  all.reserve(static_cast<size_t>(kConfigs * table.dof));
  for (int k = 0; k < kConfigs; ++k) {
    const std::vector<double> q = rt::random_configuration(table, rng, lim);
    all.insert(all.end(), q.begin(), q.end());
  }
  return cache.emplace(robot, std::move(all)).first->second;
}

}  // namespace kinegen::bench
