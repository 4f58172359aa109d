#include "report/report.hpp"

#include <cstdio>

#include "util/shortest_double.hpp"

namespace kinegen {

std::string render_report(const Analysis& a, ReportFormat f, const ReportOptions& o) {
  switch (f) {
    case ReportFormat::Text:
      return report_detail::render_text(a, false, o);
    case ReportFormat::Markdown:
      return report_detail::render_text(a, true, o);
    case ReportFormat::Latex:
      return report_detail::render_latex(a, o);
    case ReportFormat::Json:
      return report_detail::render_json(a, o);
  }
  return {};
}

namespace report_detail {

std::string fmt_double(double x) { return shortest_double(x); }

double sigma_min_at(const Analysis& a, const std::vector<double>& q) {
  // The smallest of min(rows, dof) singular values: 0 where J loses rank.
  return a.numeric_task->singular_values(q).minCoeff();
}

int numeric_rank_at(const Analysis& a, const std::vector<double>& q) {
  return a.numeric_task->rank_at(q);
}

std::string joint_types(const Analysis& a) {
  std::string s;
  for (const auto& j : a.model.joints) s += j.type == JointType::Revolute ? 'R' : 'P';
  return s;
}

std::string task_row_list(const Analysis& a, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < a.model.task_rows.size(); ++i)
    s += (i ? sep : "") + std::string(kTaskRowNames[a.model.task_rows[i]]);
  return s;
}

std::string limits_suffix(LimitsCheck c) {
  const std::string note = limits_note(c);
  return note.empty() ? "" : " (" + note + ")";
}

}  // namespace report_detail
}  // namespace kinegen
