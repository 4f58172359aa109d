#include "plot/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "plot/png.hpp"
#include "plot/ticks.hpp"
#include "version.hpp"

namespace kinegen::plot {

namespace {

// Layout (pixels).
constexpr double kW = 760, kFx = 92, kFy = 100, kFw = 480, kFh = 480;
constexpr double kCbx = kFx + kFw + 40, kCbw = 22;

std::string num(double v,
                int decimals = 2) {  // a coordinate: fixed decimals, trailing zeros trimmed
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string exact(double v) {  // round-trippable, for data attributes
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string minus_sign(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '-')
      out += "−";
    else
      out += c;
  }
  return out;
}

struct Axis {
  double lo, hi;  // in display units (degrees or metres)
  bool degrees;
  std::vector<double> ticks() const {
    if (degrees) {
      for (double s : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 45.0, 60.0, 90.0, 180.0})
        if ((hi - lo) / s <= 8.0 + 1e-9) return ticks_with_step(lo, hi, s);
    }
    return ticks_with_step(lo, hi, nice_step(hi - lo, 6));
  }
  std::string label(double v) const { return format_number(v, 4) + (degrees ? "°" : ""); }
};

struct CurveStyle {
  const char* dash;
};
CurveStyle style_of(const std::string& cls) {
  if (cls == "wrist") return {""};
  if (cls == "elbow") return {"9 5"};
  if (cls == "shoulder") return {"2.5 3.5"};
  return {"12 4 3 4"};
}

// Douglas-Peucker: drops the vertices of a contour line that are within tol pixels of the line
// through their neighbours (contours only; singular-curve vertices are all kept).
std::vector<std::array<double, 2>> simplify(const std::vector<std::array<double, 2>>& p,
                                            double tol) {
  if (p.size() < 3) return p;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<size_t, size_t>> stack{{0, p.size() - 1}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    const double dx = p[b][0] - p[a][0], dy = p[b][1] - p[a][1], len = std::hypot(dx, dy);
    double worst = -1;
    size_t at = a;
    for (size_t k = a + 1; k < b; ++k) {
      const double d = len > 0
                           ? std::fabs(dy * (p[k][0] - p[a][0]) - dx * (p[k][1] - p[a][1])) / len
                           : std::hypot(p[k][0] - p[a][0], p[k][1] - p[a][1]);
      if (d > worst) worst = d, at = k;
    }
    if (worst > tol) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<std::array<double, 2>> out;
  for (size_t k = 0; k < p.size(); ++k)
    if (keep[k]) out.push_back(p[k]);
  return out;
}

std::string truncate(const std::string& s, size_t n) {
  if (s.size() <= n) return s;
  size_t cut = n;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xc0) == 0x80)
    --cut;  // not inside a UTF-8 char
  return s.substr(0, cut) + "…";
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string format_number(double v, int digits) {
  if (v == 0) return "0";
  if (!std::isfinite(v)) return v > 0 ? "∞" : (v < 0 ? "−∞" : "NaN");
  const double a = std::fabs(v);
  char buf[64];
  if (a >= 1e-3 && a < 1e5) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::string(buf).find('e') == std::string::npos) return minus_sign(buf);
  }
  std::snprintf(buf, sizeof buf, "%.*e", std::max(0, digits - 2), v);
  std::string s = buf;
  const size_t e = s.find('e');
  std::string mant = s.substr(0, e), ex = s.substr(e + 1);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  const bool neg = ex[0] == '-';
  ex = ex.substr(1);
  while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
  return minus_sign(mant + "e" + (neg ? "-" : "") + ex);
}

std::string format_joint_value(double v, JointType t) {
  if (t == JointType::Prismatic) return format_number(v, 4) + " m";
  double deg = v * 180 / M_PI;
  if (std::fabs(deg - std::round(deg)) < 1e-9) deg = std::round(deg);
  return format_number(deg, 5) + "°";
}

