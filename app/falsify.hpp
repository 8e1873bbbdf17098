// quadtwist CLI — `falsify` (docs/falsify.md): the command's arguments.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "commands.hpp"

namespace quadtwist::app {

struct FalsifyArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  int jobs = 0;
  std::int64_t budget = 0;  ///< > 0: replaces falsify.optimizer.max_evaluations
  std::int64_t runs = 0;    ///< > 0: replaces falsify.runs
  std::string algorithm;    ///< not empty: replaces falsify.optimizer.algorithm
  bool resume = false;
  bool quiet = false, no_plots = false;
  bool no_html = false;
};
int cmd_falsify(const FalsifyArgs& a);

}  // namespace quadtwist::app
