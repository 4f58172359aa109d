#include "report/report.hpp"

#include <Eigen/Dense>
#include <cstdio>

namespace kinegen {

std::string render_report(Analysis& a, ReportFormat f, const ReportOptions& o) {
  switch (f) {
    case ReportFormat::Text: return report_detail::render_text(a, false, o);
    case ReportFormat::Markdown: return report_detail::render_text(a, true, o);
    case ReportFormat::Latex: return report_detail::render_latex(a, o);
    case ReportFormat::Json: return report_detail::render_json(a, o);
  }
  return {};
}

namespace report_detail {

std::string fmt_double(double x) {
  if (x == 0) return "0";  // no "-0"
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

double sigma_min_at(const Analysis& a, const std::vector<double>& q) {
  const auto& rows = a.spec.task_rows;
  Eigen::MatrixXd J(rows.size(), a.spec.dof());
  for (size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < a.spec.dof(); ++c) J(r, c) = a.ring->evaluate(a.jacobian[rows[r]][c], q);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  return svd.singularValues().minCoeff();
}

std::string joint_types(const Analysis& a) {
  std::string s;
  for (const auto& j : a.spec.joints) s += j.type == JointType::Revolute ? 'R' : 'P';
  return s;
}

std::string task_row_list(const Analysis& a, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < a.spec.task_rows.size(); ++i) s += (i ? sep : "") + std::string(kTaskRowNames[a.spec.task_rows[i]]);
  return s;
}

}  // namespace report_detail
}  // namespace kinegen
