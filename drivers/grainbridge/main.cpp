// grainbridge: concurrent DE / micropolar FE multiscale simulation driver.
#include <cstring>
#include <iostream>

#include <Tpetra_Core.hpp>

#include "SceneRunner.hpp"
#include "grainbridge/core/AllocatorPolicy.hpp"

int main(int argc, char** argv) {
  // Answer --help before Kokkos sees the command line (it would print its own help first).
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::cout << grainbridge::app::SceneRunner::usage();
      return 0;
    }
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--print-parameters")) {
      grainbridge::app::SceneRunner::printReference(std::cout);
      return 0;
    }
  grainbridge::reuseFreedMemory();  // before the first large allocation
  Tpetra::ScopeGuard mpi(&argc, &argv);
  return grainbridge::app::SceneRunner::main(argc, argv);
}
