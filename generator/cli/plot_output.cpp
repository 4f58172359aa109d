#include "cli/plot_output.hpp"

#include "cli/atomic_file.hpp"
#include "plot/analysis_plots.hpp"

namespace kinegen {

std::vector<std::string> write_analysis_plots(Analysis& a, const std::string& dir) {
  // The directory first, as before the plots were data: a bad --plots fails before the drawing.
  create_output_directories(dir, "--plots");
  std::vector<std::string> written;
  for (const auto& [path, svg] : analysis_plot_files(a, dir)) {
    write_file_atomically(path, svg);
    written.push_back(path);
  }
  return written;
}

}  // namespace kinegen