std::string render_svg(const PlotResult& r, const ArmModel& spec, Style style,
                       const SvgText& text) {
  const View& v = r.view;
  const auto& jx = spec.joints[v.x];
  const auto& jy = spec.joints[v.y];
  const bool xdeg = jx.type == JointType::Revolute, ydeg = jy.type == JointType::Revolute;
  const double xs = xdeg ? 180 / M_PI : 1, ys = ydeg ? 180 / M_PI : 1;
  const Axis ax{v.x_lo * xs, v.x_hi * xs, xdeg}, ay{v.y_lo * ys, v.y_hi * ys, ydeg};
  auto px = [&](double x) { return kFx + kFw * (x - v.x_lo) / (v.x_hi - v.x_lo); };
  auto py = [&](double y) { return kFy + kFh * (1 - (y - v.y_lo) / (v.y_hi - v.y_lo)); };
  auto gx = [&](double u) { return kFx + kFw * u / (v.nx - 1); };
  auto gy = [&](double w) { return kFy + kFh * (1 - w / (v.ny - 1)); };
  const ColourScale scale = colour_scale(r.measure, r.min, r.max);

  // Legend and notes decide the height.
  std::vector<std::string> legend;
  for (const auto& c : r.curves) {
    std::string s = c.cls + ": " + c.formula + " = 0";
    if (c.everywhere)
      s += " at the fixed joint values: the whole view is singular";
    else if (c.statement.rfind("implicit", 0) != 0 && !c.statement.empty())
      s += "  ⇔  " + c.statement;
    if (c.rank_drop && !c.everywhere) s += "  (rank < " + std::to_string(r.rank) + ")";
    legend.push_back(truncate(s, 96));
  }
  if (r.curves.empty()) legend.push_back("no singular curves in this view");
  const double legend_y = kFy + kFh + 72;
  const double notes_y = legend_y + 20.0 * static_cast<double>(legend.size()) + 4;
  const double H = std::ceil(notes_y + 16.0 * static_cast<double>(r.notes.size()) + 12);

  std::string o;
  o.reserve(1 << 18);
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
       "version=\"1.1\" width=\"" +
       num(kW) + "\" height=\"" + num(H) + "\" viewBox=\"0 0 " + num(kW) + " " + num(H) +
       "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"13\" "
       "data-measure=\"" +
       measure_name(r.measure) + "\" data-robot=\"" + xml_escape(spec.name) + "\">\n";
  o += "<title>" + xml_escape(text.title) + "</title>\n";
  o += "<desc>" +
       xml_escape(text.subtitle + ". " + text.detail + ". Made by kinegen " + kKinegenVersion) +
       "</desc>\n";
  o += "<defs>\n<clipPath id=\"plot-clip\"><rect x=\"" + num(kFx) + "\" y=\"" + num(kFy) +
       "\" width=\"" + num(kFw) + "\" height=\"" + num(kFh) + "\"/></clipPath>\n";
  o += "<linearGradient id=\"colorbar-gradient\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
  for (int k = 0; k <= 64; ++k) {
    const double p = k / 64.0;
    o += "<stop offset=\"" + num(p, 5) + "\" stop-color=\"" +
         scale.colour(scale.value_at(p)).hex() + "\"/>\n";
  }
  o += "</linearGradient>\n</defs>\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  o += "<text id=\"title\" x=\"20\" y=\"32\" font-size=\"19\" font-weight=\"bold\">" +
       xml_escape(text.title) + "</text>\n";
  o += "<text id=\"subtitle\" x=\"20\" y=\"56\" font-size=\"14\">" + xml_escape(text.subtitle) +
       "</text>\n";
  o += "<text id=\"detail\" x=\"20\" y=\"77\" font-size=\"12\" fill=\"#555555\">" +
       xml_escape(text.detail) + "</text>\n";

  // Plot area.
  o += "<g id=\"plot-area\" data-frame=\"" + num(kFx) + " " + num(kFy) + " " + num(kFw) + " " +
       num(kFh) + "\" data-x-joint=\"" + xml_escape(jx.name) + "\" data-y-joint=\"" +
       xml_escape(jy.name) + "\" data-x-range=\"" + exact(v.x_lo) + " " + exact(v.x_hi) +
       "\" data-y-range=\"" + exact(v.y_lo) + " " + exact(v.y_hi) + "\" data-x-unit=\"" +
       (xdeg ? "rad" : "m") + "\" data-y-unit=\"" + (ydeg ? "rad" : "m") + "\" data-resolution=\"" +
       std::to_string(v.nx) + " " + std::to_string(v.ny) + "\">\n";
  if (style != Style::Contour) {
    std::vector<uint8_t> px_rgb(static_cast<size_t>(v.nx) * v.ny * 3);
    for (int row = 0; row < v.ny; ++row)
      for (int i = 0; i < v.nx; ++i) {
        const Rgb c = scale.colour(r.grid.at(i, v.ny - 1 - row));
        uint8_t* p = &px_rgb[(static_cast<size_t>(row) * v.nx + i) * 3];
        p[0] = c.r, p[1] = c.g, p[2] = c.b;
      }
    const double cw = kFw / (v.nx - 1), ch = kFh / (v.ny - 1);
    o += "<image id=\"heatmap\" x=\"" + num(kFx - cw / 2, 4) + "\" y=\"" + num(kFy - ch / 2, 4) +
         "\" width=\"" + num(kFw + cw, 4) + "\" height=\"" + num(kFh + ch, 4) +
         "\" preserveAspectRatio=\"none\" clip-path=\"url(#plot-clip)\" "
         "xlink:href=\"data:image/png;base64," +
         base64(encode_png_rgb(v.nx, v.ny, px_rgb)) + "\"/>\n";
  } else {
    o += "<rect x=\"" + num(kFx) + "\" y=\"" + num(kFy) + "\" width=\"" + num(kFw) +
         "\" height=\"" + num(kFh) + "\" fill=\"#ffffff\"/>\n";
    for (double t : ax.ticks())
      o += "<line x1=\"" + num(px(t / xs)) + "\" y1=\"" + num(kFy) + "\" x2=\"" + num(px(t / xs)) +
           "\" y2=\"" + num(kFy + kFh) + "\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
    for (double t : ay.ticks())
      o += "<line x1=\"" + num(kFx) + "\" y1=\"" + num(py(t / ys)) + "\" x2=\"" + num(kFx + kFw) +
           "\" y2=\"" + num(py(t / ys)) + "\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
  }
  if (style != Style::Heatmap &&
      !r.singular_view) {  // contours of rounding noise would mean nothing
    const bool logs = scale.kind == ColourScale::Kind::Log;
    GridValues g = r.grid;
    if (logs)
      for (auto& x : g.v) x = std::log10(x);
    o += "<g id=\"contours\" fill=\"none\" clip-path=\"url(#plot-clip)\">\n";
    for (double level : scale.ticks(10)) {
      if (level <= r.min || level >= r.max) continue;
      if (scale.kind == ColourScale::Kind::Diverging && level == 0)
        continue;  // the singular curves
      const std::string stroke = style == Style::Contour ? scale.colour(level).hex() : "#000000";
      const std::string width = style == Style::Contour ? "1.4" : "0.7";
      const std::string opacity = style == Style::Contour ? "1" : "0.45";
      o += "<g class=\"contour\" data-level=\"" + exact(level) + "\" stroke=\"" + stroke +
           "\" stroke-width=\"" + width + "\" stroke-opacity=\"" + opacity + "\">\n";
      for (const auto& line : contour_lines(g, logs ? std::log10(level) : level)) {
        std::vector<std::array<double, 2>> pts;
        for (const auto& q : line) pts.push_back({gx(q[0]), gy(q[1])});
        pts = simplify(pts, 0.2);
        o += "<polyline points=\"";
        for (size_t k = 0; k < pts.size(); ++k)
          o += (k ? " " : "") + num(pts[k][0]) + "," + num(pts[k][1]);
        o += "\"/>\n";
      }
      o += "</g>\n";
    }
    o += "</g>\n";
  }

  // Singular curves, each a black line on a white halo.
  o += "<g id=\"singular-curves\" fill=\"none\" stroke-linejoin=\"round\" "
       "stroke-linecap=\"round\">\n";
  struct Label {
    double x, y;
    std::string text;
  };
  std::vector<Label> labels;
  for (size_t ci = 0; ci < r.curves.size(); ++ci) {
    const Curve& c = r.curves[ci];
    o += "<g class=\"singular-curve\" data-class=\"" + xml_escape(c.cls) + "\" data-formula=\"" +
         xml_escape(c.formula) + "\" data-statement=\"" + xml_escape(c.statement) +
         "\" data-rank-drop=\"" + (c.rank_drop ? "true" : "false") + "\" data-everywhere=\"" +
         (c.everywhere ? "true" : "false") + "\">\n";
    const CurveStyle cs = style_of(c.cls);
    size_t longest = 0;
    for (size_t li = 0; li < c.lines.size(); ++li) {
      const std::string id = "curve-" + std::to_string(ci) + "-" + std::to_string(li);
      o += "<use xlink:href=\"#" + id +
           "\" stroke=\"#ffffff\" stroke-width=\"5\" stroke-opacity=\"0.85\"/>\n";
      o += "<g stroke=\"#111111\" stroke-width=\"2\"" +
           (std::string(cs.dash).empty() ? std::string()
                                         : " stroke-dasharray=\"" + std::string(cs.dash) + "\"") +
           "><polyline id=\"" + id + "\" class=\"curve-line\" points=\"";
      const auto& line = c.lines[li];
      for (size_t k = 0; k < line.size(); ++k)
        o += (k ? " " : "") + num(px(line[k][0]), 6) + "," + num(py(line[k][1]), 6);
      o += "\"/></g>\n";
      if (line.size() > c.lines[longest].size()) longest = li;
    }
    o += "</g>\n";
    if (c.lines.empty()) continue;
    // A label on the piece nearest the middle of the picture (boundary lines are the least
    // readable), near its middle, inside the frame and away from the other labels.
    size_t best = longest;
    double best_d = 1e300;
    for (size_t li = 0; li < c.lines.size(); ++li) {
      const auto& line = c.lines[li];
      if (2 * line.size() < c.lines[longest].size()) continue;
      const auto& mid = line[line.size() / 2];
      const double d = std::hypot(px(mid[0]) - (kFx + kFw / 2), py(mid[1]) - (kFy + kFh / 2));
      if (d < best_d) best_d = d, best = li;
    }
    const auto& line = c.lines[best];
    auto spot = [&](double f) {
      const auto& p = line[static_cast<size_t>(f * static_cast<double>(line.size() - 1))];
      return std::array<double, 2>{px(p[0]) + 6, py(p[1]) - 6};
    };
    auto inside = [&](const std::array<double, 2>& p) {
      return p[0] >= kFx + 4 && p[0] <= kFx + kFw - 70 && p[1] >= kFy + 16 && p[1] <= kFy + kFh - 6;
    };
    auto clear = [&](const std::array<double, 2>& p) {
      return std::all_of(labels.begin(), labels.end(), [&](const Label& l) {
        return std::fabs(l.x - p[0]) > 70 || std::fabs(l.y - p[1]) > 18;
      });
    };
    bool placed = false;
    for (int pass = 0; pass < 2 && !placed; ++pass)
      for (double f : {0.5, 0.38, 0.62, 0.25, 0.75, 0.12, 0.88, 0.03, 0.97}) {
        const auto p = spot(f);
        if ((pass == 0 && !inside(p)) || !clear(p)) continue;
        labels.push_back({std::clamp(p[0], kFx + 4, kFx + kFw - 70),
                          std::clamp(p[1], kFy + 16, kFy + kFh - 6), c.cls});
        placed = true;
        break;
      }
    if (!placed) {
      const auto p = spot(0.5);
      labels.push_back({std::clamp(p[0], kFx + 4, kFx + kFw - 70),
                        std::clamp(p[1], kFy + 16, kFy + kFh - 6), c.cls});
    }
  }
  o += "</g>\n";
  o += "<g id=\"curve-labels\" font-size=\"12\" font-weight=\"bold\" fill=\"#111111\" "
       "stroke=\"#ffffff\" "
       "stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\">\n";
  for (const auto& l : labels)
    o += "<text class=\"curve-label\" x=\"" + num(l.x) + "\" y=\"" + num(l.y) + "\">" +
         xml_escape(l.text) + "</text>\n";
  o += "</g>\n";
  o += "</g>\n";  // plot-area

  // Frame and axes.
  o += "<g id=\"axes\" font-size=\"12\">\n";
  o += "<rect x=\"" + num(kFx) + "\" y=\"" + num(kFy) + "\" width=\"" + num(kFw) + "\" height=\"" +
       num(kFh) + "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  for (double t : ax.ticks()) {
    const double x = px(t / xs);
    o += "<line x1=\"" + num(x) + "\" y1=\"" + num(kFy + kFh) + "\" x2=\"" + num(x) + "\" y2=\"" +
         num(kFy + kFh + 5) + "\" stroke=\"#000000\"/>\n";
    o += "<text class=\"x-tick\" x=\"" + num(x) + "\" y=\"" + num(kFy + kFh + 19) +
         "\" text-anchor=\"middle\">" + ax.label(t) + "</text>\n";
  }
  for (double t : ay.ticks()) {
    const double y = py(t / ys);
    o += "<line x1=\"" + num(kFx - 5) + "\" y1=\"" + num(y) + "\" x2=\"" + num(kFx) + "\" y2=\"" +
         num(y) + "\" stroke=\"#000000\"/>\n";
    o += "<text class=\"y-tick\" x=\"" + num(kFx - 8) + "\" y=\"" + num(y + 4) +
         "\" text-anchor=\"end\">" + ay.label(t) + "</text>\n";
  }
  o += "<text id=\"x-label\" x=\"" + num(kFx + kFw / 2) + "\" y=\"" + num(kFy + kFh + 44) +
       "\" text-anchor=\"middle\" font-size=\"14\">" + xml_escape(jx.name) +
       (xdeg ? " (deg)" : " (m)") + "</text>\n";
  o += "<text id=\"y-label\" transform=\"translate(" + num(kFx - 60) + " " + num(kFy + kFh / 2) +
       ") rotate(-90)\" text-anchor=\"middle\" font-size=\"14\">" + xml_escape(jy.name) +
       (ydeg ? " (deg)" : " (m)") + "</text>\n";
  o += "</g>\n";

  // Colour bar: its ends are the grid's minimum and maximum.
  const char* kind = scale.kind == ColourScale::Kind::Log
                         ? "log"
                         : (scale.kind == ColourScale::Kind::Diverging ? "diverging" : "linear");
  o += "<g id=\"colorbar\" font-size=\"12\" data-min=\"" + exact(r.min) + "\" data-max=\"" +
       exact(r.max) + "\" data-scale=\"" + kind + "\">\n";
  o += "<rect x=\"" + num(kCbx) + "\" y=\"" + num(kFy) + "\" width=\"" + num(kCbw) +
       "\" height=\"" + num(kFh) +
       "\" fill=\"url(#colorbar-gradient)\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  auto cb_y = [&](double val) {
    return kFy + kFh * (1 - std::clamp(scale.position(val), 0.0, 1.0));
  };
  auto tick = [&](double val, const std::string& cls, const std::string& label, bool bold) {
    const double y = cb_y(val);
    o += "<line x1=\"" + num(kCbx + kCbw) + "\" y1=\"" + num(y) + "\" x2=\"" +
         num(kCbx + kCbw + 5) + "\" y2=\"" + num(y) + "\" stroke=\"#000000\"/>\n";
    o += "<text class=\"" + cls + "\" x=\"" + num(kCbx + kCbw + 8) + "\" y=\"" + num(y + 4) + "\"" +
         (bold ? " font-weight=\"bold\"" : "") + ">" + xml_escape(label) + "</text>\n";
  };
  for (double t : scale.ticks(6)) {
    const double p = scale.position(t);
    if (p < 0.05 || p > 0.95) continue;  // the ends are labelled with the exact range
    tick(t, "cb-tick", format_number(t, 4), false);
  }
  tick(r.min, "cb-min", format_number(r.min, 4), true);
  tick(r.max, "cb-max", format_number(r.max, 4), true);
  o += "<text id=\"colorbar-label\" transform=\"translate(" + num(kW - 22) + " " +
       num(kFy + kFh / 2) + ") rotate(-90)\" text-anchor=\"middle\" font-size=\"14\">" +
       xml_escape(text.measure_label) +
       (scale.kind == ColourScale::Kind::Log ? " (log scale)" : "") + "</text>\n";
  o += "</g>\n";

  // Legend and notes.
  o += "<g id=\"legend\" font-size=\"12.5\">\n";
  for (size_t k = 0; k < legend.size(); ++k) {
    const double y = legend_y + 20.0 * static_cast<double>(k);
    if (k < r.curves.size() && !r.curves[k].everywhere) {
      const CurveStyle cs = style_of(r.curves[k].cls);
      o += "<line x1=\"" + num(kFx - 60) + "\" y1=\"" + num(y - 4) + "\" x2=\"" + num(kFx - 20) +
           "\" y2=\"" + num(y - 4) + "\" stroke=\"#111111\" stroke-width=\"2\"" +
           (std::string(cs.dash).empty() ? std::string()
                                         : " stroke-dasharray=\"" + std::string(cs.dash) + "\"") +
           "/>\n";
    }
    o += "<text class=\"legend-entry\" x=\"" + num(kFx - 12) + "\" y=\"" + num(y) + "\">" +
         xml_escape(legend[k]) + "</text>\n";
  }
  o += "</g>\n<g id=\"notes\" font-size=\"11.5\" fill=\"#555555\">\n";
  for (size_t k = 0; k < r.notes.size(); ++k)
    o += "<text class=\"note\" x=\"" + num(kFx - 60) + "\" y=\"" +
         num(notes_y + 16.0 * static_cast<double>(k)) + "\">" + xml_escape(r.notes[k]) +
         "</text>\n";
  o += "</g>\n</svg>\n";
  return o;
}

}  // namespace kinegen::plot
