#include "report/report.hpp"
#include "report/solution_text.hpp"
#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"

namespace kinegen::report_detail {

namespace {
std::string tex_escape(const std::string& s) {
  std::string o;
  for (char c : s)
    o += (c == '_' || c == '&' || c == '%' || c == '#') ? std::string("\\") + c : std::string(1, c);
  return o;
}
}  // namespace

std::string render_latex(const Analysis& a, const ReportOptions& opt) {
  Ring& ring = *a.ring;
  auto tex = [&](const ex& e) {
    return print_polynomial(ring, rewrite_angle_sums(ring, e), Notation::Latex);
  };
  std::string s;
  s += "% kinegen analysis of " + a.model.name + " (" + a.model.file + ")\n";
  s += "\\section*{Kinematics of \\texttt{" + tex_escape(a.model.name) + "}}\n";
  const size_t first = opt.all_frames ? 0 : a.frames.size() - 1;
  for (size_t i = first; i < a.frames.size(); ++i) {
    s += "\\[ T_0^{" + std::to_string(i + 1) + "} = \\begin{bmatrix}\n";
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        s += (c ? " & " : "") + tex(c < 3 ? a.frames[i].R[r][c] : a.frames[i].p[r]);
      s += " \\\\\n";
    }
    s += "0 & 0 & 0 & 1\n\\end{bmatrix} \\]\n";
  }
  s += "\\[ J = \\begin{bmatrix}\n";
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < a.model.dof(); ++c) s += (c ? " & " : "") + tex(a.jacobian[r][c]);
    s += " \\\\\n";
  }
  s += "\\end{bmatrix} \\]\n";
  if (!a.square) {
    s += "The task Jacobian is not square; its generic rank is " + std::to_string(a.generic_rank) +
         ".\n";
  } else if (a.identically_singular) {
    s += "$\\det J \\equiv 0$: the Jacobian is singular at every configuration (generic rank " +
         std::to_string(a.generic_rank) + ").\n\\begin{itemize}\n";
    for (auto& x : a.structure) s += "\\item " + tex_escape(x) + "\n";
    s += "\\end{itemize}\n";
  } else {
    std::vector<RingFactor> shown;
    for (auto& c : a.conditions) shown.push_back({c.display, c.factor.power});
    s += "\\[ \\det J = " + print_product(ring, a.factorization.sign, shown, Notation::Latex) +
         " \\]\n";
    s += "\\begin{tabular}{lll}\nfactor & singular when & class \\\\ \\hline\n";
    for (auto& c : a.conditions)
      s += "$" + print_factor(ring, c.display, c.factor.power, Notation::Latex) + "$ & $" +
           solution_statement(ring, c.solution).latex + "$" + limits_suffix(c.limits) + " & " +
           to_string(c.cls) + " \\\\\n";
    s += "\\end{tabular}\n";
  }
  auto product = [&](const RingFactorization& f, const std::vector<SingularCondition>& cs) {
    std::vector<RingFactor> shown;
    for (auto& c : cs) shown.push_back({c.display, c.factor.power});
    return print_product(ring, f.sign, shown, Notation::Latex);
  };
  if (a.blocks) {
    s += "\\[ \\det J_{11} = " + product(a.blocks->det_J11, a.blocks->J11_conditions) +
         ", \\qquad \\det J_{22} = " + product(a.blocks->det_J22, a.blocks->J22_conditions) +
         " \\]\n";
    s += tex_escape(std::string(a.blocks->spherical_wrist ? "Spherical wrist: "
                                                          : "Not a spherical wrist: ") +
                    a.blocks->wrist_reason) +
         ".\n";
  }
  if (a.rank_drop) {
    s += "\\paragraph{Rank.} Generic rank " + std::to_string(a.rank_drop->rank) +
         ". The rank drops where:\n\\begin{itemize}\n";
    for (const auto& d : a.rank_drop->drops) {
      std::string c;
      for (const auto& x : drop_conditions(*a.ring, d))
        c += (c.empty() ? "" : " \\wedge ") + x.latex;
      s += "\\item $" + c + "$ (rank " + std::to_string(d.rank) + ")" + limits_suffix(d.limits) +
           "\n";
    }
    s += "\\end{itemize}\n";
    for (const auto& lj : a.rank_drop->locked)
      s += "\\[ \\det J_{\\hat{" + std::to_string(lj.joint + 1) +
           "}} = " + product(lj.det, lj.conditions) + " \\]\n";
  }
  return s;
}

}  // namespace kinegen::report_detail
