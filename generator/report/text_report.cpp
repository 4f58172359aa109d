// Text and Markdown reports: the same content, two layouts.
#include <algorithm>
#include <cstdio>

#include "ik/ik_method.hpp"
#include "report/report.hpp"
#include "report/solution_text.hpp"
#include "report/text_layout.hpp"
#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/second_order.hpp"
#include "symbolic/velocity.hpp"

namespace kinegen::report_detail {

namespace {

std::string entry(const Analysis& a, const ex& e) {
  return print_polynomial(*a.ring, rewrite_angle_sums(*a.ring, e), Notation::Text);
}

void print_transform(const Analysis& a, TextPage& o, const Transform& T) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      o.code("T[" + std::to_string(r + 1) + "," + std::to_string(c + 1) +
             "] = " + entry(a, c < 3 ? T.R[r][c] : T.p[r]));
  o.code("T[4,1..4] = 0 0 0 1");
}

// Factors longer than this are named (F2 for the second): the table keeps room for the condition.
constexpr size_t kInlineFactor = 40;

std::vector<std::string> factor_names(const Ring& ring, const std::vector<SingularCondition>& cs) {
  std::vector<std::string> names;
  for (size_t i = 0; i < cs.size(); ++i) {
    const bool is_long =
        print_factor(ring, cs[i].display, cs[i].factor.power, Notation::Text).size() >
        kInlineFactor;
    names.push_back(is_long ? "F" + std::to_string(i + 1) : "");
  }
  return names;
}

std::string factor_text(const Ring& ring, const SingularCondition& c, const std::string& name) {
  if (name.empty()) return print_factor(ring, c.display, c.factor.power, Notation::Text);
  return c.factor.power == 1 ? name : name + "^" + std::to_string(c.factor.power);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

// A URDF arm's chain in a few lines: what was folded, renamed, snapped, left out.
void imported_chain(TextPage& o, const ImportedChain& c, bool md) {
  const std::string b = md ? "- " : "";
  if (!c.climbed.empty()) o.line(b + "climbed (fixed, upward): " + joined(c.climbed));
  o.line(b + "fixed joints folded: " + joined(c.folded_fixed));
  if (!c.mimic.empty()) o.line(b + "mimic joints: " + joined(c.mimic));
  std::vector<std::string> names;
  for (const auto& [from, to] : c.names) names.push_back(from + " -> " + to);
  if (!names.empty()) o.line(b + "renamed: " + joined(names));
  o.line(b + "off the chain: " + std::to_string(c.ignored_joints.size()) + " joints, " +
         std::to_string(c.ignored_links.size()) + " links (--format json lists them)");
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g", c.snap_tolerance);
  o.line(b + "snapped (--snap " + tol + "): " + std::to_string(c.snapped.size()) + " value" +
         (c.snapped.size() == 1 ? "" : "s"));
  for (const auto& s : c.snapped) {
    char d[32];
    std::snprintf(d, sizeof d, "%.2g", s.difference);
    o.line("    line " + std::to_string(s.pos.line) + ": " + s.element + " " + s.written + " -> " +
           s.exact + " (" + d + ")");
  }
  for (const auto& s : c.near_misses)
    o.line(b + "not snapped: line " + std::to_string(s.pos.line) + ": " + s.element + " " +
           s.written + " is near " + s.exact + "; --snap " + s.snap_option + " would snap it");
}

// J-dot entry by entry, or only its size where printing it would bury the rest of the report.
void second_order_section(const Analysis& a, TextPage& o) {
  constexpr size_t kMaxPrintedTerms = 1500;
  o.heading("Second order: J-dot = dJ/dt (base frame, tool origin; qi' = dqi/dt)");
  const SymMatrix Jd = base_jacobian_dot(*a.ring, a.chain);
  const size_t terms = term_count(Jd);
  size_t largest = 0;
  for (const auto& row : Jd)
    for (const auto& e : row) largest = std::max(largest, term_count(e));
  const int n = a.model.dof();
  o.line("6 x " + std::to_string(n) + ", linear in the rates: " + std::to_string(terms) +
         " terms in normal form, at most " + std::to_string(largest) +
         " in one entry (equals the sum over k of dJ/dqk * qk', checked exactly by the tests; "
         "generated as jacobian_dot(), jacobian_dot_qd() and jacobian_hessian())");
  if (terms > kMaxPrintedTerms) {
    o.line("not printed: more than " + std::to_string(kMaxPrintedTerms) + " terms");
    return;
  }
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < 6; ++r)
      o.code(std::string("Jdot[") + kTaskRowNames[r] + "," + std::to_string(c + 1) +
             "] = " + entry(a, Jd[r][c]));
}

}  // namespace

