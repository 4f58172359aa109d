// kinegen plot: the SVG is valid XML (tinyxml2), self-contained, and says what the numbers say:
// the singular curves lie where the independent numeric reference (runtime/, straight from the DH
// table) finds the measure at its minimum, the colour bar spans the grid's min and max, and the
// embedded heat map's pixels are the colour map of the grid.
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <zlib.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <functional>
#include <kinegen/runtime/reference.hpp>
#include <sstream>

#include "analysis/analysis.hpp"
#include "plot/analysis_plots.hpp"
#include "plot/plot.hpp"
#include "plot/png.hpp"
#include "plot/svg.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"

namespace kinegen::test {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

Analysis analysis_of(const std::string& robot) {
  AnalysisOptions o;
  o.quiet = true;
  return analyze(parse_robot_spec_file(robot_path(robot)), o);
}

struct Fixed {
  std::string joint;
  double value;
};

plot::PlotRequest request(const Analysis& a, const std::string& x, const std::string& y,
                          std::vector<Fixed> fixed = {},
                          std::optional<plot::Measure> m = std::nullopt, int res = 120) {
  plot::PlotRequest r;
  r.x = plot::find_joint(a.model, x, "--x");
  r.y = plot::find_joint(a.model, y, "--y");
  r.fixed.resize(a.model.dof());
  for (auto& f : fixed) r.fixed[plot::find_joint(a.model, f.joint, "--fix")] = f.value;
  r.measure = m;
  r.nx = r.ny = res;
  r.csv = true;
  return r;
}

void for_each_element(XMLElement* e, const std::function<void(XMLElement*)>& f) {
  for (; e; e = e->NextSiblingElement()) {
    f(e);
    for_each_element(e->FirstChildElement(), f);
  }
}

XMLElement* by_id(XMLDocument& doc, const std::string& id) {
  XMLElement* found = nullptr;
  for_each_element(doc.RootElement(), [&](XMLElement* e) {
    const char* v = e->Attribute("id");
    if (v && id == v && !found) found = e;
  });
  return found;
}

std::vector<double> numbers(const char* text) {
  std::vector<double> v;
  std::string s = text ? text : "";
  for (auto& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

// Polylines of the singular curves, mapped back from pixels to joint values with the mapping the
// SVG itself states (data-frame, data-x-range, data-y-range).
struct ParsedCurve {
  std::string cls;
  std::vector<std::vector<std::array<double, 2>>> lines;
};

std::vector<ParsedCurve> parsed_curves(XMLDocument& doc) {
  XMLElement* area = by_id(doc, "plot-area");
  EXPECT_NE(area, nullptr);
  const auto frame = numbers(area->Attribute("data-frame"));
  const auto xr = numbers(area->Attribute("data-x-range")),
             yr = numbers(area->Attribute("data-y-range"));
  EXPECT_EQ(frame.size(), 4u);
  std::vector<ParsedCurve> out;
  for_each_element(by_id(doc, "singular-curves")->FirstChildElement(), [&](XMLElement* g) {
    const char* cls = g->Attribute("class");
    if (!cls || std::string(cls) != "singular-curve") return;
    ParsedCurve pc{g->Attribute("data-class"), {}};
    for_each_element(g->FirstChildElement(), [&](XMLElement* pl) {
      const char* c = pl->Attribute("class");
      if (!c || std::string(c) != "curve-line") return;
      const auto p = numbers(pl->Attribute("points"));
      std::vector<std::array<double, 2>> line;
      for (size_t k = 0; k + 1 < p.size(); k += 2)
        line.push_back({xr[0] + (p[k] - frame[0]) / frame[2] * (xr[1] - xr[0]),
                        yr[0] + (1 - (p[k + 1] - frame[1]) / frame[3]) * (yr[1] - yr[0])});
      pc.lines.push_back(line);
    });
    out.push_back(pc);
  });
  return out;
}

// The reference: the task Jacobian straight from the DH table.
struct Reference {
  NumericRobot robot;
  explicit Reference(const std::string& name) : robot(numeric_robot(name)) {}
  Eigen::MatrixXd J(const std::vector<double>& q) const {
    return runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows);
  }
  Eigen::VectorXd sv(const std::vector<double>& q) const {
    return Eigen::JacobiSVD<Eigen::MatrixXd>(J(q)).singularValues();
  }
};

struct Csv {
  std::vector<std::array<double, 3>> rows;
  double min = INFINITY, max = -INFINITY;
};
Csv parse_csv(const std::string& text) {
  Csv c;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    auto v = numbers(line.c_str());
    if (v.size() != 3) continue;
    c.rows.push_back({v[0], v[1], v[2]});
    c.min = std::min(c.min, v[2]);
    c.max = std::max(c.max, v[2]);
  }
  return c;
}

// Checks every vertex of every curve: the reference sigma_r there is below 1e-6 of its largest
// value on the grid, and no larger than at the two neighbouring nodes of the grid line the vertex
// lies on (every marching-squares vertex lies on a grid line).
void expect_curves_on_minimum(const Analysis& a, const plot::PlotResult& r, XMLDocument& doc,
                              const std::string& robot, int rank) {
  Reference ref(robot);
  const plot::View& v = r.view;
  auto sigma = [&](double x, double y) { return ref.sv(v.config(x, y))(rank - 1); };
  double smax = 0;
  for (int j = 0; j < v.ny; j += 3)
    for (int i = 0; i < v.nx; i += 3) smax = std::max(smax, sigma(v.x_at(i), v.y_at(j)));
  ASSERT_GT(smax, 0);
  const double hx = (v.x_hi - v.x_lo) / (v.nx - 1), hy = (v.y_hi - v.y_lo) / (v.ny - 1);
  int checked = 0;
  for (const auto& c : parsed_curves(doc))
    for (const auto& line : c.lines)
      for (const auto& p : line) {
        const double s = sigma(p[0], p[1]);
        EXPECT_LT(s, 1e-6 * smax) << c.cls << " curve at (" << p[0] << ", " << p[1] << ")";
        const double ui = (p[0] - v.x_lo) / hx, vj = (p[1] - v.y_lo) / hy;
        const bool on_x_line = std::fabs(ui - std::round(ui)) < 1e-6,
                   on_y_line = std::fabs(vj - std::round(vj)) < 1e-6;
        EXPECT_TRUE(on_x_line || on_y_line) << "vertex off the grid lines: " << ui << ", " << vj;
        // Along the grid line through the vertex, the measure is at a local minimum there: no
        // larger than at the two nodes around it (up to 1e-9 of the maximum, for a node that lies
        // on another singular curve, as the range ends q = +-pi often do).
        const double slack = 1e-9 * smax;
        if (on_y_line) {
          const double lo = v.x_lo + std::floor(ui) * hx, hi = lo + hx;
          EXPECT_LE(s, sigma(lo, p[1]) + slack);
          EXPECT_LE(s, sigma(std::min(hi, v.x_hi), p[1]) + slack);
        } else {
          const double lo = v.y_lo + std::floor(vj) * hy, hi = lo + hy;
          EXPECT_LE(s, sigma(p[0], lo) + slack);
          EXPECT_LE(s, sigma(p[0], std::min(hi, v.y_hi)) + slack);
        }
        ++checked;
      }
  EXPECT_GT(checked, 0) << "no curve vertices";
  (void)a;
}

std::vector<std::string> classes(XMLDocument& doc) {
  std::vector<std::string> out;
  for (auto& c : parsed_curves(doc)) out.push_back(c.cls);
  return out;
}

void parse(XMLDocument& doc, const std::string& svg) {
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  ASSERT_STREQ(doc.RootElement()->Name(), "svg");
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(PlotSvg, Ur5CurvesLieWhereSigmaMinIsMinimal) {
  Analysis a = analysis_of("ur5");
  const auto r = plot::make_plot(
      a, request(a, "q3", "q5", {{"q1", 0}, {"q2", -M_PI / 2}, {"q4", 0}, {"q6", 0}}));
  XMLDocument doc;
  parse(doc, r.svg);
  const auto cls = classes(doc);
  EXPECT_TRUE(contains(cls, "elbow"));
  EXPECT_TRUE(contains(cls, "wrist"));
  EXPECT_TRUE(contains(cls, "shoulder"));  // at q2 = -90 deg the shoulder factor depends on q3 only
  expect_curves_on_minimum(a, r, doc, "ur5", 6);
  // det J too, from the reference's LU: zero on the curves.
  Reference ref("ur5");
  for (const auto& c : parsed_curves(doc))
    for (const auto& line : c.lines)
      for (const auto& p : line)
        EXPECT_LT(std::fabs(runtime::determinant(ref.J(r.view.config(p[0], p[1])))), 1e-6 * r.max);
}

TEST(PlotSvg, Ur5ImplicitShoulderCurveOverQ2Q3) {
  Analysis a = analysis_of("ur5");
  const auto r = plot::make_plot(
      a, request(a, "q2", "q3", {{"q4", M_PI / 6}, {"q5", M_PI / 3}}, plot::Measure::SigmaMin));
  XMLDocument doc;
  parse(doc, r.svg);
  const auto cls = classes(doc);
  EXPECT_TRUE(contains(cls, "shoulder"));
  EXPECT_TRUE(contains(cls, "elbow"));
  expect_curves_on_minimum(a, r, doc, "ur5", 6);
}

TEST(PlotSvg, Puma560AtanElbowAndShoulder) {
  Analysis a = analysis_of("puma560");
  const auto r = plot::make_plot(a, request(a, "q2", "q3", {{"q5", 0.7}}));
  XMLDocument doc;
  parse(doc, r.svg);
  expect_curves_on_minimum(a, r, doc, "puma560", 6);
}

TEST(PlotSvg, SeedArmRankDropCurves) {
  // det J is identically zero (generic rank 5); sigma_5 is drawn, and the rank drops below 5 on
  // q4 in {0, pi} (a planar 3R arm's elbow): in the (q3, q4) view these are lines.
  Analysis a = analysis_of("seed_rrrrrp");
  ASSERT_TRUE(a.identically_singular);
  const auto r = plot::make_plot(a, request(a, "q3", "q4"));
  EXPECT_EQ(r.measure, plot::Measure::SigmaMin);
  EXPECT_EQ(r.rank, 5);
  XMLDocument doc;
  parse(doc, r.svg);
  ASSERT_FALSE(parsed_curves(doc).empty());
  expect_curves_on_minimum(a, r, doc, "seed_rrrrrp", 5);
  // The paper's (q3, q5) view at q4 = 0 lies inside the rank-drop set: the picture says so.
  auto req2 = request(a, "q3", "q5", {{"q4", 0}});
  const auto r2 = plot::make_plot(a, req2);
  ASSERT_EQ(r2.curves.size(), 1u);
  EXPECT_TRUE(r2.curves[0].everywhere);
  EXPECT_TRUE(r2.singular_view);
  for (double s : r2.grid.v) EXPECT_LT(s, 1e-9);
  XMLDocument doc2;
  parse(doc2, r2.svg);
  EXPECT_NE(r2.svg.find("the whole view is singular"), std::string::npos);
  // At q4 = 30 deg it does not, and sigma_5 is bounded away from zero.
  const auto r3 = plot::make_plot(a, request(a, "q3", "q5", {{"q4", M_PI / 6}}));
  EXPECT_TRUE(r3.curves.empty());
  EXPECT_GT(r3.min, 1e-3);
  // Left unset, q4 is moved off the rank-drop set by itself, and the picture says so.
  const auto r4 = plot::make_plot(a, request(a, "q3", "q5"));
  EXPECT_FALSE(r4.singular_view);
  EXPECT_DOUBLE_EQ(r4.view.q[3], M_PI / 6);
  EXPECT_DOUBLE_EQ(r4.view.q[0], 0);
  EXPECT_NE(r4.moved_note.find("q4"), std::string::npos) << r4.moved_note;
}

TEST(PlotSvg, SeedRrrrrrNeedsTwoConditions) {
  // Rank 4 generically; it drops where s4 = s5 = 0. With q5 = 0 fixed, q4 in {0, pi} are lines.
  Analysis a = analysis_of("seed_rrrrrr");
  const auto r = plot::make_plot(a, request(a, "q3", "q4", {{"q5", 0}}));
  EXPECT_EQ(r.rank, 4);
  XMLDocument doc;
  parse(doc, r.svg);
  expect_curves_on_minimum(a, r, doc, "seed_rrrrrr", 4);
  const auto r2 = plot::make_plot(a, request(a, "q3", "q4", {{"q5", 0.4}}));
  EXPECT_TRUE(r2.curves.empty());
}

TEST(PlotSvg, NonSquareIiwaAndPrismaticStanford) {
  Analysis iiwa = analysis_of("iiwa7");
  EXPECT_THROW(plot::make_plot(iiwa, request(iiwa, "q2", "q4", {}, plot::Measure::Det, 40)),
               plot::PlotError);
  const auto r = plot::make_plot(
      iiwa, request(iiwa, "q2", "q4", {{"q3", 0}, {"q5", 0}, {"q6", 0.5}}, std::nullopt, 60));
  EXPECT_EQ(r.measure, plot::Measure::SigmaMin);
  XMLDocument doc;
  parse(doc, r.svg);
  if (!parsed_curves(doc).empty()) expect_curves_on_minimum(iiwa, r, doc, "iiwa7", 6);

  Analysis st = analysis_of("stanford");
  const auto r2 = plot::make_plot(st, request(st, "q2", "q3", {{"q5", 0.5}}));
  XMLDocument doc2;
  parse(doc2, r2.svg);
  EXPECT_NE(r2.svg.find("q3 (m)"), std::string::npos);  // prismatic axis in metres
  expect_curves_on_minimum(st, r2, doc2, "stanford", 6);
}

TEST(PlotSvg, ColourBarRangeIsTheGridMinAndMax) {
  Analysis a = analysis_of("ur5");
  Reference ref("ur5");
  for (plot::Measure m : {plot::Measure::Det, plot::Measure::AbsDet, plot::Measure::SigmaMin,
                          plot::Measure::Manipulability, plot::Measure::Condition}) {
    const auto r = plot::make_plot(a, request(a, "q2", "q3", {{"q5", 0.8}}, m, 41));
    XMLDocument doc;
    parse(doc, r.svg);
    XMLElement* cb = by_id(doc, "colorbar");
    ASSERT_NE(cb, nullptr);
    const Csv csv = parse_csv(r.csv);
    ASSERT_EQ(csv.rows.size(), 41u * 41u);
    EXPECT_DOUBLE_EQ(cb->DoubleAttribute("data-min"), csv.min) << plot::measure_name(m);
    EXPECT_DOUBLE_EQ(cb->DoubleAttribute("data-max"), csv.max) << plot::measure_name(m);
    // The bar's end labels print the same numbers.
    std::string min_text, max_text;
    for_each_element(cb->FirstChildElement(), [&](XMLElement* e) {
      const char* c = e->Attribute("class");
      if (c && std::string(c) == "cb-min") min_text = e->GetText();
      if (c && std::string(c) == "cb-max") max_text = e->GetText();
    });
    EXPECT_EQ(min_text, plot::format_number(csv.min, 4));
    EXPECT_EQ(max_text, plot::format_number(csv.max, 4));
    // And the grid values are the measure: against the reference at every 7th node.
    for (size_t k = 0; k < csv.rows.size(); k += 7) {
      const auto& row = csv.rows[k];
      const auto q = r.view.config(row[0], row[1]);
      const Eigen::MatrixXd J = ref.J(q);
      const Eigen::VectorXd s = ref.sv(q);
      double want = 0;
      switch (m) {
        case plot::Measure::Det:
          want = runtime::determinant(J);
          break;
        case plot::Measure::AbsDet:
          want = std::fabs(runtime::determinant(J));
          break;
        case plot::Measure::SigmaMin:
          want = s(5);
          break;
        case plot::Measure::Manipulability:
          want = s.prod();
          break;
        case plot::Measure::Condition:
          want = std::min(1e15, s(0) / s(5));
          break;
      }
      const double tol =
          m == plot::Measure::Condition ? 1e-6 * want : 1e-9 * std::max(1e-3, std::fabs(r.max));
      EXPECT_NEAR(row[2], want, tol) << plot::measure_name(m) << " at " << row[0] << ", " << row[1];
    }
  }
}

// The zlib stream's bytes through zlib's inflate, which checks the stream's Adler-32 too.
std::string inflate_zlib(const std::string& z) {
  z_stream st{};
  if (inflateInit(&st) != Z_OK) throw std::runtime_error("inflateInit failed");
  st.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(z.data()));
  st.avail_in = static_cast<uInt>(z.size());
  std::string out;
  std::vector<char> buf(1 << 16);
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    st.next_out = reinterpret_cast<Bytef*>(buf.data());
    st.avail_out = static_cast<uInt>(buf.size());
    rc = inflate(&st, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      inflateEnd(&st);
      throw std::runtime_error("not a valid zlib stream (inflate: " + std::to_string(rc) + ")");
    }
    out.append(buf.data(), buf.size() - st.avail_out);
  }
  const bool trailing = st.avail_in != 0;
  inflateEnd(&st);
  if (trailing) throw std::runtime_error("bytes after the end of the zlib stream");
  return out;
}

