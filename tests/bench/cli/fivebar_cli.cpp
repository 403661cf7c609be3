// The `simulate` command alone, in a binary that links no GL (scripts/bench.sh only): the
// same runSimulateCommand as `fivebar-headless simulate`, to separate the command's own
// end-to-end time from the start-up cost of fivebar-headless, which loads libOSMesa and
// with it libLLVM (~50 ms of CPU before main on this machine).
#include "io/simulate_command.hpp"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return fivebar::runSimulateCommand(args, std::cout, std::cerr);
}
