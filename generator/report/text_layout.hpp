// The page of a text or Markdown report: headings, prose, code lines and tables. The text page
// keeps every line within kTextWidth columns, so that a report reads in a terminal of that width:
// prose breaks at spaces, expressions before their + and - (else after a *), and a table too wide
// wraps its widest column's cells. Markdown lines are left whole (its renderer lays them out).
#pragma once

#include <string>
#include <vector>

namespace kinegen::report_detail {

inline constexpr size_t kTextWidth = 100;

// `s` in lines of at most `width` columns, the first starting at column 0 and the rest at
// `indent`: at spaces (prose), or for an expression before " + " and " - " where it can, else
// before a double space or a " (" (a note), else after "*", ", " or a space; a piece with no such
// break is cut at the width.
std::vector<std::string> wrap_prose(const std::string& s, size_t width, size_t indent);
std::vector<std::string> wrap_expression(const std::string& s, size_t width, size_t indent);

struct TextPage {
  bool md;
  std::string s;
  void heading(const std::string& h);
  void line(const std::string& l);  // prose; a continuation indented past its bullet or indent
  void code(const std::string& l);  // "name = expression": continuations aligned after "= "
  void table(const std::vector<std::string>& head,
             const std::vector<std::vector<std::string>>& rows);
};

}  // namespace kinegen::report_detail
