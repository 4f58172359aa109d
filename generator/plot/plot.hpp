// `kinegen plot`: a picture of a measure of the Jacobian over two joints, with the singular curves
// of the factored determinant (or, where det J is identically zero or J is not square, the curves
// where the rank drops below its generic value) drawn on it. Output: a self-contained SVG.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analysis/analysis.hpp"
#include "plot/view.hpp"

namespace kinegen::plot {

// Bad plot arguments (unknown joint, a measure the arm does not have, ...): a usage error.
struct PlotError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class Measure { Det, AbsDet, SigmaMin, Manipulability, Condition };
enum class Style { Heatmap, Contour, Both };

Measure parse_measure(const std::string& s);  // throws PlotError
Style parse_style(const std::string& s);
std::string measure_name(Measure m);  // "det", "abs_det", ...

// A joint value as a user writes it: revolute "0.5" (radians), "-90deg", "pi/2", "-3pi/4",
// "2*pi/3"; prismatic "0.1", "0.1m", "100mm". Throws PlotError naming `what`.
double parse_joint_value(const std::string& text, JointType type, const std::string& what);
// The index of the joint called `name`; throws PlotError listing the joints, naming `option`.
int find_joint(const ArmModel& spec, const std::string& name, const std::string& option);

struct PlotRequest {
  int x = -1, y = -1;                        // joint indices
  std::vector<std::optional<double>> fixed;  // per joint (may be shorter); unset: default
  std::optional<std::pair<double, double>> x_range,
      y_range;                     // default: limits, else -pi..pi (-1..1 m)
  std::optional<Measure> measure;  // default: det where it exists, else sigma_min
  Style style = Style::Heatmap;
  int nx = 200, ny = 200;
  bool csv = false;
  // Joints left unset whose default value puts the whole view inside a singular set are moved off
  // it (the result's moved_note says so); explicitly fixed joints are never moved.
  bool avoid_singular_view = true;
};

// One singular set drawn on the picture.
struct Curve {
  std::string cls;          // wrist, elbow, shoulder, other (the analysis's class of the factor)
  std::string formula;      // the factor, "s5" or "a2*c2 + a3*c23 + d5*s234"
  std::string statement;    // "q5 in {0, pi}", "implicit surface in ..."
  bool rank_drop = false;   // where the rank of a rank-deficient or non-square J drops
  bool everywhere = false;  // the factor vanishes on the whole view (at the fixed joint values)
  std::vector<int> joints;  // the joints the factor involves (empty: not known)
  std::vector<std::vector<std::array<double, 2>>> lines;  // (x, y) joint values, rad or m
};

struct PlotResult {
  std::string svg;
  std::string csv;  // when requested: the grid, one "x,y,value" row per node
  Measure measure = Measure::Det;
  View view;
  GridValues grid;          // the measure at the nodes
  double min = 0, max = 0;  // of the grid: the colour bar's range
  int rank = 0;             // the generic rank the measure refers to
  std::vector<Curve> curves;
  std::vector<std::string> notes;  // printed under the picture
  bool singular_view = false;      // a factor or the rank drop holds on the whole view
  std::string moved_note;          // set where unset joints were moved off a singular view
  std::vector<std::pair<std::string, double>> timings;  // seconds
};

PlotResult make_plot(Analysis& a, const PlotRequest& r);

// Default value of a joint that is not plotted and not fixed: 0, or the middle of its limits when
// 0 is outside them.
double default_joint_value(const ModelJoint& j);
std::pair<double, double> default_range(const ModelJoint& j);

}  // namespace kinegen::plot