std::string base64_decode(const std::string& s) {
  std::string out;
  uint32_t acc = 0;
  int n = 0;
  for (char c : s) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      continue;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    n += 6;
    if (n >= 8) {
      n -= 8;
      out.push_back(static_cast<char>((acc >> n) & 0xff));
    }
  }
  return out;
}

uint32_t be32(const std::string& s, size_t at) {
  return (static_cast<uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<unsigned char>(s[at + 1]) << 16) |
         (static_cast<unsigned char>(s[at + 2]) << 8) | static_cast<unsigned char>(s[at + 3]);
}

// PNG (8-bit RGB, as written by encode_png_rgb) to width, height and pixels.
std::vector<uint8_t> decode_png(const std::string& png, int& w, int& h) {
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat;
  for (size_t at = 8; at + 12 <= png.size();) {
    const uint32_t len = be32(png, at);
    const std::string type = png.substr(at + 4, 4);
    const std::string body = png.substr(at + 4, 4 + len);
    EXPECT_EQ(be32(png, at + 8 + len), crc32(0L, reinterpret_cast<const Bytef*>(body.data()),
                                             static_cast<uInt>(body.size())))
        << type << " chunk CRC";
    if (type == "IHDR")
      w = static_cast<int>(be32(png, at + 8)), h = static_cast<int>(be32(png, at + 12));
    if (type == "IDAT") idat += png.substr(at + 8, len);
    at += 12 + len;
  }
  const std::string raw = inflate_zlib(idat);
  const size_t stride = static_cast<size_t>(w) * 3;
  EXPECT_EQ(raw.size(), (stride + 1) * h);
  std::vector<uint8_t> px(stride * h);
  for (int y = 0; y < h; ++y) {
    const int type = static_cast<unsigned char>(raw[y * (stride + 1)]);
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= 3 ? px[y * stride + x - 3] : 0, b = y > 0 ? px[(y - 1) * stride + x] : 0,
                c = (x >= 3 && y > 0) ? px[(y - 1) * stride + x - 3] : 0;
      int pred = 0;
      if (type == 1)
        pred = a;
      else if (type == 2)
        pred = b;
      else if (type == 3)
        pred = (a + b) / 2;
      else if (type == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      }
      px[y * stride + x] =
          static_cast<uint8_t>(static_cast<unsigned char>(raw[y * (stride + 1) + 1 + x]) + pred);
    }
  }
  return px;
}

