#include "plot/plot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <regex>
#include <thread>

#include "plot/curves.hpp"
#include "plot/measures.hpp"
#include "plot/svg.hpp"

namespace kinegen::plot {

using namespace GiNaC;

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool parse_double(const std::string& s, double& x) {
  if (s.empty()) return false;
  try {
    size_t used = 0;
    x = std::stod(s, &used);
    return used == s.size() && std::isfinite(x);
  } catch (const std::exception&) {
    return false;
  }
}

std::string joint_names(const ArmModel& spec) {
  std::string s;
  for (const auto& j : spec.joints) s += (s.empty() ? "" : ", ") + j.name;
  return s;
}

// "q3" or "q3 (prismatic)"
std::string sub_digits(int k) {
  static const char* d[10] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  for (char c : std::to_string(k)) out += d[c - '0'];
  return out;
}

}  // namespace

Measure parse_measure(const std::string& s) {
  if (s == "det") return Measure::Det;
  if (s == "abs_det" || s == "absdet") return Measure::AbsDet;
  if (s == "sigma_min" || s == "sigma") return Measure::SigmaMin;
  if (s == "manipulability") return Measure::Manipulability;
  if (s == "condition" || s == "cond") return Measure::Condition;
  throw PlotError(
      "--measure must be det, abs_det, sigma_min, manipulability or condition; found '" + s + "'");
}

Style parse_style(const std::string& s) {
  if (s == "heatmap") return Style::Heatmap;
  if (s == "contour") return Style::Contour;
  if (s == "both") return Style::Both;
  throw PlotError("--style must be heatmap, contour or both; found '" + s + "'");
}

std::string measure_name(Measure m) {
  switch (m) {
    case Measure::Det:
      return "det";
    case Measure::AbsDet:
      return "abs_det";
    case Measure::SigmaMin:
      return "sigma_min";
    case Measure::Manipulability:
      return "manipulability";
    case Measure::Condition:
      return "condition";
  }
  return "?";
}

double parse_joint_value(const std::string& text, JointType type, const std::string& what) {
  const std::string raw = trim(text);
  std::string s = lower(raw);
  double x = 0;
  if (type == JointType::Prismatic) {
    double scale = 1;
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "mm") == 0)
      scale = 1e-3, s = trim(s.substr(0, s.size() - 2));
    else if (s.size() > 1 && s.back() == 'm')
      scale = 1, s = trim(s.substr(0, s.size() - 1));
    if (parse_double(s, x)) return x * scale;
    throw PlotError(what + ": '" + raw +
                    "' is not a length; write metres (0.1, 0.1m) or millimetres (100mm)");
  }
  const std::string valid =
      "write radians (1.57), degrees (90deg) or a multiple of pi (pi/2, -3pi/4)";
  int sign = 1;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    sign = s[0] == '-' ? -1 : 1;
    s = trim(s.substr(1));
  }
  for (const char* suffix : {"deg", "°"}) {
    const std::string suf = suffix;
    if (s.size() > suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0) {
      if (parse_double(trim(s.substr(0, s.size() - suf.size())), x)) return sign * x * M_PI / 180;
      throw PlotError(what + ": '" + raw + "' is not an angle; " + valid);
    }
  }
  if (s.size() > 3 && s.compare(s.size() - 3, 3, "rad") == 0) s = trim(s.substr(0, s.size() - 3));
  static const std::regex pi_re(R"(([0-9.]*)\s*\*?\s*pi\s*(?:/\s*([0-9.]+))?)");
  std::smatch m;
  if (std::regex_match(s, m, pi_re)) {
    double k = 1, den = 1;
    if (m[1].length() > 0 && !parse_double(m[1], k))
      throw PlotError(what + ": '" + raw + "' is not an angle; " + valid);
    if (m[2].matched && (!parse_double(m[2], den) || den == 0))
      throw PlotError(what + ": '" + raw + "' is not an angle; " + valid);
    return sign * k * M_PI / den;
  }
  if (parse_double(s, x)) return sign * x;
  throw PlotError(what + ": '" + raw + "' is not an angle; " + valid);
}

int find_joint(const ArmModel& spec, const std::string& name, const std::string& option) {
  for (int i = 0; i < spec.dof(); ++i)
    if (spec.joints[i].name == name) return i;
  throw PlotError("unknown joint '" + name + "' in " + option + "; the joints of " + spec.name +
                  " are " + joint_names(spec));
}

double default_joint_value(const ModelJoint& j) {
  if (j.limits && (j.limits->first > 0 || j.limits->second < 0))
    return 0.5 * (j.limits->first + j.limits->second);
  return 0;
}

