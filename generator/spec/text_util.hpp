// Small string helpers the spec front end shares: spelling suggestions, identifiers, trimming.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace kinegen::spec_detail {

// One DH value or name is at most this long; descriptions may be longer.
inline constexpr std::size_t kMaxValueChars = 100;
inline constexpr std::size_t kMaxNameChars = 64;

int edit_distance(const std::string& a, const std::string& b);
// " (did you mean 'x'?)" for the valid word within two edits of `found`, else "".
std::string did_you_mean(const std::string& found, const std::vector<std::string>& valid);
std::string join(const std::vector<std::string>& v);  // "a, b, c"

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_identifier(const std::string& s);
bool all_digits(const std::string& s);
std::string trim(const std::string& s);  // spaces and tabs
std::string lower(std::string s);        // ASCII only

// Identifier-like words in s, for spotting joint variables inside expressions.
std::vector<std::string> words_in(const std::string& s);

}  // namespace kinegen::spec_detail
