// The partitioned solution of the coupled model (PartitionedSolver on the blocks of
// CoupledModelEvaluator::blocks(): block 0 = the free particle dofs, block 1 = the free node
// dofs) against the monolithic one (the scene's Piro list through SolverFactory), on the seed
// scenes input/coupled_axial_bridging_scale.xml and input/coupled_transverse_bridging_scale.xml
// (5 load steps each, Hertz-Mindlin glued grains, 4 micropolar elements, Bridging Scale,
// Homogenized). Checked: the relative difference of the final states (2-norm of the difference
// over the 2-norm of the monolithic state, all free dofs) and a bound on the outer iterations of
// every load step, for IQN-ILS and (axial only: the transverse scene is the bending-dominated
// split it cannot do) Aitken. This executable also runs on 2 ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/solvers/PartitionedSolver.hpp"

#ifndef GB_SOURCE_DIR
#error "GB_SOURCE_DIR (the project's source directory) must be defined"
#endif

using namespace grainbridge;

namespace {

Teuchos::RCP<Teuchos::ParameterList> readScene(const std::string& name) {
  return Teuchos::getParametersFromXmlFile(std::string(GB_SOURCE_DIR) + "/input/" + name);
}

Teuchos::RCP<coupling::CoupledModelEvaluator> buildModel(const Teuchos::ParameterList& scene) {
  Teuchos::ParameterList copy(scene);  // the model validates (and fills in) its lists
  return Teuchos::rcp(new coupling::CoupledModelEvaluator(
      copy.sublist("Discrete Elements"), copy.sublist("Micropolar Continuum"), copy.sublist("Coupling"),
      Tpetra::getDefaultComm()));
}

struct Partitioned {
  std::vector<double> x;
  solvers::SolverStatistics stats;
  std::vector<int> perStep;
};

Partitioned solvePartitioned(const Teuchos::ParameterList& scene, const Teuchos::ParameterList& part) {
  auto model = buildModel(scene);
  auto piro = Teuchos::rcp(new Teuchos::ParameterList(scene.sublist("Piro")));
  auto pp = Teuchos::rcp(new Teuchos::ParameterList(part));
  solvers::PartitionedSolver solver(piro, pp, model, model->blocks(), Teuchos::null);
  auto in = solver.createInArgs();
  auto out = solver.createOutArgs();
  auto x = Thyra::createMember(model->get_x_space());
  out.set_g(0, x);
  solver.evalModel(in, out);
  return {test::gatherAll(*x), solver.statistics(), solver.outerIterationsPerStep()};
}

double relativeDifference(const std::vector<double>& x, const std::vector<double>& ref) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < ref.size(); ++i) {
    num += (x[i] - ref[i]) * (x[i] - ref[i]);
    den += ref[i] * ref[i];
  }
  return std::sqrt(num / den);
}

Teuchos::ParameterList partitionedList(const std::string& relaxation, double tolerance) {
  Teuchos::ParameterList p("Partitioned");
  p.set("Relaxation", relaxation);
  p.set("Tolerance", tolerance);
  return p;
}

/// Solves \p sceneFile monolithically (with the Newton Relative Tolerance \p newtonTol) and
/// partitioned with \p part; checks the agreement and the outer iteration bound.
void check(const std::string& sceneFile, double newtonTol, const Teuchos::ParameterList& part,
           double agreement, int bound) {
  auto scene = readScene(sceneFile);
  scene->sublist("Piro").sublist("Newton").set("Relative Tolerance", newtonTol);
  solvers::SolverStatistics mono;
  const auto ref = test::solveFinalState(buildModel(*scene), scene->sublist("Piro"), &mono);
  const auto r = solvePartitioned(*scene, part);
  ASSERT_EQ(r.x.size(), ref.size());
  const double diff = relativeDifference(r.x, ref);
  std::ostringstream os;
  os << "[verification] " << sceneFile << ", partitioned " << part.get<std::string>("Relaxation")
     << " (Tolerance " << part.get<double>("Tolerance") << ") vs monolithic (Newton Relative Tolerance "
     << newtonTol << ", " << mono.newtonIterations << " Newton iterations) on "
     << Tpetra::getDefaultComm()->getSize() << " rank(s): relative difference " << diff
     << "; outer iterations per step";
  for (int i : r.perStep) os << " " << i;
  os << " (max " << r.stats.maxPartitionedIterations << ", bound " << bound << "), block Newton iterations "
     << r.stats.newtonIterations;
  if (Tpetra::getDefaultComm()->getRank() == 0) std::cout << os.str() << "\n";
  EXPECT_LT(diff, agreement) << sceneFile;
  EXPECT_LE(r.stats.maxPartitionedIterations, bound) << sceneFile;
  EXPECT_EQ(r.stats.steps, 5);
}

}  // namespace

// Axial scene: measured 4 outer iterations in every load step with IQN-ILS and with Aitken
// (1 and 2 ranks), relative difference to the monolithic solution ~1.5e-15. The monolithic
// Newton runs at Relative Tolerance 1e-14 here (the scene's 1e-10 would limit the agreement to
// about that level); the partitioned Tolerance is the default 1e-12. Bound: measured + 50 %.
TEST(PartitionedCoupling, AxialSceneAgreesWithTheMonolithicSolution) {
  for (const std::string rel : {"IQN-ILS", "Aitken"})
    check("coupled_axial_bridging_scale.xml", 1e-14, partitionedList(rel, 1e-12), 1e-10, 6);
}

// Transverse scene: NOT solved yet. IQN-ILS (with the stiffness-diagonal scaling) brings ||f||
// from 2e-8 N to ~1e-11 N within ~15 outer iterations and then stagnates there (interface
// updates ~1e-10 relative) far above Tolerance 1e-9 x F_ref = 2e-17 N; also with the block
// Newton at Relative Tolerance 1e-14, and also for Tolerance 1e-6 (docs/solvers.md). The test
// pins down that the solver stops with the RunError instead of returning an unconverged state
// (30 outer iterations to keep it short; 200 fail the same way).
TEST(PartitionedCoupling, TransverseSceneStopsWithARunError) {
  auto scene = readScene("coupled_transverse_bridging_scale.xml");
  auto part = partitionedList("IQN-ILS", 1e-9);
  part.set("Maximum Iterations", 30);
  try {
    solvePartitioned(*scene, part);
    FAIL() << "the transverse scene converged partitioned: update this test and docs/solvers.md";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge in 30 outer iterations"), std::string::npos)
        << e.what();
  }
}
