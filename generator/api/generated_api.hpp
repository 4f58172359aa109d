// The generated headers' API, a contract that code outside the project relies on: every name
// `kinegen generate` declares in kinegen/robots/<name>.hpp (namespace kinegen::robots::<name>) and
// <name>_spec.hpp (::spec), each function's signature and documentation, in the order the header
// declares them. The emitter implements each function (codegen/functions/); the spec reader
// refuses robot names that would clash with any name here. One table, so a new function is one
// entry and one emitter, and its names are reserved the moment it exists.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace kinegen::api {

// Which arms a function is emitted for.
enum class When {
  Always,
  SquareTask,    // the task Jacobian is square: det J and its factors exist
  ClosedFormIk,  // the arm is of a family with a closed-form inverse (generator/ik/)
  FreeJointIk,   // seven joints, the other six of a closed-form family with one joint free
};

struct Function {
  std::string_view name;
  std::string_view signature;  // the pointer form, after `template <class S>` where templated
  std::string_view doc;        // the comment above it, whole lines
  When when = When::Always;
  bool templated = true;  // on the scalar type S
  // The extent of each pointer argument, in signature order ("dof", "16", "6 * dof", ...): the
  // std::span overload beside the pointer one. Empty: no span overload (no pointer outputs).
  std::string_view extents;
  std::string_view include = "";  // a header the function needs, where it is emitted
};

// The functions of <name>.hpp, in header order.
std::span<const Function> functions();

// A name the headers declare other than a function, or a word of the code and formulas kinegen
// writes, with what it is.
struct ReservedName {
  std::string_view name;
  std::string_view what;
};
std::span<const ReservedName> other_names();

// Why `identifier` would clash with a generated name ("" if it does not): the functions, their
// argument names, the constants, types and locals of both headers.
std::string clash_reason(std::string_view identifier);

// The argument names of a signature, in order: "void f(const S* q, S* T)" -> q, T.
std::vector<std::string> argument_names(std::string_view signature);

}  // namespace kinegen::api
