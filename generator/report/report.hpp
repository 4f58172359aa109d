// Renders an Analysis as text, Markdown, LaTeX or JSON. JSON keys are a contract (other tools
// read them): extend, never rename.
#pragma once

#include <string>

#include "analysis/analysis.hpp"

namespace kinegen {

enum class ReportFormat { Text, Markdown, Latex, Json };

struct ReportOptions {
  bool all_frames = false;    // every T_0^i, not only T_0^n
  bool velocities = false;    // omega_i and v_i per link by velocity propagation
  bool second_order = false;  // J-dot (text and Markdown)
};

std::string render_report(const Analysis& a, ReportFormat f, const ReportOptions& o = {});

// Shared pieces of the renderers.
namespace report_detail {
std::string render_text(const Analysis& a, bool markdown, const ReportOptions& o);
std::string render_latex(const Analysis& a, const ReportOptions& o);
std::string render_json(const Analysis& a, const ReportOptions& o);
std::string fmt_double(double x);
double sigma_min_at(const Analysis& a, const std::vector<double>& q);
int numeric_rank_at(const Analysis& a, const std::vector<double>& q);  // of the task J, SVD
std::string joint_types(const Analysis& a);                            // "RRRRRP"
std::string task_row_list(const Analysis& a, const std::string& sep);
// " (outside the joint limits)" and the like, where a set involves a joint with limits and does
// not meet them (or no point of it inside them was found); empty otherwise.
std::string limits_suffix(LimitsCheck c);
}  // namespace report_detail

}  // namespace kinegen
