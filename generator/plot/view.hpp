// The plane a picture shows: two joints varied over ranges, every other joint fixed. Ring
// polynomials are restricted to it once (every symbol but the two plotted joints' replaced by its
// value, equal monomials merged), so that a 400 x 400 grid costs a few multiplications per term.
#pragma once

#include <array>
#include <vector>

#include "plot/contour.hpp"
#include "symbolic/ring.hpp"

namespace kinegen::plot {

struct View {
  int x = -1, y = -1;                             // joint indices
  std::vector<double> q;                          // the configuration; entries x and y are ignored
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // radians or metres
  int nx = 200, ny = 200;
  double x_at(int i) const { return x_lo + (x_hi - x_lo) * i / (nx - 1); }
  double y_at(int j) const { return y_lo + (y_hi - y_lo) * j / (ny - 1); }
  double x_of(double u) const { return x_lo + (x_hi - x_lo) * u / (nx - 1); }  // fractional index
  double y_of(double v) const { return y_lo + (y_hi - y_lo) * v / (ny - 1); }
  std::vector<double> config(double xv, double yv) const {
    std::vector<double> c = q;
    c[x] = xv;
    c[y] = yv;
    return c;
  }
};

// A polynomial restricted to a view: sum of coeff * X_ix(x) * Y_iy(y) over a shared monomial basis.
struct ViewPoly {
  struct Term {
    double coeff;
    int ix, iy;
  };
  std::vector<Term> terms;
  double scale =
      0;  // sum of |term| at the view's configuration: what "numerically zero" is measured against
  bool numerically_zero() const;  // every merged coefficient below 1e-12 of scale
};

class ViewEvaluator {
 public:
  ViewEvaluator(const Ring& ring, const View& view);
  const View& view() const { return view_; }

  ViewPoly compile(const ex& polynomial);
  double eval(const ViewPoly& p, double xv, double yv) const;  // at any point of the plane
  // Monomial tables at the grid nodes; valid for every polynomial compiled before the call.
  void tabulate();
  double eval_node(const ViewPoly& p, int i, int j) const {
    const double* X = &xtab_[static_cast<size_t>(i) * xmono_.size()];
    const double* Y = &ytab_[static_cast<size_t>(j) * ymono_.size()];
    double s = 0;
    for (const auto& t : p.terms) s += t.coeff * X[t.ix] * Y[t.iy];
    return s;
  }
  bool tabulated() const {
    return xtab_.size() == static_cast<size_t>(view_.nx) * xmono_.size() &&
           ytab_.size() == static_cast<size_t>(view_.ny) * ymono_.size();
  }
  GridValues grid(const ViewPoly& p) const;  // needs tabulate()

 private:
  using Mono =
      std::array<int, 2>;  // exponents of (cos, sin) for a revolute joint, (q, 0) for prismatic
  int mono_index(std::vector<Mono>& basis, Mono m);
  void monomials(int joint, const std::vector<Mono>& basis, double value, double* out) const;

  const Ring& ring_;
  View view_;
  std::map<ex, double, GiNaC::ex_is_less> fixed_;  // every other symbol's value
  std::vector<Mono> xmono_, ymono_;
  std::vector<double> xtab_, ytab_;
};

}  // namespace kinegen::plot
