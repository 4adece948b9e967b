// grainbridge: concurrent DE / micropolar FE multiscale simulation driver.
#include <Tpetra_Core.hpp>

#include "SceneRunner.hpp"

int main(int argc, char** argv) {
  Tpetra::ScopeGuard mpi(&argc, &argv);
  return grainbridge::app::SceneRunner::main(argc, argv);
}