TEST(PlotSvg, HeatmapPixelsAreTheColourMapOfTheGrid) {
  Analysis a = analysis_of("ur5");
  for (plot::Measure m : {plot::Measure::Det, plot::Measure::SigmaMin, plot::Measure::Condition}) {
    const auto r = plot::make_plot(a, request(a, "q3", "q5", {{"q2", -M_PI / 2}}, m, 57));
    XMLDocument doc;
    parse(doc, r.svg);
    XMLElement* img = by_id(doc, "heatmap");
    ASSERT_NE(img, nullptr);
    const std::string href = img->Attribute("xlink:href");
    const std::string prefix = "data:image/png;base64,";
    ASSERT_EQ(href.rfind(prefix, 0), 0u);
    int w = 0, h = 0;
    const auto px = decode_png(base64_decode(href.substr(prefix.size())), w, h);
    ASSERT_EQ(w, 57);
    ASSERT_EQ(h, 57);
    const auto scale = plot::colour_scale(m, r.min, r.max);
    for (int row = 0; row < h; ++row)
      for (int i = 0; i < w; ++i) {
        const auto c = scale.colour(r.grid.at(i, h - 1 - row));  // top row is the largest y
        const uint8_t* p = &px[(static_cast<size_t>(row) * w + i) * 3];
        ASSERT_EQ(p[0], c.r);
        ASSERT_EQ(p[1], c.g);
        ASSERT_EQ(p[2], c.b);
      }
  }
  // The writer's deflate on awkward input (long runs, no repeats, empty), and it compresses.
  for (const std::string& s :
       {std::string(100000, 'a'), std::string("abcabcabcabcabcxyz"), std::string()}) {
    EXPECT_EQ(inflate_zlib(plot::zlib_compress(s)), s);
  }
  EXPECT_LT(plot::zlib_compress(std::string(100000, 'a')).size(), 1000u);
}

