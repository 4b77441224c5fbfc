// The impact command line (SCENE.md "Command line"): a thin main over the
// engine library. Exit status: 0 completed, 2 bad input (nothing written),
// 3 unstable (diagnostic on stderr and in summary.json), 4 an output cannot
// be written.
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return impact::cli_main(args, std::cout, std::cerr);
}
