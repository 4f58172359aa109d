#include "codegen/render_function.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <string_view>

#include "codegen/lowering.hpp"

namespace kinegen {

namespace {

std::set<std::string, std::less<>> words_of(const std::string& text) {
  std::set<std::string, std::less<>> w;
  for_each_word(text, [&](std::string_view v) { w.emplace(v); });
  return w;
}

}  // namespace

std::string render_function(const Analysis& a, const std::string& signature, CodeBuilder& b,
                            const std::vector<std::string>& outputs) {
  // Keep only the temporaries the outputs need (the last link's rotation, say, is not in J).
  std::string temporaries, results;
  int num_temporaries = 0;
  for (const auto& l : b.live_lines(outputs)) {
    temporaries += "  " + l + "\n";
    ++num_temporaries;
  }
  for (auto& l : outputs) results += "  " + l + "\n";
  const auto used = words_of(temporaries + results);
  auto uses = [&](const std::string& name) { return used.count(name) > 0; };
  const Ring& ring = *a.ring;
  std::vector<std::string> trig, constants;
  // Angle sums the outputs use, with every shorter sum they are built from: c234 from c23 and the
  // joint's own c4, s4 (four products and two sums a pair, no further sin or cos).
  const int dof = static_cast<int>(ring.joints().size());
  const auto sums = angle_sums_needed(ring, [&](const TrigPair& t) {
    return !angle_sum_name('c', t.sum_of, dof).empty() &&
           (uses(angle_sum_name('c', t.sum_of, dof)) || uses(angle_sum_name('s', t.sum_of, dof)));
  });
  std::set<int> summed;
  for (const auto& js : sums) summed.insert(js.begin(), js.end());
  for (size_t i = 0; i < ring.joints().size(); ++i) {
    if (ring.joints()[i].type != JointType::Revolute) continue;
    const std::string c = "c" + std::to_string(i + 1), s = "s" + std::to_string(i + 1);
    const std::string q = "q[" + std::to_string(i) + "]";
    const bool in_sum = summed.count(static_cast<int>(i)) > 0;
    if (uses(c) || in_sum) trig.push_back("const S " + c + " = cos(" + q + ");");
    if (uses(s) || in_sum) trig.push_back("const S " + s + " = sin(" + q + ");");
  }
  for (const auto& js : sums) {  // prefixes first: the set orders {2, 3} before {2, 3, 4}
    const std::vector<int> head(js.begin(), js.end() - 1);
    auto name = [&](char cs, const std::vector<int>& j) {
      return j.size() == 1 ? std::string(1, cs) + std::to_string(j[0] + 1)
                           : angle_sum_name(cs, j, dof);
    };
    const std::string cp = name('c', head), sp = name('s', head);
    const std::string cl = name('c', {js.back()}), sl = name('s', {js.back()});
    // Both of a pair that a longer sum is built from; of the others, what the outputs use.
    const bool prefix = std::any_of(sums.begin(), sums.end(), [&](const std::vector<int>& o) {
      return o.size() > js.size() && std::equal(js.begin(), js.end(), o.begin());
    });
    if (prefix || uses(name('c', js)))
      trig.push_back("const S " + name('c', js) + " = " + cp + " * " + cl + " - " + sp + " * " +
                     sl + ";");
    if (prefix || uses(name('s', js)))
      trig.push_back("const S " + name('s', js) + " = " + sp + " * " + cl + " + " + cp + " * " +
                     sl + ";");
  }
  int k = 0;
  for (const auto& t : ring.trig_pairs()) {
    if (t.joint >= 0 || !t.sum_of.empty()) continue;
    const std::string c = "kc" + std::to_string(k), s = "ks" + std::to_string(k);
    // A parameter's angle comes from p, as its lengths do: the caller may set it (issue 19).
    // Params fields are double, so its cos and sin are doubles (the CodeBuilder types every
    // parameter-only value so), computed once here. Other constant angles are fixed numbers.
    const std::string cos_value =
        t.param.empty() ? CodeBuilder::literal(std::cos(t.value)) : "std::cos(p." + t.param + ")";
    const std::string sin_value =
        t.param.empty() ? CodeBuilder::literal(std::sin(t.value)) : "std::sin(p." + t.param + ")";
    if (uses(c)) constants.push_back("const double " + c + " = " + cos_value + ";");
    if (uses(s)) constants.push_back("const double " + s + " = " + sin_value + ";");
    ++k;
  }
  for (const auto& alg : ring.algebraic_constants()) {
    const std::string r = "kr" + std::to_string(alg.square);
    if (uses(r))
      constants.push_back("const double " + r + " = " +
                          CodeBuilder::literal(std::sqrt(static_cast<double>(alg.square))) + ";");
  }
  // A zero of type S shaped like q[0] (an Eigen array scalar has a size, so S(0) would not do);
  // + 0.0 because q[0] * 0.0 is -0.0 where q[0] < 0.
  if (b.uses_zero()) constants.push_back("const S kg_zero = q[0] * 0.0 + 0.0;");
  std::string head = "  using std::cos;\n  using std::sin;\n";
  const auto used_head = words_of([&] {
    std::string all;
    for (const auto* v : {&trig, &constants})
      for (const auto& l : *v) all += l + "\n";
    return all;
  }());
  auto uses_anywhere = [&](const std::string& name) {
    return used.count(name) || used_head.count(name);
  };
  if (!uses_anywhere("p")) head += "  (void)p;\n";
  if (!uses_anywhere("q")) head += "  (void)q;\n";
  // Sections with their sizes: what a reader (or a reviewer of the operation count) looks for.
  auto section = [](const std::string& title, size_t count) {
    return "  // " + title + " (" + std::to_string(count) + ")\n";
  };
  auto lines_of = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& l : v) out += "  " + l + "\n";
    return out;
  };
  if (!trig.empty()) head += section("sines and cosines", trig.size()) + lines_of(trig);
  if (!constants.empty()) head += section("constants", constants.size()) + lines_of(constants);
  if (num_temporaries > 0)
    head += section("intermediate terms", static_cast<size_t>(num_temporaries)) + temporaries;
  head += section("outputs", outputs.size()) + results;
  return "template <class S>\n" + signature + " {\n" + head + "}\n";
}

