#include "spec/yaml_guard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "spec/spec_error.hpp"
#include "spec/spec_parser.hpp"

namespace kinegen::spec_detail {
namespace {

// Text-level checks, before YAML sees the bytes.

SourcePos pos_at(const std::string& text, std::size_t offset) {
  int line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line, start = i + 1;
  return {line, static_cast<int>(offset - start) + 1};
}

std::string hex_byte(unsigned char c) { return fmt::format("0x{:02x}", c); }

// Length of the well-formed UTF-8 sequence at s[i] (no overlongs, surrogates or > U+10FFFF), or 0.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned cp, min;
  if ((c & 0xE0) == 0xC0)
    n = 2, cp = c & 0x1Fu, min = 0x80;
  else if ((c & 0xF0) == 0xE0)
    n = 3, cp = c & 0x0Fu, min = 0x800;
  else if ((c & 0xF8) == 0xF0)
    n = 4, cp = c & 0x07u, min = 0x10000;
  else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const unsigned char d = static_cast<unsigned char>(s[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

void check_text(const std::string& text, const std::string& file) {
  if (text.size() > kMaxSpecBytes) throw SpecError(file, {}, too_large_message(text.size()));
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      throw SpecError(file, pos_at(text, i),
                      "the file contains a control character (byte " + hex_byte(c) +
                          "); a robot spec is plain UTF-8 text: is this the right file?");
    const std::size_t n = utf8_length(text, i);
    if (n == 0)
      throw SpecError(file, pos_at(text, i),
                      "the file is not valid UTF-8 (byte " + hex_byte(c) +
                          " here); save it as UTF-8 (plain ASCII is fine)");
    i += n;
  }
}

// Counts every node (an alias counts each time it is used), bounds the depth, and rejects
// non-scalar and duplicate keys anywhere: yaml-cpp keeps duplicates, and lookups see the first.
class Scanner {
 public:
  explicit Scanner(const std::string& file) : file_(file) {}

  void scan(const YAML::Node& n, int depth, const std::string& where) {
    if (++visited_ > kMaxSpecNodes)
      fail_at(file_, n,
              "the spec has more than " + std::to_string(kMaxSpecNodes) +
                  " YAML nodes once aliases (*name) are expanded; a robot spec has a few hundred, "
                  "so kinegen refuses to expand it");
    if (depth > kMaxSpecDepth)
      fail_at(file_, n,
              "the YAML is nested more than " + std::to_string(kMaxSpecDepth) +
                  " levels deep (or an alias refers to itself); a robot spec needs 4 levels");
    if (n.IsMap()) {
      std::map<std::string, SourcePos> seen;
      for (const auto& kv : n) {
        ++visited_;
        if (!kv.first.IsScalar())
          fail_at(file_, kv.first,
                  where + ": a key must be a plain name such as 'type'; found " + kind(kv.first) +
                      " as a key");
        const std::string& k = kv.first.Scalar();
        // yaml-cpp keeps '<<' as an ordinary key: without this, it would be an unknown key with a
        // "did you mean" for a one-letter key.
        if (k == "<<")
          fail_at(file_, kv.first,
                  where +
                      ": YAML merge keys ('<<: *name') are not supported in a robot spec; "
                      "write the keys out in each mapping (an alias of a single value, "
                      "such as 'a: *len', is fine)");
        auto [it, fresh] = seen.emplace(k, pos_of(kv.first));
        if (!fresh)
          fail_at(file_, kv.first,
                  where + ": duplicate key '" +
                      (k.size() > kMaxValueChars ? k.substr(0, 40) + "..." : k) +
                      "' (first at line " + std::to_string(it->second.line) + ", column " +
                      std::to_string(it->second.column) +
                      "); YAML would silently use only one of them: remove one");
        std::string child = where;
        if (depth == 0) child = k == "joints" ? "joints" : k;
        scan(kv.second, depth + 1, child);
      }
    } else if (n.IsSequence()) {
      std::size_t i = 0;
      for (const auto& e : n) {
        ++i;
        scan(e, depth + 1, depth == 1 && where == "joints" ? "joint " + std::to_string(i) : where);
      }
    }
  }

 private:
  const std::string& file_;
  long visited_ = 0;
};

}  // namespace

std::string too_large_message(std::size_t bytes) {
  return "the file is " + std::to_string(bytes) + " bytes; a robot spec may be at most " +
         std::to_string(kMaxSpecBytes) + " bytes (real ones are a few kB): is this the right file?";
}

SourcePos pos_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

std::string kind(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "an empty value";
  return "a value";
}

void fail_at(const std::string& file, const YAML::Node& n, const std::string& msg) {
  throw SpecError(file, pos_of(n), msg);
}

YAML::Node load_guarded(const std::string& text, const std::string& file) {
  check_text(text, file);
  YAML::Node loaded;
  try {
    loaded = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(file, {e.mark.line + 1, e.mark.column + 1}, "not valid YAML: " + e.msg);
  }
  const YAML::Node& root = loaded;
  if (!root || root.IsNull())
    throw SpecError(file, {},
                    "the file is empty; expected a robot spec (name: ..., joints: [...])");
  if (!root.IsMap())
    fail_at(file, root,
            "a robot spec must be a mapping with keys name, joints, ...; found " + kind(root) +
                (root.IsScalar() ? " ('" + root.Scalar().substr(0, 40) + "')" : ""));
  Scanner(file).scan(root, 0, "robot spec");
  return loaded;
}

std::string scalar(const std::string& file, const YAML::Node& n, const std::string& field,
                   const std::string& valid, std::size_t max_chars) {
  if (n.IsNull()) fail_at(file, n, field + " has no value; expected " + valid);
  if (!n.IsScalar())
    fail_at(file, n, field + " must be a single value (" + valid + "); found " + kind(n));
  const std::string& s = n.Scalar();
  if (s.size() > max_chars)
    fail_at(file, n,
            field + " is " + std::to_string(s.size()) + " characters long; expected " + valid +
                " (at most " + std::to_string(max_chars) + " characters)");
  return s;
}

void check_keys(const std::string& file, const YAML::Node& map,
                const std::vector<std::string>& valid, const std::string& where) {
  for (const auto& kv : map) {
    const std::string& k = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), k) == valid.end())
      fail_at(file, kv.first,
              where + ": unknown key '" +
                  (k.size() > kMaxValueChars ? k.substr(0, 40) + "..." : k) + "'" +
                  did_you_mean(k, valid) + "; valid keys: " + join(valid));
  }
}

}  // namespace kinegen::spec_detail
