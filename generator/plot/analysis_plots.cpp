#include "plot/analysis_plots.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <set>

#include "plot/plot.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

namespace {

std::string file_part(const std::string& s) {
  std::string o;
  for (char c : s)
    o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return o;
}

// Joints whose motion changes the singular values of the task Jacobian.
std::vector<int> joints_changing_singular_values(const Analysis& a) {
  const int n = a.model.dof();
  auto sv = [&](const std::vector<double>& q) { return a.numeric_task->singular_values(q); };
  std::mt19937_64 rng(2024);
  std::vector<int> out;
  std::vector<std::vector<double>> samples;
  for (int s = 0; s < 3; ++s) samples.push_back(random_configuration(*a.ring, rng));
  for (int j = 0; j < n; ++j) {
    bool changes = false;
    for (const auto& q : samples) {
      auto q2 = q;
      q2[j] += a.model.joints[j].type == JointType::Revolute ? 0.7 : 0.1;
      const auto s1 = sv(q), s2 = sv(q2);
      if ((s1 - s2).norm() > 1e-9 * std::max(1.0, s1.norm())) changes = true;
    }
    if (changes) out.push_back(j);
  }
  return out;
}

}  // namespace

std::vector<std::pair<int, int>> analysis_plot_pairs(Analysis& a) {
  std::set<std::pair<int, int>> pairs;
  const Ring& ring = *a.ring;
  const int n = a.model.dof();
  if (a.square && !a.identically_singular) {
    std::vector<int> single, in_factor;
    for (const auto& c : a.conditions) {
      auto js = ring.joints_in(c.factor.expr);
      if (js.empty()) continue;
      for (int j : js) in_factor.push_back(j);
      if (js.size() == 1) single.push_back(js[0]);
      for (size_t p = 0; p < js.size(); ++p)
        for (size_t q = p + 1; q < js.size(); ++q) pairs.insert({js[p], js[q]});
    }
    std::sort(single.begin(), single.end());
    single.erase(std::unique(single.begin(), single.end()), single.end());
    for (size_t p = 0; p < single.size(); ++p)
      for (size_t q = p + 1; q < single.size(); ++q) pairs.insert({single[p], single[q]});
    for (int j : in_factor) {
      const bool has = std::any_of(pairs.begin(), pairs.end(),
                                   [&](auto& pr) { return pr.first == j || pr.second == j; });
      if (!has && n >= 2) {
        const int k = j + 1 < n ? j + 1 : j - 1;
        pairs.insert({std::min(j, k), std::max(j, k)});
      }
    }
  } else {
    const auto js = joints_changing_singular_values(a);
    for (size_t p = 0; p < js.size(); ++p)
      for (size_t q = p + 1; q < js.size(); ++q) pairs.insert({js[p], js[q]});
  }
  return {pairs.begin(), pairs.end()};
}

std::map<std::string, std::string> analysis_plot_files(Analysis& a, const std::string& dir) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> files;
  for (auto [x, y] : analysis_plot_pairs(a)) {
    plot::PlotRequest req;
    req.x = x;
    req.y = y;
    const std::string path =
        (fs::path(dir) / (file_part(a.model.name) + "_" + file_part(a.model.joints[x].name) + "_" +
                          file_part(a.model.joints[y].name) + ".svg"))
            .string();
    files[path] = plot::make_plot(a, req).svg;  // moves unset joints off a singular view
  }
  return files;
}

}  // namespace kinegen
