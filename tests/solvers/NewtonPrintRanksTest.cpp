// Which rank prints the Newton iterations ("Newton -> Print Iterations"): rank 0 of the model's
// communicator, not of MPI_COMM_WORLD. MPI_COMM_WORLD is split so that every rank holds a model
// of its own on a one-rank communicator; every rank is then rank 0 of its model and must print
// its Newton lines. (With the world's rank, only world rank 0 would print.)
#include <gtest/gtest.h>

#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "../dem/ChainFixtures.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"

using namespace grainbridge;

namespace {

/// A 4-particle linear chain, clamped at the left and pulled at the right end, on a one-rank
/// communicator of its own (MPI_COMM_WORLD split by rank).
Teuchos::RCP<dem::ParticleChainModel> modelOnOwnRank() {
  const auto world = Tpetra::getDefaultComm();
  const auto own = world->split(world->getRank(), 0);
  EXPECT_EQ(own->getSize(), 1);
  auto de = test::chainList(4, "Linear");
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  test::load(de, "pull", {3}, "x", 1e-3);
  return Teuchos::rcp(new dem::ParticleChainModel(de, own));
}

/// Runs \p piro on a model of every rank's own and checks that every rank printed its Newton
/// lines; the count of ranks that did is agreed over the world, so that rank 0 (which prints the
/// GoogleTest report) also fails when another rank printed nothing.
void expectEveryRankPrints(Teuchos::ParameterList piro) {
  piro.sublist("Newton").set("Print Iterations", true);
  auto model = modelOnOwnRank();
  testing::internal::CaptureStdout();
  test::solveFinalState(model, piro);
  const std::string printed = testing::internal::GetCapturedStdout();
  const auto world = Tpetra::getDefaultComm();
  const int here = printed.find("  Newton 0  ||F|| = ") != std::string::npos ? 1 : 0;
  int ranksThatPrinted = 0;
  Teuchos::reduceAll<int, int>(*world, Teuchos::REDUCE_SUM, here, Teuchos::outArg(ranksThatPrinted));
  EXPECT_EQ(here, 1) << "world rank " << world->getRank() << " (rank 0 of its model) printed:\n" << printed;
  EXPECT_EQ(ranksThatPrinted, world->getSize())
      << "ranks that printed their Newton lines: " << ranksThatPrinted << " of " << world->getSize();
}

}  // namespace

TEST(NewtonPrintIterations, EveryModelsRankZeroPrintsNewmark) {
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Newmark");
  piro.sublist("Newmark").set("Time Step", 1e-4);
  piro.sublist("Newmark").set("Final Time", 2e-4);
  expectEveryRankPrints(piro);
}

TEST(NewtonPrintIterations, EveryModelsRankZeroPrintsStaticLoadStepping) {
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "NOX");
  piro.sublist("Load Stepping").set("Number of Steps", 2);
  expectEveryRankPrints(piro);
}