TEST(PlotSvg, SelfContainedValidXmlForEveryMeasureAndStyle) {
  Analysis a = analysis_of("puma560");
  for (plot::Measure m : {plot::Measure::Det, plot::Measure::AbsDet, plot::Measure::SigmaMin,
                          plot::Measure::Manipulability, plot::Measure::Condition})
    for (plot::Style st : {plot::Style::Heatmap, plot::Style::Contour, plot::Style::Both}) {
      auto req = request(a, "q2", "q3", {{"q5", 0.6}}, m,
                         48);  // q5 = 0 would make the whole view singular
      req.style = st;
      const auto r = plot::make_plot(a, req);
      XMLDocument doc;
      parse(doc, r.svg);
      int images = 0, contours = 0;
      for_each_element(doc.RootElement(), [&](XMLElement* e) {
        const std::string name = e->Name();
        EXPECT_NE(name, "script");
        EXPECT_NE(name, "foreignObject");
        for (const char* attr : {"href", "xlink:href"}) {
          const char* h = e->Attribute(attr);
          if (h) {
            EXPECT_TRUE(std::string(h).rfind("data:", 0) == 0 || h[0] == '#') << h;
          }
        }
        for (const tinyxml2::XMLAttribute* at = e->FirstAttribute(); at; at = at->Next()) {
          const std::string v = at->Value();
          if (v.find("url(") != std::string::npos) {
            EXPECT_EQ(v.find("url(#"), v.find("url(")) << v;
          }
          EXPECT_NE(std::string(at->Name()).rfind("on", 0), 0u)
              << "event handler attribute " << at->Name();
        }
        if (name == "image") ++images;
        if (name == "g" && e->Attribute("class") && std::string(e->Attribute("class")) == "contour")
          ++contours;
        if (name == "style") {
          EXPECT_EQ(std::string(e->GetText() ? e->GetText() : "").find("@"), std::string::npos);
        }
      });
      EXPECT_EQ(images, st == plot::Style::Contour ? 0 : 1);
      if (st != plot::Style::Heatmap) {
        EXPECT_GT(contours, 0);
      }
      // Title names the robot, the measure and the fixed joints; axes in degrees.
      const std::string title = by_id(doc, "title")->GetText();
      EXPECT_NE(title.find("puma560"), std::string::npos);
      EXPECT_NE(std::string(by_id(doc, "subtitle")->GetText()).find("q1 = 0°"), std::string::npos);
      EXPECT_NE(std::string(by_id(doc, "x-label")->GetText()).find("q2 (deg)"), std::string::npos);
    }
}

