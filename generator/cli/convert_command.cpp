// kinegen convert ROBOT.urdf -o ROBOT.yaml: the URDF's chain as a DH robot spec, checked before
// it is written: the spec's text is read back by the spec parser and its FK and J compared with
// the URDF model's at random configurations (fixed seed).
#include <cmath>
#include <cstdio>

#include "cli/atomic_file.hpp"
#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "spec/dh_model.hpp"
#include "spec/spec_error.hpp"
#include "spec/spec_parser.hpp"
#include "symbolic/numeric_chain.hpp"
#include "urdf/dh_extraction.hpp"
#include "urdf/dh_spec_writer.hpp"
#include "urdf/urdf_error.hpp"
#include "urdf/urdf_model.hpp"

namespace kinegen::cli {

namespace {

// The residual's configurations and seed, and the largest residual accepted (relative to the
// arm's size): far above round-off (1e-15), far below any modelling error.
constexpr int kResidualSamples = 200;
constexpr unsigned kResidualSeed = 1;
constexpr long double kResidualLimit = 1e-9L;

std::string sci(long double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2Le", x);
  return b;
}

}  // namespace

int convert(const std::vector<std::string>& args) {
  const auto parsed = parse_convert_args(args);
  if (!parsed) return 0;  // --help
  const ConvertArgs& p = *parsed;
  if (!urdf::is_urdf_path(p.spec))
    throw UsageError("convert takes a URDF file (*.urdf); found '" + p.spec + "'");
  const ArmModel urdf_model = read_model(p.spec, p.import);
  if (urdf_model.dof() > kMaxJoints)
    throw urdf::UrdfError(urdf_model.file, 0,
                          "the chain has " + std::to_string(urdf_model.dof()) +
                              " actuated joints; a robot spec holds at most " +
                              std::to_string(kMaxJoints));
  const Convention convention =
      p.convention == "modified" ? Convention::Modified : Convention::Standard;
  const urdf::DhExtraction dh = urdf::extract_dh(urdf_model, convention);
  // The residual of the text as written (comments do not change what it means).
  const std::string draft = urdf::dh_spec_text(urdf_model, dh, p.spec, {});
  const std::string where = p.output.empty() ? "<convert output>" : p.output;
  ArmModel dh_model;
  try {
    dh_model = dh_arm_model(parse_robot_spec_text(draft, where));
  } catch (const SpecError& e) {
    throw std::logic_error(std::string("the DH spec written does not read back: ") + e.what());
  }
  const Residual r = model_residual(urdf_model, dh_model, kResidualSamples, kResidualSeed);
  const std::string line = "residual against the URDF over " + std::to_string(r.count) +
                           " random configurations (seed " + std::to_string(r.seed) +
                           "): max |FK difference| " + sci(r.fk) + ", max |J difference| " +
                           sci(r.jacobian);
  if (!(r.fk <= kResidualLimit && r.jacobian <= kResidualLimit))
    throw std::logic_error("the DH spec does not reproduce the URDF: " + line);
  const std::string text = urdf::dh_spec_text(
      urdf_model, dh, p.spec,
      {line, std::string("exact: ") + (dh.exact ? "every value was derived exactly"
                                                : "some values are numeric (listed above)")});
  if (!p.quiet) std::fprintf(stderr, "kinegen convert: %s\n", line.c_str());
  if (p.output.empty())
    std::fwrite(text.data(), 1, text.size(), stdout);
  else
    write_file_atomically(p.output, text);
  return 0;
}

}  // namespace kinegen::cli
