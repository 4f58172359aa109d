#include "cli/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

namespace kinegen {

namespace {

// The temporary being written, for the signal handler (async-signal-safe: a fixed buffer).
char g_tmp_path[4096];
volatile std::sig_atomic_t g_tmp_active = 0;

void set_active_tmp(const std::string& p) {
  if (p.size() >= sizeof g_tmp_path) return;  // too long to register; the write still works
  std::memcpy(g_tmp_path, p.c_str(), p.size() + 1);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_tmp_active = 1;
}

void clear_active_tmp() {
  g_tmp_active = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
}

extern "C" void cleanup_and_reraise(int sig) {
  remove_output_temporary();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw OutputError("cannot " + what + " '" + path + "': " + std::strerror(err));
}

// Temporaries of this target left behind by killed runs: ".NAME.tmp.PID" of a process that is
// gone. (A SIGKILL between creating the temporary and the rename leaves one.)
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& filename) {
  namespace fs = std::filesystem;
  const std::string prefix = "." + filename + ".tmp.";
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string digits = n.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH)
      continue;  // alive, or not ours to judge
    ::unlink(it->path().c_str());
  }
}

// Why creating `name` (a file or directory) inside `parent` failed with errno `err`, in words.
std::string creation_failure(const std::string& parent, const char* what, int err) {
  if (err == ENOENT) {
    struct stat st {};
    if (::stat(parent.c_str(), &st) != 0) return "the directory '" + parent + "' does not exist";
    // The parent exists, yet mkdir/open say ENOENT: a file system such as /proc or /sys.
    return "'" + parent + "' does not accept new " + what + " (" + std::strerror(err) + ")";
  }
  if (err == ENOTDIR) return "a part of the path '" + parent + "' is not a directory";
  return std::strerror(err);
}

std::string parent_text(const std::filesystem::path& p) {
  const std::filesystem::path parent = p.parent_path();
  return parent.empty() ? "." : parent.string();
}

}  // namespace

void create_output_directories(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  // One component at a time, so that the message names the directory that could not be made
  // (std::filesystem::create_directories reports only the whole path, or throws).
  fs::path so_far;
  for (const fs::path& part : fs::path(dir)) {
    so_far /= part;
    if (part.empty() || part == "." || part == "/") continue;
    const std::string p = so_far.string();
    auto fail_here = [&](const std::string& why) {
      throw OutputError("cannot create the directory '" + p + "' (" + option + "): " + why);
    };
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) fail_here("it exists and is not a directory");
      continue;
    }
    if (errno != ENOENT) fail_here(std::strerror(errno));
    if (::mkdir(p.c_str(), 0777) != 0 && errno != EEXIST)
      fail_here(creation_failure(parent_text(so_far), "directories", errno));
  }
}

void remove_output_temporary() {
  if (g_tmp_active) ::unlink(g_tmp_path);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty())
    throw OutputError("cannot write '" + path + "': it names a directory");
  // An existing device or pipe (-o /dev/stdout) is written directly: there is nothing to replace.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputError("cannot write '" + path + "': it is a directory");
    if (!S_ISREG(st.st_mode)) {
      const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      if (fd < 0) fail("write", path, errno);
      const char* p = content.data();
      std::size_t left = content.size();
      while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
          const int e = errno;
          ::close(fd);
          fail("write", path, e);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
      }
      ::close(fd);
      return;
    }
  }
  const fs::path dir = target.parent_path();
  const std::string tmp =
      (dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()))).string();

  set_active_tmp(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) {
    const int e = errno;
    clear_active_tmp();
    if (e == ENOENT || e == ENOTDIR)
      throw OutputError("cannot write '" + path +
                        "': " + creation_failure(parent_text(target), "files", e));
    fail("write a temporary file in the directory of", path, e);
  }
  auto abandon = [&](const char* what, int e) {
    ::close(fd);
    ::unlink(tmp.c_str());
    clear_active_tmp();
    fail(what, path, e);
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) abandon("write", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    clear_active_tmp();
    fail("write", path, e);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    clear_active_tmp();
    fail("rename a temporary into", path, e);
  }
  clear_active_tmp();
  remove_stale_temporaries(dir, target.filename().string());
}

void install_output_signal_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction sa {};
    sa.sa_handler = cleanup_and_reraise;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    struct sigaction old {};
    // Keep an inherited "ignore" (nohup): a signal the parent chose to ignore stays ignored.
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace kinegen