TEST(PlotSvg, DetRefusedWhereDetIsIdenticallyZero) {
  Analysis a = analysis_of("seed_rrrrrp");
  for (plot::Measure m : {plot::Measure::Det, plot::Measure::AbsDet}) {
    try {
      plot::make_plot(a, request(a, "q3", "q5", {}, m, 20));
      FAIL() << "det accepted";
    } catch (const plot::PlotError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("identically zero"), std::string::npos) << msg;
      EXPECT_NE(msg.find("sigma_min"), std::string::npos) << msg;
      EXPECT_NE(msg.find("manipulability"), std::string::npos) << msg;
    }
  }
}

TEST(PlotSvg, JointValuesAndNames) {
  using plot::parse_joint_value;
  const auto R = JointType::Revolute, P = JointType::Prismatic;
  EXPECT_DOUBLE_EQ(parse_joint_value("-90deg", R, "t"), -M_PI / 2);
  EXPECT_DOUBLE_EQ(parse_joint_value("45 deg", R, "t"), M_PI / 4);
  EXPECT_DOUBLE_EQ(parse_joint_value("pi/2", R, "t"), M_PI / 2);
  EXPECT_DOUBLE_EQ(parse_joint_value("-3pi/4", R, "t"), -3 * M_PI / 4);
  EXPECT_DOUBLE_EQ(parse_joint_value("2*pi/3", R, "t"), 2 * M_PI / 3);
  EXPECT_DOUBLE_EQ(parse_joint_value("-pi", R, "t"), -M_PI);
  EXPECT_DOUBLE_EQ(parse_joint_value("0.25", R, "t"), 0.25);
  EXPECT_DOUBLE_EQ(parse_joint_value("100mm", P, "t"), 0.1);
  EXPECT_DOUBLE_EQ(parse_joint_value("0.3m", P, "t"), 0.3);
  for (const char* bad : {"", "abc", "90degs", "pi/0", "1.2.3"})
    EXPECT_THROW(parse_joint_value(bad, R, "t"), plot::PlotError) << bad;
  EXPECT_THROW(parse_joint_value("90deg", P, "t"), plot::PlotError);
  const ArmModel ur5 = dh_arm_model(parse_robot_spec_file(robot_path("ur5")));
  EXPECT_EQ(plot::find_joint(ur5, "q4", "--x"), 3);
  try {
    plot::find_joint(ur5, "q7", "--x");
    FAIL();
  } catch (const plot::PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("q1, q2, q3, q4, q5, q6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--x"), std::string::npos);
  }
}

