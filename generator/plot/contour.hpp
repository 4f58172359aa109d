// Marching squares on a grid of values: the level set f = level as polylines.
#pragma once

#include <array>
#include <functional>
#include <vector>

namespace kinegen::plot {

// Values at the nodes of an nx x ny grid, v[j * nx + i] at node (i, j).
struct GridValues {
  int nx = 0, ny = 0;
  std::vector<double> v;
  double at(int i, int j) const { return v[static_cast<size_t>(j) * nx + i]; }
};

// A point in grid coordinates: (i, j) fractional node indices.
using GridPoint = std::array<double, 2>;
using Polyline = std::vector<GridPoint>;

// Every vertex lies on a grid edge (one coordinate is an integer). Inside means value >= level;
// saddle cells are resolved by the cell's mean. `refine`, when given, evaluates the function at a
// fractional grid point: each vertex is then moved to the root of f - level along its edge (to
// ~1e-13 of the edge) instead of the linear interpolation of the two node values.
std::vector<Polyline> contour_lines(const GridValues& g, double level,
                                    const std::function<double(double, double)>& refine = {});

}  // namespace kinegen::plot