std::string render_text(const Analysis& a, bool md, const ReportOptions& opt) {
  TextPage o{md, {}};
  Ring& ring = *a.ring;
  const int n = a.model.dof();
  o.line(std::string(md ? "# " : "") + "kinegen analysis: " + a.model.name);
  if (!md) o.line(std::string(("kinegen analysis: " + a.model.name).size(), '='));
  o.line("");
  o.line(std::string(md ? "- " : "") + "spec: " + a.model.file);
  o.line(std::string(md ? "- " : "") + "convention: " +
         (a.model.imported ? "URDF chain " + a.model.imported->base + " -> " + a.model.imported->tip
          : (!a.model.dh || a.model.dh->convention == Convention::Standard)
              ? std::string("standard DH")
              : std::string("modified DH (Craig)")) +
         ", " + std::to_string(n) + " joints (" + joint_types(a) + ")");
  if (a.model.imported) imported_chain(o, *a.model.imported, md);
  o.line(std::string(md ? "- " : "") + "task rows: " + task_row_list(a, " ") + " (" +
         std::to_string(a.model.task_rows.size()) + " x " + std::to_string(n) +
         (a.square ? ", square)" : ", not square)"));
  o.line(std::string(md ? "- " : "") + "generic rank: " + std::to_string(a.generic_rank) +
         " (exact, at random rational configurations)");
  o.line(std::string(md ? "- " : "") +
         "notation: ci = cos(qi), sij = sin(qi + qj), parameters at their names");

  o.heading("Forward kinematics");
  const size_t first = opt.all_frames ? 0 : a.frames.size() - 1;
  for (size_t i = first; i < a.frames.size(); ++i) {
    o.line("T_0^" + std::to_string(i + 1) + ":");
    print_transform(a, o, a.frames[i]);
  }

  if (opt.velocities) {
    o.heading("Velocity propagation (each link's velocity in its own frame; qi' = dqi/dt)");
    VelocityPropagation vp = propagate_velocities(ring, a.chain);
    static const char* axis[3] = {"x", "y", "z"};
    for (size_t i = 0; i < vp.links.size(); ++i) {
      const std::string f = std::to_string(i + 1);
      for (int k = 0; k < 3; ++k)
        o.code("w" + f + "_" + axis[k] + " = " + entry(a, vp.links[i].omega[k]));
      for (int k = 0; k < 3; ++k)
        o.code("v" + f + "_" + axis[k] + " = " + entry(a, vp.links[i].v[k]));
    }
    o.line(
        "tool twist in the base frame (equals J * q', checked exactly in normal form by the "
        "tests):");
    for (int r = 0; r < 6; ++r)
      o.code(std::string(kTaskRowNames[r]) + " = " + entry(a, vp.tool_twist[r]));
  }

  o.heading("Geometric Jacobian (base frame, tool origin; rows vx vy vz wx wy wz)");
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < 6; ++r)
      o.code(std::string("J[") + kTaskRowNames[r] + "," + std::to_string(c + 1) +
             "] = " + entry(a, a.jacobian[r][c]));
  if (opt.second_order) second_order_section(a, o);

  if (!a.square) {
    o.heading("Determinant");
    o.line("The task Jacobian is " + std::to_string(a.model.task_rows.size()) + " x " +
           std::to_string(n) + ": it has no determinant. Generic rank " +
           std::to_string(a.generic_rank) + ".");
  } else if (a.identically_singular) {
    o.heading("Determinant");
    o.line("det J = 0 identically: J is singular at EVERY configuration (generic rank " +
           std::to_string(a.generic_rank) + " < " + std::to_string(n) + ").");
    o.line("A factored determinant would be meaningless here. Why:");
    for (auto& s : a.structure) o.line((md ? "- " : "  - ") + s);
  } else {
    o.heading("Determinant");
    o.line("computed in " + a.pose_name(a.det_frame.frame) + " about the origin of " +
           a.pose_name(a.det_frame.point) + " (" + std::to_string(a.det_frame.terms) +
           " terms in J there; det J does not change with the frame or the reference point)");
    // A long factor is written once, under its name, and the product and the table use the name.
    const std::vector<std::string> names = factor_names(ring, a.conditions);
    std::string product = a.factorization.sign < 0 ? "-" : "";
    for (size_t i = 0; i < a.conditions.size(); ++i)
      product += (i ? "*" : "") + factor_text(ring, a.conditions[i], names[i]);
    if (a.conditions.empty()) product += "1";
    o.code("det J = " + product);
    for (size_t i = 0; i < a.conditions.size(); ++i)
      if (!names[i].empty())
        o.code(names[i] + " = " + print_polynomial(ring, a.conditions[i].display, Notation::Text));
    o.line(a.factorization.fell_back
               ? "warning: the half-angle factorisation did not split det J; it is shown whole"
               : "verified: the product of the factors equals det J in normal form");

    o.heading("Singularities");
    std::vector<std::vector<std::string>> t;
    for (size_t i = 0; i < a.conditions.size(); ++i) {
      const auto& c = a.conditions[i];
      t.push_back({std::to_string(i + 1), factor_text(ring, c, names[i]),
                   solution_statement(ring, c.solution, names[i]).text + limits_suffix(c.limits),
                   to_string(c.cls)});
    }
    o.table({"#", "factor", "singular when", "class"}, t);
    o.line("");
    o.line("classes: " + a.roles.describe(ring));
    o.heading("Sample singular configurations");
    std::vector<std::vector<std::string>> st;
    for (size_t ci = 0; ci < a.conditions.size(); ++ci) {
      const auto& c = a.conditions[ci];
      if (c.sample.empty()) continue;
      // A configuration outside the limits is no sample the arm can reach: said, not printed.
      if (!limits_note(c.limits).empty()) {
        st.push_back({std::to_string(ci + 1), "none: " + limits_note(c.limits), "-"});
        continue;
      }
      std::string q;
      for (size_t i = 0; i < c.sample.size(); ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6f", c.sample[i]);
        q += (i ? " " : "") + std::string(buf);
      }
      char sm[32];
      std::snprintf(sm, sizeof sm, "%.1e", sigma_min_at(a, c.sample));
      st.push_back({std::to_string(ci + 1), "q = [" + q + "]", sm});
    }
    o.table({"#", "configuration", "sigma_min(J)"}, st);
  }
  if (!a.structure.empty() && !a.identically_singular) {
    o.heading("Structure");
    for (auto& s : a.structure) o.line((md ? "- " : "  - ") + s);
  }
  const std::string bullet = md ? "- " : "  - ";
  auto product = [&](const RingFactorization& f, const std::vector<SingularCondition>& cs) {
    std::vector<RingFactor> shown;
    for (auto& c : cs) shown.push_back({c.display, c.factor.power});
    return print_product(ring, f.sign, shown, Notation::Text);
  };
  if (a.blocks) {
    o.heading("Block determinants");
    o.line(
        std::string(a.blocks->spherical_wrist ? "spherical wrist: " : "not a spherical wrist: ") +
        a.blocks->wrist_reason + ".");
    o.line("blocks of J in " + a.pose_name(a.blocks->frame) + " about the origin of " +
           a.pose_name(a.blocks->point) +
           " (J11: linear rows x joints 1-3; J22: angular rows x joints 4-6):");
    o.code("det J11 = " + product(a.blocks->det_J11, a.blocks->J11_conditions));
    o.code("det J22 = " + product(a.blocks->det_J22, a.blocks->J22_conditions));
    o.line(
        a.blocks->product_equals_det
            ? (a.blocks->spherical_wrist ? "det J = det J11 * det J22: arm singularities (J11) "
                                           "times wrist singularities (J22)"
                                         : "det J11 * det J22 equals det J here")
            : "det J11 * det J22 is not det J here (J is not block triangular about this point)");
  }
  {
    const IkMethod ik = derive_ik(*a.ring, a.chain, a.model);
    o.heading("Inverse kinematics");
    o.line(ik.family == IkMethod::Family::None
               ? "no closed form: " + ik.reason + "."
               : std::string(ik.family == IkMethod::Family::General6R ? "analytic ("
                                                                      : "closed form (") +
                     to_string(ik.family) + "), at most " + std::to_string(ik.max_solutions) +
                     " solutions; `kinegen generate` emits "
                     "inverse(): " +
                     ik.method + ".");
    if (ik.free_joint >= 0 && ik.family != IkMethod::Family::None)
      o.line("free joint " + a.model.joints[ik.free_joint].name + ": " + ik.free_choice +
             "; inverse(T, free, p, q) takes its value (ik_free_joints in the header).");
  }
  if (a.rank_drop) {
    const RankAnalysis& r = *a.rank_drop;
    o.heading("Rank");
    std::string rows, cols;
    for (int i : r.witness.rows)
      rows += std::string(rows.empty() ? "" : " ") +
              kTaskRowNames[a.model.task_rows.size() == 6 ? i : a.model.task_rows[i]];
    for (int i : r.witness.cols) cols += (cols.empty() ? "" : " ") + a.model.joints[i].name;
    o.line("generic rank " + std::to_string(r.rank) + ", proven exactly: the " +
           std::to_string(r.rank) + "x" + std::to_string(r.rank) + " minor on rows [" + rows +
           "] and joints [" + cols + "] is nonzero at a rational configuration, and J has rank " +
           std::to_string(r.rank) + " there (" + std::to_string(r.nonzero_minors) + " of the " +
           std::to_string(r.minors) + " minors of that size are not identically zero).");
    for (auto& m : r.null_motion) o.line(bullet + m);
    if (!r.locked_note.empty()) {
      o.heading("Locked-joint determinants (6x6 sub-arms)");
      o.line(r.locked_note + ".");
    }
    if (!r.locked.empty()) {
      o.heading("Locked-joint determinants (6x6 sub-arms)");
      o.line(
          "lock joint k and the remaining six joints form a square arm; its det is the 6x6 minor "
          "without column k:");
      for (const auto& lj : r.locked) {
        std::vector<SingularCondition> cs = lj.conditions;
        o.code("lock " + a.model.joints[lj.joint].name + ": det = " + product(lj.det, cs));
      }
    }
    o.heading("Where the rank drops below " + std::to_string(r.rank));
    if (r.common_factors.empty())
      o.line("the " + std::to_string(r.rank) + "x" + std::to_string(r.rank) +
             " minors share no factor: no rank-drop surface; the rank drops only on sets of "
             "codimension >= 2.");
    std::vector<std::vector<std::string>> t;
    int k = 1;
    for (const auto& d : r.drops) {
      std::string cond;
      for (const auto& c : drop_conditions(*a.ring, d))
        cond += (cond.empty() ? "" : " and ") + c.text;
      cond += limits_suffix(d.limits);
      t.push_back({std::to_string(k++), cond, std::to_string(d.rank), d.cls, d.source});
    }
    if (!t.empty()) o.table({"#", "rank drops where", "rank", "class", "found by"}, t);
    o.line("");
    o.line("search: " + r.search_statement + ".");
  }
  bool any_limits = false;
  for (const auto& j : a.model.joints) any_limits |= j.limits.has_value();
  if (any_limits) {
    o.heading("Joint limits (workspace boundary, not factors of det J)");
    for (const auto& j : a.model.joints)
      if (j.limits)
        o.line(bullet + j.name + " = " + fmt_double(j.limits->first) + " or " + j.name + " = " +
               fmt_double(j.limits->second) + (j.type == JointType::Prismatic ? " m" : " rad") +
               ": boundary");
  }
  return o.s;
}

}  // namespace kinegen::report_detail
