// The `simulate` command of the headless binary:
//   fivebar-headless simulate --scenario FILE.json [--csv OUT.csv]
// FILE is a path (stdin is not read); OUT "-" (the default) writes the CSV to `out`. The scenario is parsed and validated
// completely before anything runs or any file is created.
// Exit codes: 0 ok, 1 invalid scenario / simulation failure / cannot write, 2 usage error.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace fivebar {

// `args` are the words after the program name; a leading "simulate" is skipped.
int runSimulateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace fivebar
