// The spec parser's entry points: reading the file, and the top level of the spec (name,
// convention, description), handing the DH table and the frames to their front ends.
#include "spec/spec_parser.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "spec/dh_front_end.hpp"
#include "spec/frame_entries.hpp"
#include "spec/names.hpp"
#include "spec/spec_error.hpp"
#include "spec/spec_reader.hpp"

namespace kinegen {
namespace {

using namespace spec_detail;

void read_spec(SpecReader& r, const std::string& text) {
  const YAML::Node loaded = load_guarded(text, r.file);
  RobotSpec& spec = r.spec;
  spec.file = r.file;
  spec.source_text = text;
  const YAML::Node& root = loaded;
  check_keys(
      r.file, root,
      {"name", "convention", "parameters", "joints", "task_rows", "base", "tool", "description"},
      "robot spec");

  if (!root["name"]) throw SpecError(r.file, {1, 1}, "missing 'name' (e.g. name: ur5)");
  const YAML::Node name = root["name"];
  spec.name = trim(r.scalar(name, "name", "a name such as ur5"));
  if (const std::string bad = robot_name_problem(spec.name); !bad.empty()) r.fail(name, bad);

  if (const YAML::Node d = root["description"])
    if (!d.IsNull()) r.scalar(d, "description", "a line of text", kMaxSpecBytes);

  if (const YAML::Node c = root["convention"]) {
    const std::string s = trim(r.scalar(c, "convention", "standard or modified"));
    if (s == "standard")
      spec.convention = Convention::Standard;
    else if (s == "modified")
      spec.convention = Convention::Modified;
    else
      r.fail(c, "convention must be 'standard' or 'modified'; found '" + s + "'" +
                    did_you_mean(s, {"standard", "modified"}));
  }

  if (const YAML::Node ps = root["parameters"]) read_parameters(r, ps);

  const YAML::Node js = root["joints"];
  if (!js) throw SpecError(r.file, {1, 1}, "missing 'joints' (a list of DH rows, base to tool)");
  read_joints(r, js);

  if (const YAML::Node tr = root["task_rows"])
    read_task_rows(r, tr);
  else
    spec.task_rows = {0, 1, 2, 3, 4, 5};

  if (const YAML::Node b = root["base"]) spec.base = read_frame(r, b, "base");
  if (const YAML::Node t = root["tool"]) spec.tool = read_frame(r, t, "tool");

  for (const auto& p : spec.parameters)
    if (!r.used.count(p.name))
      spec.warnings.push_back(spec_diagnostic(
          r.file, p.pos,
          "warning: parameter '" + p.name + "' is defined but not used by any joint"));
}

struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<GiNaC::numeric> parse_exact_decimal(const std::string& s) {
  try {
    return checked_number(s, "");
  } catch (const ValueError&) {
    return std::nullopt;
  }
}

RobotSpec parse_robot_spec_text(const std::string& text, const std::string& file) {
  spec_detail::SpecReader r(file);
  read_spec(r, text);
  return std::move(r.spec);
}

RobotSpec parse_robot_spec_file(const std::string& path) {
  if (path.empty()) throw SpecError("kinegen", {}, "the spec path is empty");
  FileDescriptor f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) {
    const int e = errno;
    std::string why = e == ENOENT    ? "no such file"
                      : e == EACCES  ? "permission denied (the file is not readable)"
                      : e == ENOTDIR ? "a part of the path is not a directory"
                                     : std::strerror(e);
    throw SpecError(path, {}, "cannot open the robot spec: " + why);
  }
  struct stat st {};
  if (::fstat(f.fd, &st) == 0) {
    if (S_ISDIR(st.st_mode))
      throw SpecError(
          path, {},
          "is a directory, not a robot spec file (give a .yaml file such as robots/ur5.yaml)");
    if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMaxSpecBytes)
      throw SpecError(path, {},
                      spec_detail::too_large_message(static_cast<std::size_t>(st.st_size)));
  }
  std::string text;
  char buf[65536];
  while (text.size() <= kMaxSpecBytes) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      throw SpecError(path, {},
                      std::string("cannot read the robot spec: ") +
                          (e == EISDIR ? "it is a directory" : std::strerror(e)));
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  if (text.size() > kMaxSpecBytes)
    throw SpecError(path, {}, spec_detail::too_large_message(text.size()));
  return parse_robot_spec_text(text, path);
}

}  // namespace kinegen
