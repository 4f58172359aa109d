#include "cli/command_line.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/commands.hpp"

namespace kinegen::cli {
namespace {

const char* kExitFooter =
    "exit status: 0 success, 1 internal error or output not writable, 2 bad input or usage,\n"
    "  3 analysis stopped at --max-seconds or --max-terms";

// Values that begin with '-' (--x-range -90deg:90deg, --max-terms -5) follow their option as
// they always have; CLI11 would read them as short options, so "--opt value" becomes
// "--opt=value" (and "-o value" "-ovalue") before it parses. A value option with nothing after it
// is reported here, with the message kinegen has always given.
std::vector<std::string> joined(const CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {
      out.insert(out.end(), args.begin() + static_cast<long>(i), args.end());
      break;
    }
    const CLI::Option* o = a.size() > 1 && a[0] == '-' ? app.get_option_no_throw(a) : nullptr;
    if (o && o->get_expected_min() > 0) {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      out.push_back(a.rfind("--", 0) == 0 ? a + "=" + args[i + 1] : a + args[i + 1]);
      ++i;
    } else {
      out.push_back(a);
    }
  }
  return out;
}

// Options common to the verbs; every option keeps its last value, as before CLI11.
struct Common {
  std::string spec;
  std::string max_seconds, max_terms;
  std::vector<std::string> extra_specs;  // positional arguments after the first
};

void add_import(CLI::App& app, ImportArgs& i) {
  app.add_option("--base", i.base, "URDF: the chain's base link (default: the root)")
      ->type_name("LINK");
  app.add_option("--tip", i.tip, "URDF: the chain's tip link (default: the only leaf)")
      ->type_name("LINK");
  app.add_option("--name", i.name, "URDF: the robot's name (default: <robot name>)")
      ->type_name("NAME");
  app.add_option("--snap", i.snap,
                 "URDF: read angles within TOL rad of a multiple of\npi/12 (axis components "
                 "within TOL of 0, +-1, +-1/2,\n+-sqrt(2)/2, +-sqrt(3)/2) as exact; default "
                 "1e-9, 0: off")
      ->type_name("TOL");
}

void add_common(CLI::App& app, Common& c, const std::string& what) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.allow_extras();
  app.footer(kExitFooter);
  app.get_formatter()->column_width(30);
  app.add_option("SPEC", c.spec, "the robot spec (YAML, or a URDF file), e.g. robots/ur5.yaml")
      ->type_name("");
  app.add_option("--max-seconds", c.max_seconds,
                 "seconds of analysis " + what + ",\ndefault 600, 0 for no limit")
      ->type_name("S");
  app.add_option("--max-terms", c.max_terms,
                 "terms per intermediate expression, a whole number\nfrom 1 to 1000000000, "
                 "default 200000 (there is no\nunlimited setting)")
      ->type_name("N");
}

// Parses; false when --help was printed. Unknown options are named, as kinegen always has; a
// second spec is reported by finish().
bool run(CLI::App& app, Common& c, const std::vector<std::string>& args,
         const std::string& unknown_suffix) {
  std::vector<std::string> reversed = joined(app, args);
  std::reverse(reversed.begin(), reversed.end());  // CLI11 takes the arguments last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return false;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  for (const auto& extra : app.remaining())
    if (!extra.empty() && extra[0] == '-')
      throw UsageError("unknown option '" + extra.substr(0, extra.find('=')) + "'" +
                       unknown_suffix);
  c.extra_specs = app.remaining();
  return true;
}

// The spec (exactly one) and the limits, with the messages each verb has always given.
std::string finish(const Common& c, Limits& limits, const std::string& no_spec) {
  for (const auto& [name, value] :
       {std::pair{"--max-seconds", &c.max_seconds}, std::pair{"--max-terms", &c.max_terms}})
    if (!value->empty()) {
      const std::vector<std::string> pair = {name, *value};
      std::size_t i = 0;
      parse_limit_option(pair, i, limits);
    }
  if (!c.extra_specs.empty())
    throw UsageError("more than one spec file given ('" + c.spec + "', '" + c.extra_specs[0] +
                     "')");
  if (c.spec.empty()) throw UsageError(no_spec);
  return c.spec;
}

}  // namespace

std::optional<AnalyzeArgs> parse_analyze_args(const std::vector<std::string>& args) {
  AnalyzeArgs p;
  Common c;
  CLI::App app("Derives the kinematics of the arm in SPEC and reports its singularities.",
               "kinegen analyze");
  add_common(app, c, "before it stops with status 3");
  add_import(app, p.import);
  app.add_option("--format", p.format, "text (default), markdown, latex or json")->type_name("F");
  app.add_flag("--frames", p.frames, "also the link frames");
  app.add_flag("--velocities", p.velocities, "also the velocity kinematics");
  app.add_flag("--second-order", p.second_order,
               "also J-dot, dJ/dt (text and markdown; its size where too long to print)");
  app.add_flag("-q,--quiet", p.quiet, "no progress on stderr");
  app.add_option("-o,--output", p.output, "write the report to FILE (default: stdout)")
      ->type_name("FILE");
  app.add_option("--plots", p.plots_dir, "also write the analysis plots into DIR")
      ->type_name("DIR");
  app.add_flag("--timings", p.timings, "phase timings on stderr");
  app.add_option("--ik-free", p.ik_free, "seven-joint arms: the IK's free joint (as for generate)")
      ->type_name("JOINT");
  if (!run(app, c, args, "")) return std::nullopt;
  p.spec = finish(c, p.limits, "no spec file given");
  return p;
}

