/// \file BenchOutputCost.cpp
/// \brief What the outputs cost a run (issue 16, point 2): the same explicit DE chain stepped by
/// the same solver (SolverFactory, the scene's Piro list) without an observer ("bare"), with the
/// chain observer writing every 1000 steps and writing every step, interleaved in one process,
/// several repetitions. A performance tool, not a test (docs/performance.md, "Output cost").
///
/// usage: bench_output_cost SCENE.xml N STEPS DT REPETITIONS [INTERVAL...]
///   (default intervals 1000 and 1; 0 stands for bare). Prints one row per repetition and mode:
///   CPU and wall seconds of the solve (setup excluded; the model is built anew each time) and
///   the CPU ratio to the bare solve of the same repetition.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/io/ChainOutputObserver.hpp"
#include "grainbridge/solvers/SolverFactory.hpp"

using namespace grainbridge;

namespace {

struct Timing {
  double cpu = 0.0, wall = 0.0;
};

/// One solve of the scene's chain; \p interval 0: no observer.
Timing solve(const Teuchos::ParameterList& scene, int interval, const RCP<const Comm>& comm) {
  Teuchos::ParameterList de = scene.sublist("Discrete Elements");
  auto model = Teuchos::rcp(new dem::ParticleChainModel(de, comm));
  Teuchos::RCP<io::ChainOutputObserver> observer;
  const std::string dir = "/tmp/bench_output_cost_" + std::to_string(interval);
  if (interval > 0) {
    if (comm->getRank() == 0) {
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
    }
    comm->barrier();
    observer = Teuchos::rcp(new io::ChainOutputObserver(model, dir, interval));
  }
  auto piro = Teuchos::rcp(new Teuchos::ParameterList(scene.sublist("Piro")));
  auto solver = solvers::SolverFactory().createSolver(piro, model, observer);
  auto in = solver->createInArgs();
  auto out = solver->createOutArgs();
  comm->barrier();
  const std::clock_t c0 = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  solver->evalModel(in, out);
  if (nonnull(observer)) observer->finish();
  Timing t;
  t.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard guard(&argc, &argv);
  if (argc < 6) {
    std::cerr << "usage: bench_output_cost SCENE.xml N STEPS DT REPETITIONS [INTERVAL...]\n";
    return 2;
  }
  auto comm = Tpetra::getDefaultComm();
  auto scene = Teuchos::getParametersFromXmlFile(argv[1]);
  const int n = std::stoi(argv[2]), steps = std::stoi(argv[3]), reps = std::stoi(argv[5]);
  const double dt = std::stod(argv[4]);
  std::vector<int> intervals = {1000, 1};
  if (argc > 6) intervals.clear();
  for (int i = 6; i < argc; ++i) intervals.push_back(std::stoi(argv[i]));
  scene->sublist("Discrete Elements").set("Number of Particles", n);
  Teuchos::ParameterList& cd = scene->sublist("Piro").sublist("Central Difference");
  cd.set("Time Step", dt);
  cd.set("Final Time", steps * dt);
  cd.set("Check Time Step", false);
  const bool root = comm->getRank() == 0;
  if (root) std::printf("N = %d, %d steps of %g s, %d rank(s)\nrep mode cpu_s wall_s cpu_ratio_to_bare\n", n, steps, dt, comm->getSize());
  for (int r = 0; r < reps; ++r) {
    const Timing bare = solve(*scene, 0, comm);
    if (root) std::printf("%d bare %.3f %.3f 1\n", r, bare.cpu, bare.wall);
    for (int interval : intervals) {
      const Timing t = solve(*scene, interval, comm);
      if (root) std::printf("%d interval_%d %.3f %.3f %.4f\n", r, interval, t.cpu, t.wall, t.cpu / bare.cpu);
      std::fflush(stdout);
    }
  }
  return 0;
}
