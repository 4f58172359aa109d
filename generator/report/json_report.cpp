#include "ik/ik_method.hpp"
#include "report/json_writer.hpp"
#include "report/report.hpp"
#include "report/solution_text.hpp"
#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"
#include "version.hpp"

namespace kinegen::report_detail {

namespace {

std::string plain(const Analysis& a, const ex& e) {
  return print_polynomial(*a.ring, rewrite_angle_sums(*a.ring, e), Notation::Plain);
}

const char* solution_kind(SolutionSet::Kind k) {
  switch (k) {
    case SolutionSet::Kind::Never:
      return "never";
    case SolutionSet::Kind::JointValues:
      return "joint_values";
    case SolutionSet::Kind::Implicit:
      return "implicit";
    case SolutionSet::Kind::Always:
      return "always";
  }
  return "";
}

// "within_limits" (true: the sample is inside the joint limits; false: the set is proven to miss
// them; null: no point inside them was found) and "limits_note", only for sets that involve a joint
// with limits.
void limits_keys(JsonWriter& w, LimitsCheck c) {
  if (c == LimitsCheck::NotLimited) return;
  w.key("within_limits");
  if (c == LimitsCheck::NoSampleInside)
    w.null();
  else
    w.value(c == LimitsCheck::Inside);
  w.key("limits_note")
      .value(c == LimitsCheck::Inside ? "the sample is inside the joint limits" : limits_note(c));
}

// Samples inside the joint limits, or where the set involves no joint with limits, are printed.
bool printed_sample(const std::vector<double>& sample, LimitsCheck c) {
  return !sample.empty() && (c == LimitsCheck::NotLimited || c == LimitsCheck::Inside);
}

void doubles(JsonWriter& w, const std::vector<double>& v) {
  w.begin_array();
  for (double x : v) w.number(fmt_double(x));
  w.end_array();
}

std::vector<std::string> names_of(const Analysis& a, const std::vector<int>& idx, bool joints) {
  std::vector<std::string> out;
  for (int i : idx)
    out.push_back(joints ? a.model.joints[i].name
                         : kTaskRowNames[a.model.task_rows.size() == 6 ? i : a.model.task_rows[i]]);
  return out;
}

void strings(JsonWriter& w, const std::vector<std::string>& v) {
  w.begin_array();
  for (const auto& x : v) w.value(x);
  w.end_array();
}

// sign, expr, factors: [{expr, power, class, class_rule, condition, ...}] (inside an object)
void factorization_keys(JsonWriter& w, const Analysis& a, int sign,
                        const std::vector<SingularCondition>& conds) {
  Ring& ring = *a.ring;
  w.key("sign").value(sign);
  std::vector<RingFactor> shown;
  for (auto& c : conds) shown.push_back({c.display, c.factor.power});
  w.key("expr").value(print_product(ring, sign, shown, Notation::Plain));
  w.key("factors").begin_array();
  for (auto& c : conds) {
    w.begin_object();
    w.key("expr").value(print_polynomial(ring, c.display, Notation::Plain));
    w.key("power").value(c.factor.power);
    w.key("class").value(to_string(c.cls));
    w.key("class_rule").value(c.class_rule);
    const Statement st = solution_statement(ring, c.solution);
    w.key("condition").value(st.plain);
    w.key("text").value(print_polynomial(ring, c.display, Notation::Text));
    w.key("latex").value(print_polynomial(ring, c.display, Notation::Latex));
    w.key("solution").begin_object();
    w.key("kind").value(solution_kind(c.solution.kind));
    if (c.solution.joint >= 0) w.key("joint").value(a.model.joints[c.solution.joint].name);
    if (c.solution.kind == SolutionSet::Kind::JointValues) {
      w.key("values");
      doubles(w, c.solution.values);
    }
    w.key("statement").value(st.text);
    w.end_object();
    limits_keys(w, c.limits);
    w.end_object();
  }
  w.end_array();
}

void factorization(JsonWriter& w, const Analysis& a, int sign,
                   const std::vector<SingularCondition>& conds) {
  w.begin_object();
  factorization_keys(w, a, sign, conds);
  w.end_object();
}

void snaps(JsonWriter& w, const std::vector<SnappedValue>& v, bool near) {
  w.begin_array();
  for (const auto& s : v) {
    w.begin_object();
    w.key("element").value(s.element);
    w.key("line").value(s.pos.line);
    w.key("written").value(s.written);
    w.key("exact").value(s.exact);
    w.key("difference").number(fmt_double(s.difference));
    if (near) w.key("snap").value(s.snap_option);
    w.end_object();
  }
  w.end_array();
}

// Where a URDF arm came from: the chain in the tree, the names, every value snapped.
void imported_chain(JsonWriter& w, const ImportedChain& c) {
  w.key("chain").begin_object();
  w.key("base").value(c.base);
  w.key("tip").value(c.tip);
  w.key("robot_name_written").value(c.robot_name_written);
  w.key("climbed_fixed_joints");
  strings(w, c.climbed);
  w.key("folded_fixed_joints");
  strings(w, c.folded_fixed);
  w.key("mimic_joints");
  strings(w, c.mimic);
  w.key("ignored_joints");
  strings(w, c.ignored_joints);
  w.key("ignored_links");
  strings(w, c.ignored_links);
  w.key("names").begin_array();
  for (const auto& [from, to] : c.names)
    w.begin_object().key("urdf").value(from).key("identifier").value(to).end_object();
  w.end_array();
  w.key("snap_tolerance").number(fmt_double(c.snap_tolerance));
  w.end_object();
  w.key("snapped");
  snaps(w, c.snapped, false);
  w.key("snap_near_misses");
  snaps(w, c.near_misses, true);
}

}  // namespace

std::string render_json(const Analysis& a, const ReportOptions& opt) {
  Ring& ring = *a.ring;
  const int n = a.model.dof();
  JsonWriter w;
  w.begin_object();
  w.key("kinegen_version").value(kKinegenVersion);
  w.key("robot").value(a.model.name);
  w.key("spec").value(a.model.file);
  // A URDF arm is described by no DH convention: "urdf" says so.
  w.key("convention")
      .value(a.model.imported                                                  ? "urdf"
             : (!a.model.dh || a.model.dh->convention == Convention::Standard) ? "standard"
                                                                               : "modified");
  w.key("dof").value(n);
  w.key("joints").begin_array();
  for (const auto& j : a.model.joints) {
    w.begin_object();
    w.key("name").value(j.name);
    w.key("type").value(j.type == JointType::Revolute ? "revolute" : "prismatic");
    if (j.limits) {
      w.key("limits");
      doubles(w, {j.limits->first, j.limits->second});
    }
    w.end_object();
  }
  w.end_array();
  w.key("parameters").begin_object();
  for (const auto& p : a.model.parameters) w.key(p.name).number(fmt_double(p.value.to_double()));
  w.end_object();
  w.key("task_rows").begin_array();
  for (int r : a.model.task_rows) w.value(kTaskRowNames[r]);
  w.end_array();
  w.key("square").value(a.square);
  w.key("generic_rank").value(a.generic_rank);
  w.key("identically_singular").value(a.identically_singular);

  w.key("determinant");
  if (!a.square) {
    w.null();
  } else if (a.identically_singular) {
    w.begin_object();
    w.key("sign").value(1);
    w.key("expr").value("0");
    w.key("factors").begin_array().begin_object();
    w.key("expr").value("0");
    w.key("power").value(1);
    w.key("class").value("identically_singular");
    w.key("condition").value("always: J is singular at every configuration");
    w.end_object().end_array();
    w.end_object();
  } else {
    // The determinant object: sign * prod(expr^power) == det J of the task rows.
    w.begin_object();
    factorization_keys(w, a, a.factorization.sign, a.conditions);
    w.key("verified").value(a.factorization.verified);
    w.key("fully_factored").value(!a.factorization.fell_back);
    w.key("frame").value(a.pose_name(a.det_frame.frame));
    w.key("reference_point").value("origin of " + a.pose_name(a.det_frame.point));
    w.end_object();
  }
  w.key("classification_rules").value(a.roles.describe(ring));
  w.key("samples").begin_array();
  if (a.rank_drop)
    for (const auto& d : a.rank_drop->drops) {
      if (!printed_sample(d.sample, d.limits)) continue;
      w.begin_object();
      std::string cond;
      for (const auto& p : d.plain) cond += (cond.empty() ? "" : " = ") + p;
      w.key("condition").value(cond + " = 0");
      w.key("q");
      doubles(w, d.sample);
      w.key("sigma_min").number(fmt_double(sigma_min_at(a, d.sample)));
      w.key("rank").value(numeric_rank_at(a, d.sample));
      w.end_object();
    }
  for (auto& c : a.conditions) {
    if (!printed_sample(c.sample, c.limits)) continue;
    w.begin_object();
    w.key("condition").value(print_polynomial(ring, c.display, Notation::Plain));
    w.key("q");
    doubles(w, c.sample);
    w.key("sigma_min").number(fmt_double(sigma_min_at(a, c.sample)));
    w.end_object();
  }
  w.end_array();
  w.key("structure").begin_array();
  for (auto& s : a.structure) w.value(s);
  w.end_array();

  w.key("rank_drop").begin_array();
  if (a.rank_drop) {
    for (const auto& d : a.rank_drop->drops) {
      w.begin_object();
      w.key("conditions");
      strings(w, d.plain);
      w.key("rank").value(d.rank);
      w.key("rank_exact").value(d.rank_exact);
      if (d.branch_joint >= 0) {  // the values of one joint this row covers, each checked
        w.key("branch_joint").value(a.model.joints[d.branch_joint].name);
        w.key("branch_values");
        doubles(w, d.branch_values);
      }
      w.key("statement");
      std::vector<std::string> st;
      for (const auto& c : drop_conditions(*a.ring, d)) st.push_back(c.text);
      strings(w, st);
      w.key("class").value(d.cls);
      w.key("source").value(d.source);
      limits_keys(w, d.limits);
      w.end_object();
    }
  } else {
    for (const auto& c : a.conditions) {
      if (!a.ring->has_joint_symbols(c.factor.expr) || c.sample.empty()) continue;
      w.begin_object();
      w.key("conditions");
      strings(w, {print_polynomial(ring, c.display, Notation::Plain)});
      w.key("rank").value(numeric_rank_at(a, c.sample));
      w.key("statement");
      strings(w, {solution_statement(ring, c.solution).text});
      w.key("class").value(to_string(c.cls));
      w.key("source").value("factor of det J");
      limits_keys(w, c.limits);
      w.end_object();
    }
  }
  w.end_array();
  if (a.rank_drop) {
    w.key("rank_witness").begin_object();
    w.key("rows");
    strings(w, names_of(a, a.rank_drop->witness.rows, false));
    w.key("columns");
    strings(w, names_of(a, a.rank_drop->witness.cols, true));
    w.key("minors").value(static_cast<int>(a.rank_drop->minors));
    w.key("nonzero_minors").value(static_cast<int>(a.rank_drop->nonzero_minors));
    w.end_object();
    w.key("rank_drop_search").value(a.rank_drop->search_statement);
    w.key("null_space");
    strings(w, a.rank_drop->null_motion);
    w.key("locked_joint_determinants").begin_array();
    for (const auto& lj : a.rank_drop->locked) {
      w.begin_object();
      w.key("locked").value(a.model.joints[lj.joint].name);
      w.key("determinant");
      factorization(w, a, lj.det.sign, lj.conditions);
      w.end_object();
    }
    w.end_array();
    // Only for n > 7, where the list above is empty, saying why.
    if (!a.rank_drop->locked_note.empty())
      w.key("locked_joint_determinants_note").value(a.rank_drop->locked_note);
  }
  w.key("blocks");
  if (!a.blocks) {
    w.null();
  } else {
    w.begin_object();
    w.key("spherical_wrist").value(a.blocks->spherical_wrist);
    w.key("wrist").value(a.blocks->wrist_reason);
    w.key("frame").value(a.pose_name(a.blocks->frame));
    w.key("reference_point").value("origin of " + a.pose_name(a.blocks->point));
    w.key("det_J11");
    factorization(w, a, a.blocks->det_J11.sign, a.blocks->J11_conditions);
    w.key("det_J22");
    factorization(w, a, a.blocks->det_J22.sign, a.blocks->J22_conditions);
    w.key("product_equals_det").value(a.blocks->product_equals_det);
    w.end_object();
  }
  w.key("joint_limits").begin_array();
  for (const auto& j : a.model.joints) {
    if (!j.limits) continue;
    w.begin_object();
    w.key("joint").value(j.name);
    w.key("type").value(j.type == JointType::Revolute ? "revolute" : "prismatic");
    w.key("limits");
    doubles(w, {j.limits->first, j.limits->second});
    w.key("class").value("boundary");
    w.key("condition")
        .value(j.name + " = " + fmt_double(j.limits->first) + " or " + j.name + " = " +
               fmt_double(j.limits->second));
    w.end_object();
  }
  w.end_array();

  w.key("forward_kinematics").begin_array();
  const size_t first = opt.all_frames ? 0 : a.frames.size() - 1;
  for (size_t i = first; i < a.frames.size(); ++i) {
    w.begin_object();
    w.key("frame").value(static_cast<int>(i + 1));
    w.key("T").begin_array();
    for (int r = 0; r < 3; ++r) {
      w.begin_array();
      for (int c = 0; c < 4; ++c) w.value(plain(a, c < 3 ? a.frames[i].R[r][c] : a.frames[i].p[r]));
      w.end_array();
    }
    w.begin_array().value("0").value("0").value("0").value("1").end_array();
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.key("jacobian").begin_array();
  for (int r = 0; r < 6; ++r) {
    w.begin_array();
    for (int c = 0; c < n; ++c) w.value(plain(a, a.jacobian[r][c]));
    w.end_array();
  }
  w.end_array();
  {
    const IkMethod ik = derive_ik(*a.ring, a.chain, a.model);
    w.key("inverse_kinematics").begin_object();
    w.key("method").value(ik.family == IkMethod::Family::None ? std::string("none") : ik.method);
    w.key("family").value(to_string(ik.family));
    w.key("max_solutions").value(ik.max_solutions);
    if (ik.family == IkMethod::Family::None) w.key("reason").value(ik.reason);
    if (ik.free_joint >= 0) {
      w.key("free_joints").begin_array();
      w.value(a.model.joints[ik.free_joint].name);
      w.end_array();
      w.key("free_joint_indices").begin_array();
      w.value(ik.free_joint);
      w.end_array();
      w.key("free_joint_choice").value(ik.free_choice);
    }
    w.end_object();
  }
  if (a.model.imported) imported_chain(w, *a.model.imported);
  w.end_object();
  return w.str();
}

}  // namespace kinegen::report_detail
