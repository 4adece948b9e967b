/// \file BenchOutputCost.cpp
/// \brief What the outputs cost a run (issue 16, point 2): the same explicit DE chain stepped by
/// the same solver (SolverFactory, the scene's Piro list) without an observer ("bare"), with the
/// chain observer writing every 1000 steps and writing every step, interleaved in one process,
/// several repetitions. A performance tool, not a test (docs/performance.md, "Output cost").
///
/// usage: bench_output_cost SCENE.xml N STEPS DT REPETITIONS [MODE...]
///   MODE: 0 for bare, else the observer's Output Interval (default: 0 1000 1). Prints one row
///   per repetition and mode: CPU seconds of the setup (model, observer, solver) and of the
///   solve, wall seconds of the solve, and the solve's CPU ratio to the bare solve of the same
///   repetition (when bare is among the modes and comes first), then the CPU seconds spent in
///   the observer's calls and finish() and their share of the rest of the same solve (the
///   stepping), a ratio the VM's drift between solves does not enter. With the single mode 0 the
///   process is "the bare run" whose whole CPU time drivers/bench/output_cost.sh compares
///   with that of `grainbridge` itself.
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
#include "grainbridge/solvers/PiroStyleSolver.hpp"
#include "grainbridge/solvers/SolverFactory.hpp"

using namespace grainbridge;

namespace {

struct Timing {
  double setup = 0.0, cpu = 0.0, wall = 0.0;
  double observer = 0.0;  ///< CPU seconds inside the observer's calls and finish()
};

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Passes every observation on to \p inner and adds the CPU time of each call: the observer's
/// own share of one solve, measured within it, so that the VM's drift between solves (up to
/// ~25 % within minutes) does not enter the ratio observer / (solve - observer).
class TimedObserver : public Piro::ObserverBase<double> {
 public:
  TimedObserver(Teuchos::RCP<Piro::ObserverBase<double>> inner, double& seconds)
      : inner_(std::move(inner)), seconds_(seconds) {}
  void observeSolution(const Thyra::VectorBase<double>& x) override { time([&] { inner_->observeSolution(x); }); }
  void observeSolution(const Thyra::VectorBase<double>& x, double t) override {
    time([&] { inner_->observeSolution(x, t); });
  }
  void observeSolution(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot, double t) override {
    time([&] { inner_->observeSolution(x, xDot, t); });
  }
  void observeSolution(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                       const Thyra::VectorBase<double>& xDotDot, double t) override {
    time([&] { inner_->observeSolution(x, xDot, xDotDot, t); });
  }

 private:
  template <class F>
  void time(F&& call) {
    const double c0 = cpuSeconds();
    call();
    seconds_ += cpuSeconds() - c0;
  }
  Teuchos::RCP<Piro::ObserverBase<double>> inner_;
  double& seconds_;
};

/// One solve of the scene's chain; \p interval 0: no observer.
Timing solve(const Teuchos::ParameterList& scene, int interval, const RCP<const Comm>& comm) {
  const double s0 = cpuSeconds();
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
    // As the grainbridge driver does for its transient solvers: the last step is known.
    observer->setFinalTime(scene.sublist("Piro").sublist("Central Difference").get<double>("Final Time"));
  }
  auto piro = Teuchos::rcp(new Teuchos::ParameterList(scene.sublist("Piro")));
  Timing t;
  Teuchos::RCP<Piro::ObserverBase<double>> timed;
  if (nonnull(observer)) timed = Teuchos::rcp(new TimedObserver(observer, t.observer));
  auto solver = solvers::SolverFactory().createSolver(piro, model, timed);
  // As the driver does: a stepper that keeps its previous state hands over the last good one.
  if (nonnull(observer))
    if (auto* own = dynamic_cast<solvers::PiroStyleSolver*>(solver.get())) solvers::connectLastGood(*own, *observer);
  auto in = solver->createInArgs();
  auto out = solver->createOutArgs();
  t.setup = cpuSeconds() - s0;
  comm->barrier();
  const double c0 = cpuSeconds();
  const auto w0 = std::chrono::steady_clock::now();
  solver->evalModel(in, out);
  if (nonnull(observer)) {
    const double f0 = cpuSeconds();
    observer->finish();
    t.observer += cpuSeconds() - f0;
  }
  t.cpu = cpuSeconds() - c0;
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
  std::vector<int> modes = {0, 1000, 1};
  if (argc > 6) modes.clear();
  for (int i = 6; i < argc; ++i) modes.push_back(std::stoi(argv[i]));
  scene->sublist("Discrete Elements").set("Number of Particles", n);
  Teuchos::ParameterList& cd = scene->sublist("Piro").sublist("Central Difference");
  cd.set("Time Step", dt);
  cd.set("Final Time", steps * dt);
  cd.set("Check Time Step", false);
  const bool root = comm->getRank() == 0;
  if (root)
    std::printf("N = %d, %d steps of %g s, %d rank(s)\nrep mode setup_cpu_s solve_cpu_s solve_wall_s cpu_ratio_to_bare "
                "observer_cpu_s observer_share\n", n, steps, dt, comm->getSize());
  for (int r = 0; r < reps; ++r) {
    double bare = 0.0;
    for (int mode : modes) {
      const Timing t = solve(*scene, mode, comm);
      if (mode == 0) bare = t.cpu;
      const std::string name = mode == 0 ? std::string("bare") : "interval_" + std::to_string(mode);
      if (root) {
        std::printf("%d %s %.3f %.3f %.3f ", r, name.c_str(), t.setup, t.cpu, t.wall);
        if (bare > 0.0) std::printf("%.4f", t.cpu / bare); else std::printf("-");
        // The observer against the stepping of the same solve: 1 + share is the observed run's
        // cost relative to its own bare stepping.
        if (mode == 0) std::printf(" - -\n");
        else std::printf(" %.3f %.4f\n", t.observer, t.observer / (t.cpu - t.observer));
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