std::optional<GenerateArgs> parse_generate_args(const std::vector<std::string>& args) {
  GenerateArgs p;
  Common c;
  CLI::App app("Writes the C++ headers of the arm in SPEC into DIR.", "kinegen generate");
  add_common(app, c, "before it stops with status 3");
  add_import(app, p.import);
  app.add_option("-o,--output", p.output, "the output directory (needed)")->type_name("DIR");
  app.add_flag("-q,--quiet", p.quiet, "no progress on stderr");
  app.add_flag("--timings", p.timings, "phase timings on stderr");
  app.add_option("--ik-free", p.ik_free,
                 "seven-joint arms: the joint inverse() takes as given\n(default: the rule "
                 "kinegen analyze reports)")
      ->type_name("JOINT");
  if (!run(app, c, args, "")) return std::nullopt;
  p.spec = finish(c, p.limits, "no spec file given");
  return p;
}

std::optional<PlotArgs> parse_plot_args(const std::vector<std::string>& args) {
  PlotArgs p;
  Common c;
  bool quiet = false;  // accepted for symmetry with the other verbs: plot prints no progress
  CLI::App app("Plots a singularity measure of the arm in SPEC over two joints as an SVG.",
               "kinegen plot");
  add_common(app, c, "(as for analyze)");
  add_import(app, p.import);
  app.add_option("--x", p.x, "the joint on the horizontal axis")->type_name("JOINT");
  app.add_option("--y", p.y, "the joint on the vertical axis")->type_name("JOINT");
  app.add_option("-o,--output", p.output, "the SVG to write")->type_name("FILE.svg");
  app.add_option("--fix", p.fix,
                 "values of other joints, e.g. q1=0,q2=-90deg, as in a\nspec (radians, 90deg, "
                 "pi/2, 3*pi/4, a parameter;\nprismatic: metres); repeatable. Unset joints are 0 "
                 "(or\nmid-limits), moved to 30deg where 0 would make the\nwhole view singular")
      ->type_name("Q=V,...")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--measure", p.measure,
                 "det (default where det J exists), abs_det,\nsigma_min (default otherwise), "
                 "manipulability,\ncondition (log scale)")
      ->type_name("M");
  app.add_option("--style", p.style, "heatmap (default), contour, both")->type_name("S");
  app.add_option("--resolution", p.resolution, "grid nodes per axis, 8..2000 (default 200)")
      ->type_name("N[xM]");
  app.add_option("--x-range", p.x_range,
                 "default: the joint's limits, else -pi..pi\n(prismatic: -1..1 m)")
      ->type_name("LO:HI");
  app.add_option("--y-range", p.y_range, "as --x-range")->type_name("LO:HI");
  app.add_option("--csv", p.csv, "also write the grid: x,y,value per node\n(radians / metres)")
      ->type_name("FILE");
  app.add_flag("--timings", p.timings, "phase timings on stderr");
  app.add_flag("-q,--quiet", quiet, "accepted; plot prints no progress");
  if (!run(app, c, args, " for plot")) return std::nullopt;
  p.spec = finish(c, p.limits, "plot: no spec file given");
  if (p.x.empty() || p.y.empty())
    throw UsageError("plot needs --x JOINT and --y JOINT (the two joints to vary)");
  if (p.output.empty())
    throw UsageError("plot needs -o FILE.svg (kinegen plot --help lists the options)");
  return p;
}

std::optional<ConvertArgs> parse_convert_args(const std::vector<std::string>& args) {
  ConvertArgs p;
  Common c;
  CLI::App app(
      "Writes the arm of a URDF file as a DH robot spec (robots/*.yaml) with base and tool "
      "frames,\nand checks it: FK and J of the spec against the URDF's at random "
      "configurations.",
      "kinegen convert");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.allow_extras();
  app.footer(
      "exit status: 0 success, 1 internal error or output not writable, 2 bad input or usage");
  app.get_formatter()->column_width(30);
  app.add_option("URDF", c.spec, "the URDF file (*.urdf), e.g. ur5.urdf")->type_name("");
  add_import(app, p.import);
  app.add_option("-o,--output", p.output, "the spec to write (default: stdout)")
      ->type_name("FILE.yaml");
  app.add_option("--convention", p.convention, "standard (default) or modified (Craig)")
      ->type_name("C");
  app.add_flag("-q,--quiet", p.quiet, "no residual line on stderr");
  if (!run(app, c, args, " for convert")) return std::nullopt;
  Limits unused;
  p.spec = finish(c, unused, "convert: no URDF file given");
  if (p.convention != "standard" && p.convention != "modified")
    throw UsageError("--convention must be standard or modified; found '" + p.convention + "'");
  return p;
}

}  // namespace kinegen::cli
