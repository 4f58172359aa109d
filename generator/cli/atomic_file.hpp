// Writes a file through a temporary in the same directory, renamed into place only when complete,
// so an interrupted or failing run leaves the previous file byte-identical.
#pragma once

#include <string>

namespace kinegen {

void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace kinegen
