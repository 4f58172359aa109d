// Writes a file through a temporary in the same directory, renamed into place only when complete,
// so an interrupted or failing run leaves the previous file byte-identical.
#pragma once

#include <stdexcept>
#include <string>

namespace kinegen {

// The output could not be written (unwritable directory, full disk, ...); what() names the path
// and the reason. The previous file, if any, is untouched.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws OutputError. The temporary (".NAME.tmp.PID" beside the target, created exclusively, never
// through a symlink) is flushed to disk before the rename, and removed on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// Creates `dir` and its missing parents (like mkdir -p) for the output given by `option` ("-o",
// "--plots"). Throws OutputError naming the first directory that cannot be created and why
// ("cannot create the directory '/proc/nope' (-o): '/proc' does not accept new directories").
void create_output_directories(const std::string& dir, const std::string& option);

// Removes the temporary being written, if any. Async-signal-safe: for the signal handlers and the
// --max-seconds watchdog, which end the process without unwinding.
void remove_output_temporary();

// SIGINT, SIGTERM, SIGHUP and SIGQUIT remove a temporary being written, then end the process as
// the signal would have. (SIGKILL cannot be caught: it may leave a stray temporary, never a
// half-written target.) Call once from main.
void install_output_signal_cleanup();

}  // namespace kinegen