std::pair<double, double> default_range(const ModelJoint& j) {
  if (j.limits && j.limits->second > j.limits->first) return *j.limits;
  return j.type == JointType::Revolute ? std::make_pair(-M_PI, M_PI) : std::make_pair(-1.0, 1.0);
}

namespace {

PlotResult make_plot_at(Analysis& a, const PlotRequest& req) {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  const ArmModel& spec = a.model;
  const int n = spec.dof();
  if (req.x < 0 || req.x >= n || req.y < 0 || req.y >= n)
    throw PlotError("plot: joint index out of range");
  if (req.x == req.y)
    throw PlotError("--x and --y name the same joint (" + spec.joints[req.x].name +
                    "); plot two different joints");
  if (n > kMaxPlotJoints)
    throw PlotError("plot supports arms with up to " + std::to_string(kMaxPlotJoints) + " joints");
  if (req.nx < 2 || req.ny < 2) throw PlotError("--resolution must be at least 2");

  PlotResult r;
  r.rank = a.generic_rank;
  const int m_rows = static_cast<int>(spec.task_rows.size());
  const int k = std::min(m_rows, n);
  const bool has_det = a.square && !a.identically_singular;
  r.measure = req.measure ? *req.measure : (has_det ? Measure::Det : Measure::SigmaMin);
  if ((r.measure == Measure::Det || r.measure == Measure::AbsDet) && !has_det) {
    if (!a.square)
      throw PlotError(
          "--measure " + measure_name(r.measure) +
          " needs a square Jacobian; the task Jacobian of " + spec.name + " is " +
          std::to_string(m_rows) + " x " + std::to_string(n) +
          ". Use --measure sigma_min (distance to a rank drop) or --measure manipulability");
    throw PlotError("det J is identically zero for " + spec.name + " (generic rank " +
                    std::to_string(a.generic_rank) + " < " + std::to_string(n) +
                    "): every configuration is singular and a det plot would be blank. "
                    "Use --measure sigma_min (sigma_" +
                    std::to_string(a.generic_rank) +
                    ", the distance to a further rank drop) or --measure manipulability");
  }
  if (r.rank <= 0)
    throw PlotError("the Jacobian of " + spec.name + " is zero: there is nothing to plot");

  // The view.
  View& v = r.view;
  v.x = req.x;
  v.y = req.y;
  v.q.resize(n);
  for (int j = 0; j < n; ++j)
    v.q[j] = j < static_cast<int>(req.fixed.size()) && req.fixed[j]
                 ? *req.fixed[j]
                 : default_joint_value(spec.joints[j]);
  auto xr = req.x_range ? *req.x_range : default_range(spec.joints[v.x]);
  auto yr = req.y_range ? *req.y_range : default_range(spec.joints[v.y]);
  if (!(xr.second > xr.first) || !(yr.second > yr.first))
    throw PlotError("a plot range must have LO < HI");
  v.x_lo = xr.first, v.x_hi = xr.second, v.y_lo = yr.first, v.y_hi = yr.second;
  v.nx = req.nx, v.ny = req.ny;
  for (int j : {v.x, v.y})
    if (spec.joints[j].type == JointType::Prismatic && !spec.joints[j].limits &&
        !(j == v.x ? req.x_range : req.y_range))
      r.notes.push_back(spec.joints[j].name +
                        " has no limits in the spec: plotted over −1 m .. 1 m");

  // Restricted polynomials: J, and the factors of det J.
  ViewEvaluator ev(*a.ring, v);
  ViewJacobian Jv(a, ev);
  std::vector<std::pair<ViewPoly, int>> det_factors;
  double det_sign = 1;
  if (r.measure == Measure::Det || r.measure == Measure::AbsDet) {
    if (a.factorization.verified && !a.factorization.factors.empty()) {
      det_sign = a.factorization.sign;
      for (const auto& f : a.factorization.factors)
        det_factors.emplace_back(ev.compile(f.expr), f.power);
    } else {
      det_factors.emplace_back(ev.compile(a.det), 1);
    }
  }
  ev.tabulate();
  auto t1 = clock::now();

  // The measure at every node, rows shared between threads (each node is independent, so the
  // result does not depend on the thread count).
  r.grid = GridValues{v.nx, v.ny, std::vector<double>(static_cast<size_t>(v.nx) * v.ny)};
  const Measure meas = r.measure;
  const int rank = r.rank;
  std::vector<char> capped_rows(v.ny, 0);
  auto work = [&](int t, int T) {
    JMat J;
    double s[6];
    for (int j = t; j < v.ny; j += T)
      for (int i = 0; i < v.nx; ++i) {
        double val = 0;
        if (meas == Measure::Det || meas == Measure::AbsDet) {
          val = det_sign;
          for (const auto& [p, pw] : det_factors) {
            const double f = ev.eval_node(p, i, j);
            for (int e = 0; e < pw; ++e) val *= f;
          }
          if (meas == Measure::AbsDet) val = std::fabs(val);
        } else {
          Jv.at_node(i, j, J);
          singular_values(J, rank, s);
          if (meas == Measure::SigmaMin) {
            val = s[rank - 1];
          } else if (meas == Measure::Manipulability) {
            val = 1;
            for (int q = 0; q < rank; ++q) val *= s[q];
          } else {
            const double cap = 1e15;
            if (!(s[rank - 1] * cap > s[0]) || s[0] == 0)
              val = cap, capped_rows[j] = 1;
            else
              val = s[0] / s[rank - 1];
          }
        }
        r.grid.v[static_cast<size_t>(j) * v.nx + i] = val;
      }
  };
  const unsigned hw = std::thread::hardware_concurrency();
  const int T = static_cast<int>(std::clamp<unsigned>(hw == 0 ? 1 : hw, 1, 8));
  if (T == 1 || static_cast<long>(v.nx) * v.ny < 4096) {
    work(0, 1);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < T; ++t) pool.emplace_back(work, t, T);
    for (auto& th : pool) th.join();
  }
  r.min = *std::min_element(r.grid.v.begin(), r.grid.v.end());
  r.max = *std::max_element(r.grid.v.begin(), r.grid.v.end());
  auto t2 = clock::now();

