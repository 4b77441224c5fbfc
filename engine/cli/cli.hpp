// The command line as a function, so that tests can call it in-process.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace impact {

// Parses `args` (without the program name, with CLI11) and runs the command.
// Returns the exit status (README "Outputs"): 0 completed, 1 internal error,
// 2 bad input, usage or out of memory (the message on `err`, nothing
// written), 3 unstable run, 4 an output cannot be written, 130 / 143
// interrupted by SIGINT / SIGTERM (handlers installed while a run goes).
int cli_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace impact
