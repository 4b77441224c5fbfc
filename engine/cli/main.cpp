// The impact command line (SCENE.md "Command line"): a thin main over the
// engine library. Exit status: cli.hpp (README "Outputs").
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return impact::cli_main(args, std::cout, std::cerr);
}