TEST(PlotSvg, AnalysisPlotPairs) {
  auto names = [](Analysis& a) {
    std::vector<std::string> out;
    for (auto [x, y] : analysis_plot_pairs(a))
      out.push_back(a.model.joints[x].name + "," + a.model.joints[y].name);
    return out;
  };
  Analysis seed = analysis_of("seed_rrrrrp");
  const auto sp = names(seed);
  EXPECT_TRUE(contains(sp, "q3,q5")) << ::testing::PrintToString(sp);  // the paper's two views
  EXPECT_TRUE(contains(sp, "q3,q4")) << ::testing::PrintToString(sp);
  EXPECT_FALSE(contains(sp, "q1,q2"));  // q1 and q2 only turn the whole arm
  Analysis ur5 = analysis_of("ur5");
  const auto up = names(ur5);
  for (const char* p : {"q2,q3", "q2,q4", "q3,q4", "q3,q5"}) EXPECT_TRUE(contains(up, p)) << p;
}

TEST(PlotSvg, FourHundredSquaredIsFast) {
  Analysis a = analysis_of("ur5");
  for (plot::Measure m : {plot::Measure::Det, plot::Measure::SigmaMin}) {
    auto req = request(a, "q3", "q5", {{"q2", -M_PI / 2}}, m, 400);
    req.csv = false;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = plot::make_plot(a, req);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("400 x 400 %s plot of ur5: %.3f s (grid %.3f s)\n", plot::measure_name(m).c_str(),
                s, r.timings[1].second);
    EXPECT_LT(s,
              10.0);  // the figure is ~0.1-0.4 s; only a gross regression fails on a loaded machine
  }
}

}  // namespace
}  // namespace kinegen::test
