#include "plot/analysis_plots.hpp"

#include <stdexcept>

namespace kinegen {

void write_analysis_plots(Analysis&, const std::string&) {
  throw std::runtime_error("--plots is not implemented yet");
}

}  // namespace kinegen
