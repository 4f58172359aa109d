// The YAML guard: what a spec's bytes and YAML may be before any field is read (size, UTF-8,
// node count, depth, duplicate and merge keys), and checked reading of single nodes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "spec/robot_spec.hpp"
#include "spec/text_util.hpp"

namespace kinegen::spec_detail {

// "the file is N bytes; a robot spec may be at most ...".
std::string too_large_message(std::size_t bytes);

// The document's root mapping, or a SpecError: bad bytes, bad YAML, an empty file, a root that
// is not a mapping, too many nodes (aliases expanded), too deep, a non-scalar, duplicate or
// merge ('<<') key anywhere.
YAML::Node load_guarded(const std::string& text, const std::string& file);

SourcePos pos_of(const YAML::Node& n);
// "a mapping", "a list", "an empty value", "a value": what was found instead.
std::string kind(const YAML::Node& n);

[[noreturn]] void fail_at(const std::string& file, const YAML::Node& n, const std::string& msg);

// A scalar's text; `valid` says what was expected, for the message.
std::string scalar(const std::string& file, const YAML::Node& n, const std::string& field,
                   const std::string& valid, std::size_t max_chars = kMaxValueChars);

// Every key of `map` is one of `valid`, or a SpecError with a suggestion.
void check_keys(const std::string& file, const YAML::Node& map,
                const std::vector<std::string>& valid, const std::string& where);

}  // namespace kinegen::spec_detail
