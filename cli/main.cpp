#include <iostream>

#include "cli/process_memory.hpp"
#include "cli/run.hpp"

int main(int argc, char** argv) {
  stillpoint::tune_process_memory();
  // Reports go through std::cout only: its own buffer, not a stdio call per insertion.
  std::ios::sync_with_stdio(false);
  return stillpoint::run(argc, argv, std::cout, std::cerr);
}