  // The singular curves.
  const bool regular = a.square && !a.identically_singular;
  r.curves = regular ? factor_curves(a, ev) : rank_drop_curves(a, ev, rank);
  r.singular_view =
      std::any_of(r.curves.begin(), r.curves.end(), [](const Curve& c) { return c.everywhere; });
  auto t3 = clock::now();

  // Words.
  const std::string xn = spec.joints[v.x].name, yn = spec.joints[v.y].name;
  SvgText text;
  const bool full = rank == k;
  switch (r.measure) {
    case Measure::Det:
      text.measure_label = "det J";
      break;
    case Measure::AbsDet:
      text.measure_label = "|det J|";
      break;
    case Measure::SigmaMin:
      text.measure_label = full ? "σ_min(J)" : "σ" + sub_digits(rank) + "(J)";
      break;
    case Measure::Manipulability:
      text.measure_label = full ? "√det(J Jᵀ)" : "σ₁⋯σ" + sub_digits(rank) + "(J)";
      break;
    case Measure::Condition:
      text.measure_label = full ? "σ_max/σ_min" : "σ₁/σ" + sub_digits(rank);
      break;
  }
  text.title = spec.name + ": " + text.measure_label + " over " + xn + " and " + yn;
  std::string fixed;
  for (int j = 0; j < n; ++j) {
    if (j == v.x || j == v.y) continue;
    fixed += (fixed.empty() ? "" : ", ") + spec.joints[j].name + " = " +
             format_joint_value(v.q[j], spec.joints[j].type);
  }
  text.subtitle = fixed.empty() ? "no other joints" : "fixed: " + fixed;
  std::string rows_text;
  for (int row : spec.task_rows)
    rows_text += (rows_text.empty() ? "" : " ") + std::string(kTaskRowNames[row]);
  const std::string jdesc = "J: " + std::to_string(m_rows) + " × " + std::to_string(n) +
                            (m_rows == 6 ? "" : " (task rows " + rows_text + ")") +
                            ", base frame, tool origin";
  switch (r.measure) {
    case Measure::Det:
      text.detail = jdesc + "; det J signed (blue < 0 < red)";
      break;
    case Measure::AbsDet:
      text.detail = jdesc;
      break;
    case Measure::SigmaMin:
      text.detail = jdesc + "; smallest " + (full ? "" : "generically nonzero ") + "singular value";
      break;
    case Measure::Manipulability:
      text.detail = jdesc + (full ? "; Yoshikawa manipulability"
                                  : "; product of the generically nonzero singular values");
      break;
    case Measure::Condition:
      text.detail = jdesc + "; condition number, log colour scale";
      break;
  }
  if (!regular) {
    if (a.identically_singular)
      r.notes.push_back("det J ≡ 0: J has generic rank " + std::to_string(rank) + " < " +
                        std::to_string(n) +
                        " (singular everywhere); the lines are where the rank drops below " +
                        std::to_string(rank));
    else
      r.notes.push_back("J is " + std::to_string(m_rows) + " × " + std::to_string(n) +
                        " with generic rank " + std::to_string(rank) +
                        "; the lines are where the rank drops below " + std::to_string(rank));
    r.notes.push_back("rank drops at isolated points of this view are not marked");
  } else {
    r.notes.push_back("lines: det J = 0, from the factored determinant");
  }
  if (r.singular_view)
    r.notes.push_back(
        "the whole view is singular at these fixed values: the measure is zero up to rounding, its "
        "colours are noise");
  if (std::any_of(capped_rows.begin(), capped_rows.end(), [](char c) { return c; }))
    r.notes.push_back("condition numbers above 1e15 (numerically singular) are shown as 1e15");
  r.svg = render_svg(r, spec, req.style, text);
  auto t4 = clock::now();

