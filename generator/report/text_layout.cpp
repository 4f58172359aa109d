#include "report/text_layout.hpp"

#include <algorithm>
#include <numeric>

namespace kinegen::report_detail {

namespace {

// Where a line may end: before index i (the text from i starts the next line, spaces skipped).
using BreakTest = bool (*)(const std::string& s, size_t i);

bool at_space(const std::string& s, size_t i) { return s[i] == ' '; }
bool before_sum(const std::string& s, size_t i) {
  return i + 2 < s.size() && s[i] == ' ' && (s[i + 1] == '+' || s[i + 1] == '-') && s[i + 2] == ' ';
}
bool before_note(const std::string& s, size_t i) {  // "mod pi  [-1.52 rad]": the note apart
  return i + 1 < s.size() && s[i] == ' ' && s[i + 1] == ' ';
}
bool before_paren(const std::string& s, size_t i) {  // "... (outside the joint limits)" whole
  return i + 1 < s.size() && s[i] == ' ' && s[i + 1] == '(';
}
bool inside_term(const std::string& s, size_t i) {
  return s[i] == ' ' || (i > 0 && (s[i - 1] == '*' || s[i - 1] == ','));
}

std::vector<std::string> wrap(const std::string& s, size_t width, size_t indent,
                              const std::vector<BreakTest>& tests) {
  std::vector<std::string> out;
  size_t start = 0;
  for (bool first = true; start < s.size(); first = false) {
    const size_t prefix = first ? 0 : indent;
    const size_t room = width > prefix + 8 ? width - prefix : 8;  // never less than a little
    std::string head(prefix, ' ');
    if (s.size() - start <= room) {
      out.push_back(head + s.substr(start));
      break;
    }
    size_t cut = 0;
    for (BreakTest t : tests) {  // the preferred kind of break, the last that fits
      for (size_t i = start + room; i > start; --i)
        if (t(s, i)) {
          cut = i;
          break;
        }
      if (cut) break;
    }
    if (!cut) cut = start + room;
    std::string piece = s.substr(start, cut - start);
    while (!piece.empty() && piece.back() == ' ') piece.pop_back();
    out.push_back(head + piece);
    start = cut;
    while (start < s.size() && s[start] == ' ') ++start;
  }
  if (out.empty()) out.push_back("");
  return out;
}

size_t leading_spaces(const std::string& l) {
  const size_t k = l.find_first_not_of(' ');
  return k == std::string::npos ? 0 : k;
}

}  // namespace

std::vector<std::string> wrap_prose(const std::string& s, size_t width, size_t indent) {
  return wrap(s, width, indent, {at_space});
}

std::vector<std::string> wrap_expression(const std::string& s, size_t width, size_t indent) {
  return wrap(s, width, indent, {before_sum, before_note, before_paren, inside_term});
}

void TextPage::heading(const std::string& h) {
  s += md ? "\n## " + h + "\n\n" : "\n" + h + "\n" + std::string(h.size(), '-') + "\n";
}

void TextPage::line(const std::string& l) {
  if (md || l.size() <= kTextWidth) {
    s += l + "\n";
    return;
  }
  size_t indent = leading_spaces(l);
  if (l.compare(indent, 2, "- ") == 0) indent += 2;  // under the bullet's text
  for (const auto& x : wrap_prose(l, kTextWidth, indent + (indent ? 0 : 2))) s += x + "\n";
}

void TextPage::code(const std::string& l) {
  if (md) {
    s += "    " + l + "\n";
    return;
  }
  const std::string full = "  " + l;
  const size_t eq = full.find(" = ");
  // Continuations under the expression, unless the name is so long that little room would be left.
  const size_t indent = eq != std::string::npos && eq + 3 <= 40 ? eq + 3 : 8;
  for (const auto& x : wrap_expression(full, kTextWidth, indent)) s += x + "\n";
}

void TextPage::table(const std::vector<std::string>& head,
                     const std::vector<std::vector<std::string>>& rows) {
  if (md) {
    auto row = [&](const std::vector<std::string>& r) {
      std::string x = "|";
      for (auto& c : r) x += " " + c + " |";
      s += x + "\n";
    };
    row(head);
    std::string sep = "|";
    for (size_t i = 0; i < head.size(); ++i) sep += " --- |";
    s += sep + "\n";
    for (auto& r : rows) row(r);
    return;
  }
  const size_t n = head.size();
  std::vector<size_t> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = head[i].size();
  for (auto& r : rows)
    for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
  // " " before the row, " " before each cell and two spaces after each but the last.
  auto total = [&] { return 1 + std::accumulate(w.begin(), w.end(), size_t{0}) + 3 * n - 2; };
  constexpr size_t kNarrowest = 12;  // a wrapped column keeps at least this many
  while (total() > kTextWidth) {
    const size_t widest = std::max_element(w.begin(), w.end()) - w.begin();
    if (w[widest] <= kNarrowest) break;
    const size_t excess = total() - kTextWidth;
    w[widest] = w[widest] > kNarrowest + excess ? w[widest] - excess : kNarrowest;
  }
  auto row = [&](const std::vector<std::string>& r) {
    std::vector<std::vector<std::string>> cells;
    size_t height = 1;
    for (size_t i = 0; i < r.size(); ++i) {
      cells.push_back(r[i].size() <= w[i] ? std::vector<std::string>{r[i]}
                                          : wrap_expression(r[i], w[i], 2));
      height = std::max(height, cells.back().size());
    }
    for (size_t k = 0; k < height; ++k) {
      std::string x = " ";
      for (size_t i = 0; i < r.size(); ++i) {
        const std::string c = k < cells[i].size() ? cells[i][k] : "";
        x += " " + c + (i + 1 < r.size() ? std::string(w[i] - c.size() + 2, ' ') : "");
      }
      // Continuation lines end where their text does (a row that fits is as it always was).
      if (k > 0) x.erase(x.find_last_not_of(' ') + 1);
      s += x + "\n";
    }
  };
  row(head);
  for (auto& r : rows) row(r);
}

}  // namespace kinegen::report_detail
