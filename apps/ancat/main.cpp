// ancat command line: parses arguments, calls the library, maps errors to exit codes
// (0 success, 1 numerical failure, 2 bad input or usage).

#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  return ancat::app::run_cli(std::vector<std::string>(argv, argv + argc), false);
}
