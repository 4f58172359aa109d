// Test support: running the real kinegen binary, temporary directories, directory snapshots.
#pragma once

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace kinegen::test {

namespace fs = std::filesystem;

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliResult {
  int status = -1;  // exit status, or -1 if killed by a signal
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `prefix kinegen args` in `cwd` through the shell, capturing stdout and stderr apart.
inline CliResult run_kinegen(const std::string& args, const fs::path& cwd = KINEGEN_SOURCE_DIR,
                             const std::string& prefix = "") {
  std::string err_path = (fs::temp_directory_path() / "kinegen-stderr-XXXXXX").string();
  const int fd = mkstemp(err_path.data());
  CliResult r;
  if (fd < 0) return r;
  close(fd);
  // The shell opens the stderr file before `prefix` (setpriv) drops privileges.
  const std::string cmd = "cd " + shell_quote(cwd.string()) + " && " + prefix +
                          shell_quote(KINEGEN_EXE) + " " + args + " 2>" + shell_quote(err_path);
  if (FILE* p = popen(cmd.c_str(), "r")) {
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    const int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  r.err = read_file(err_path);
  std::error_code ec;
  fs::remove(err_path, ec);
  return r;
}

// Starts kinegen with `args` (no shell), stdout and stderr to /dev/null; returns its pid.
inline pid_t spawn_kinegen(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* null = std::fopen("/dev/null", "w");
    if (null) {
      dup2(fileno(null), 1);
      dup2(fileno(null), 2);
    }
    std::vector<char*> argv;
    std::string exe = KINEGEN_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

inline std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

inline void write_file(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "kinegen-test-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(path, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_directory())
        fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  bool empty() const { return fs::is_empty(path); }
};

// Every file under dir (relative path -> bytes), hidden ones included; directories as "DIR/".
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  if (!fs::exists(dir)) return s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_directory())
      s[rel + "/"] = "";
    else
      s[rel] = read_file(e.path());
  }
  return s;
}

// Root reads and writes everything: run as an unprivileged user to test permissions. "" when not
// root; "-" when root and setpriv is missing (skip the test then).
inline std::string unprivileged_prefix() {
  if (geteuid() != 0) return "";
  if (std::system("setpriv --reuid=65534 --regid=65534 --clear-groups true >/dev/null 2>&1") != 0)
    return "-";
  return "setpriv --reuid=65534 --regid=65534 --clear-groups ";
}

}  // namespace kinegen::test
