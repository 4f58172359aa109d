#include "plot/contour.hpp"

#include <cmath>
#include <unordered_map>

namespace kinegen::plot {

namespace {

// The root of h on [0, 1] with h(0), h(1) on opposite sides (h(0) < 0 <= h(1) or the reverse):
// the Illinois variant of regula falsi, which converges superlinearly and keeps a bracket.
double edge_root(const std::function<double(double)>& h, double h0, double h1, double guess) {
  double a = 0, b = 1, fa = h0, fb = h1;
  if (fa == 0) return 0;
  if (fb == 0) return 1;
  double x = guess;
  int side = 0;
  for (int it = 0; it < 60 && b - a > 1e-14; ++it) {
    const double fx = h(x);
    if (fx == 0) return x;
    if ((fx < 0) == (fa < 0)) {
      a = x, fa = fx;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = x, fb = fx;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    x = (a * fb - b * fa) / (fb - fa);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
  }
  return x;
}

}  // namespace

std::vector<Polyline> contour_lines(const GridValues& g, double level,
                                    const std::function<double(double, double)>& refine) {
  const int nx = g.nx, ny = g.ny;
  std::vector<Polyline> out;
  if (nx < 2 || ny < 2) return out;
  auto inside = [&](int i, int j) { return g.at(i, j) >= level; };
  // Edge ids: 2 * node + 0 for the edge to (i+1, j), 2 * node + 1 for the edge to (i, j+1).
  auto hedge = [&](int i, int j) { return 2L * (static_cast<long>(j) * nx + i); };
  auto vedge = [&](int i, int j) { return 2L * (static_cast<long>(j) * nx + i) + 1; };
  std::unordered_map<long, GridPoint> vertex;
  std::unordered_map<long, std::vector<long>> adj;
  std::vector<long> order;  // edges in the order first seen, for a deterministic walk
  auto vertex_of = [&](long e) {
    auto it = vertex.find(e);
    if (it != vertex.end()) return;
    const long node = e / 2;
    const int i = static_cast<int>(node % nx), j = static_cast<int>(node / nx);
    const bool horizontal = e % 2 == 0;
    const int i1 = horizontal ? i + 1 : i, j1 = horizontal ? j : j + 1;
    const double f0 = g.at(i, j) - level, f1 = g.at(i1, j1) - level;
    double t = f0 == f1 ? 0.5 : f0 / (f0 - f1);
    t = std::fmin(1.0, std::fmax(0.0, t));
    if (refine) {
      auto h = [&](double s) {
        return horizontal ? refine(i + s, j) - level : refine(i, j + s) - level;
      };
      t = edge_root(h, f0, f1, t);
    }
    vertex[e] = horizontal ? GridPoint{i + t, static_cast<double>(j)}
                           : GridPoint{static_cast<double>(i), j + t};
    order.push_back(e);
  };
  auto segment = [&](long a, long b) {
    vertex_of(a);
    vertex_of(b);
    adj[a].push_back(b);
    adj[b].push_back(a);
  };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int c = (inside(i, j) ? 1 : 0) | (inside(i + 1, j) ? 2 : 0) |
                    (inside(i + 1, j + 1) ? 4 : 0) | (inside(i, j + 1) ? 8 : 0);
      if (c == 0 || c == 15) continue;
      const long e0 = hedge(i, j), e1 = vedge(i + 1, j), e2 = hedge(i, j + 1), e3 = vedge(i, j);
      const bool centre =
          0.25 * (g.at(i, j) + g.at(i + 1, j) + g.at(i + 1, j + 1) + g.at(i, j + 1)) >= level;
      switch (c) {
        case 1:
        case 14:
          segment(e3, e0);
          break;
        case 2:
        case 13:
          segment(e0, e1);
          break;
        case 3:
        case 12:
          segment(e3, e1);
          break;
        case 4:
        case 11:
          segment(e1, e2);
          break;
        case 6:
        case 9:
          segment(e0, e2);
          break;
        case 7:
        case 8:
          segment(e3, e2);
          break;
        case 5:
          if (centre)
            segment(e0, e1), segment(e2, e3);
          else
            segment(e3, e0), segment(e1, e2);
          break;
        case 10:
          if (centre)
            segment(e3, e0), segment(e1, e2);
          else
            segment(e0, e1), segment(e2, e3);
          break;
        default:
          break;
      }
    }
  // Join segments into polylines: open chains (ending on the boundary) first, then closed loops.
  // Every vertex has at most two links (an edge is shared by two cells); links are consumed as
  // they are walked.
  auto erase_one = [&](long from, long to) {
    auto& v = adj[from];
    for (size_t k = 0; k < v.size(); ++k)
      if (v[k] == to) {
        v.erase(v.begin() + static_cast<long>(k));
        return;
      }
  };
  auto walk = [&](long start) {
    Polyline line{vertex[start]};
    long cur = start;
    while (!adj[cur].empty()) {
      const long next = adj[cur].front();
      erase_one(cur, next);
      erase_one(next, cur);
      line.push_back(vertex[next]);
      cur = next;
      if (cur == start) break;
    }
    return line;
  };
  for (long e : order)
    if (adj[e].size() == 1) out.push_back(walk(e));
  for (long e : order)
    while (!adj[e].empty()) out.push_back(walk(e));
  return out;
}

}  // namespace kinegen::plot