namespace {

// The std::span overload of a pointer function: each `const S* x` / `S* x` argument becomes a
// span of the extent the API table gives it, and the call passes .data().
std::string span_overload(const api::Function& f) {
  const std::string sig(f.signature);
  const size_t open = sig.find('('), close = sig.rfind(')');
  std::vector<std::string> extents;
  for (std::string_view rest = f.extents; !rest.empty();) {
    const size_t comma = rest.find(", ");
    extents.emplace_back(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 2);
  }
  std::string args, call;
  size_t next_extent = 0;
  const std::vector<std::string> names = api::argument_names(sig);
  std::string_view rest = std::string_view(sig).substr(open + 1, close - open - 1);
  for (size_t i = 0; i < names.size(); ++i) {
    const size_t comma = rest.find(", ");
    const std::string arg(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 2);
    const bool is_const = arg.rfind("const S* ", 0) == 0;
    const bool pointer = is_const || arg.rfind("S* ", 0) == 0;
    if (i) {
      args += ", ";
      call += ", ";
    }
    if (pointer) {
      args += std::string("std::span<") + (is_const ? "const S, " : "S, ") +
              extents.at(next_extent++) + "> " + names[i];
      call += names[i] + ".data()";
    } else {
      args += arg;
      call += names[i];
    }
  }
  const std::string head = sig.substr(0, open);
  const bool returns = head.rfind("void ", 0) != 0;
  return "template <class S>\n" + head + "(" + args + ") {\n  " + (returns ? "return " : "") +
         std::string(f.name) + "(" + call + ");\n}\n";
}

}  // namespace

std::string templated_function(const Analysis& a, const api::Function& f, CodeBuilder& b,
                               const std::vector<std::string>& outputs) {
  std::string text = std::string(f.doc) + render_function(a, std::string(f.signature), b, outputs);
  if (!f.extents.empty()) text += span_overload(f);
  return text + "\n";
}

}  // namespace kinegen
