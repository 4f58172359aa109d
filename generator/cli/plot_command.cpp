#include "cli/commands.hpp"

namespace kinegen::cli {

int plot(const std::vector<std::string>&) { throw UsageError("plot is not implemented yet"); }

}  // namespace kinegen::cli
