#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace kinegen::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int analyze(const std::vector<std::string>& args);
int generate(const std::vector<std::string>& args);
int plot(const std::vector<std::string>& args);     // plot_command.cpp
int convert(const std::vector<std::string>& args);  // convert_command.cpp

}  // namespace kinegen::cli