  if (req.csv) {
    auto unit = [&](int j) { return spec.joints[j].type == JointType::Revolute ? "_rad" : "_m"; };
    std::string csv = xn + unit(v.x) + "," + yn + unit(v.y) + "," + measure_name(r.measure) + "\n";
    char buf[96];
    for (int j = 0; j < v.ny; ++j)
      for (int i = 0; i < v.nx; ++i) {
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\n", v.x_at(i), v.y_at(j),
                      r.grid.at(i, j));
        csv += buf;
      }
    r.csv = std::move(csv);
  }
  auto secs = [](auto d) { return std::chrono::duration<double>(d).count(); };
  r.timings = {{"restrict to view", secs(t1 - t0)},
               {"grid", secs(t2 - t1)},
               {"singular curves", secs(t3 - t2)},
               {"svg", secs(t4 - t3)},
               {"csv", secs(clock::now() - t4)}};
  return r;
}

bool whole_view_singular(const PlotResult& r, std::vector<int>* joints) {
  bool any = false;
  for (const auto& c : r.curves)
    if (c.everywhere) {
      any = true;
      if (joints) joints->insert(joints->end(), c.joints.begin(), c.joints.end());
    }
  return any;
}

double moved_value(const ModelJoint& j) {
  return j.type == JointType::Revolute
             ? M_PI / 6
             : (j.limits ? 0.5 * (j.limits->first + j.limits->second) : 0.2);
}

}  // namespace

PlotResult make_plot(Analysis& a, const PlotRequest& req) {
  PlotResult r = make_plot_at(a, req);
  const int n = a.model.dof();
  auto is_set = [&](int j) {
    return j < static_cast<int>(req.fixed.size()) && req.fixed[j].has_value();
  };
  std::vector<int> culprits;
  if (!req.avoid_singular_view || !whole_view_singular(r, &culprits)) return r;
  // At the default values (mostly 0) of the joints the user did not fix, the whole view lies in
  // a singular set (q5 = 0 makes s5 vanish everywhere): such a picture shows rounding noise. The
  // joints responsible are moved off it, to 30 degrees (prismatic: the middle of the limits, else
  // 0.2 m); where they are not known (a rank drop on the whole view), the first single joint that
  // helps. Joints the user fixed are never moved.
  std::vector<int> movable;
  for (int j = 0; j < n; ++j)
    if (j != req.x && j != req.y && !is_set(j)) movable.push_back(j);
  auto with = [&](const std::vector<int>& js) {
    PlotRequest q = req;
    q.fixed.resize(n);
    for (int j : js) q.fixed[j] = moved_value(a.model.joints[j]);
    return q;
  };
  std::vector<std::vector<int>> tries;
  std::vector<int> known;
  for (int j : culprits)
    if (std::find(movable.begin(), movable.end(), j) != movable.end() &&
        std::find(known.begin(), known.end(), j) == known.end())
      known.push_back(j);
  if (!known.empty()) tries.push_back(known);
  for (int j : movable) tries.push_back({j});
  if (movable.size() > 1) tries.push_back(movable);
  for (const auto& js : tries) {
    PlotResult t = make_plot_at(a, with(js));
    if (whole_view_singular(t, nullptr)) continue;
    std::string names, was;
    for (int j : js) {
      names += (names.empty() ? "" : ", ") + a.model.joints[j].name;
      was += (was.empty() ? "" : ", ") + a.model.joints[j].name + " = " +
             format_joint_value(default_joint_value(a.model.joints[j]), a.model.joints[j].type);
    }
    t.moved_note =
        "not fixed by the user: " + names + "; at " + was +
        " the whole view is singular, so the picture is drawn off that set (--fix to choose)";
    t.notes.push_back(t.moved_note);
    return t;
  }
  return r;
}

}  // namespace kinegen::plot
