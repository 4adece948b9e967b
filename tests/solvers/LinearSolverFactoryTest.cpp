// createLinearSolveFactory: Amesos2 reuses its symbolic factorization for a W that keeps its
// pattern (Refactorization Policy NoPivotOnRefactorization unless the scene sets one), and the
// refactorized solves are still exact: a tridiagonal system whose values change between solves
// (the second matrix needs other pivots: its diagonal changes sign) is solved to round-off each
// time, against the residual computed independently.
#include <gtest/gtest.h>

#include <cmath>

#include <Ifpack2_Preconditioner.hpp>
#include <Thyra_BelosLinearOpWithSolve.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include "ModelTesting.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/solvers/LinearSolverFactory.hpp"

using namespace grainbridge;

namespace {

constexpr int kN = 60;

/// Tridiagonal A(i,i) = diag(i), A(i,i+-1) = -1, filled into the same matrix object each time.
void fill(CrsMatrix& A, double (*diag)(int)) {
  A.resumeFill();
  for (LO i = 0; i < kN; ++i) {
    const GO row = A.getRowMap()->getGlobalElement(i);
    std::vector<GO> cols;
    std::vector<double> vals;
    for (GO c = std::max<GO>(0, row - 1); c <= std::min<GO>(kN - 1, row + 1); ++c) {
      cols.push_back(c);
      vals.push_back(c == row ? diag(static_cast<int>(row)) : -1.0);
    }
    if (A.isStaticGraph() || A.getNumEntriesInLocalRow(i) > 0)
      A.replaceGlobalValues(row, static_cast<LO>(cols.size()), vals.data(), cols.data());
    else
      A.insertGlobalValues(row, static_cast<LO>(cols.size()), vals.data(), cols.data());
  }
  A.fillComplete();
}

}  // namespace

TEST(LinearSolverFactory, Amesos2ReusesTheSymbolicFactorizationAndStaysExact) {
  auto comm = Tpetra::getDefaultComm();
  if (comm->getSize() != 1) GTEST_SKIP() << "Amesos2 is refused on more than one rank";
  auto map = Teuchos::rcp(new Map(kN, 0, comm));
  auto A = Teuchos::rcp(new CrsMatrix(map, 3));
  fill(*A, [](int) { return 4.0; });
  Teuchos::ParameterList pl("Stratimikos");
  pl.set("Linear Solver Type", "Amesos2");
  auto factory = solvers::createLinearSolveFactory(pl, 1);
  EXPECT_EQ(pl.sublist("Linear Solver Types").sublist("Amesos2").get<std::string>("Refactorization Policy"),
            "NoPivotOnRefactorization");
  const auto op = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const Tpetra::Operator<double, LO, GO>>(A));
  auto lows = factory->createOp();
  auto b = Thyra::createMember(op->range()), x = Thyra::createMember(op->domain()), r = Thyra::createMember(op->range());
  Thyra::seed_randomize<double>(7);
  Thyra::randomize(-1.0, 1.0, b.ptr());
  // The second matrix: diagonal 4 cos(0.37 i) + 0.3, of both signs (other pivots than the first).
  for (auto diag : {+[](int) { return 4.0; }, +[](int i) { return 4.0 * std::cos(0.37 * i) + 0.3; }}) {
    fill(*A, diag);
    Thyra::initializeOp<double>(*factory, op, lows.ptr());
    Thyra::assign(x.ptr(), 0.0);
    lows->solve(Thyra::NOTRANS, *b, x.ptr());
    op->apply(Thyra::NOTRANS, *x, r.ptr(), 1.0, 0.0);
    Thyra::Vp_StV(r.ptr(), -1.0, *b);
    // Backward stable LU: |A x - b| ~ eps |A| |x|; |A| <= 6, |x| <~ 1e2 for these matrices.
    EXPECT_LT(Thyra::norm_inf(*r), 1e-12 * Thyra::norm_inf(*x) * 6.0 + 1e-13);
  }
}

TEST(LinearSolverFactory, KeepsARefactorizationPolicyTheSceneSets) {
  Teuchos::ParameterList pl("Stratimikos");
  pl.set("Linear Solver Type", "Amesos2");
  pl.sublist("Linear Solver Types").sublist("Amesos2").set("Refactorization Policy", "RepivotOnRefactorization");
  solvers::createLinearSolveFactory(pl, 1);
  EXPECT_EQ(pl.sublist("Linear Solver Types").sublist("Amesos2").get<std::string>("Refactorization Policy"),
            "RepivotOnRefactorization");
}

namespace {

/// The Ifpack2 preconditioner inside \p lows (Belos with Stratimikos' "Ifpack2"), or null; \p lows
/// gives it up (BelosLinearOpWithSolve::extract_prec removes it).
RCP<const Ifpack2::Preconditioner<double, LO, GO, Node>> ifpack2Of(Thyra::LinearOpWithSolveBase<double>& lows) {
  auto& belos = dynamic_cast<Thyra::BelosLinearOpWithSolve<double>&>(lows);
  const auto prec = belos.extract_prec();
  if (prec.is_null()) return Teuchos::null;
  const auto op = Teuchos::rcp_dynamic_cast<const Thyra::TpetraLinearOp<double, LO, GO, Node>>(prec->getUnspecifiedPrecOp());
  if (op.is_null()) return Teuchos::null;
  return Teuchos::rcp_dynamic_cast<const Ifpack2::Preconditioner<double, LO, GO, Node>>(op->getConstTpetraOperator());
}

/// The tridiagonal pattern of fill(), as a fixed graph.
RCP<const CrsGraph> tridiagonalGraph(const RCP<const Map>& map) {
  auto graph = Teuchos::rcp(new CrsGraph(map, 3));
  for (LO i = 0; i < static_cast<LO>(map->getNodeNumElements()); ++i) {
    const GO row = map->getGlobalElement(i);
    std::vector<GO> cols;
    for (GO c = std::max<GO>(0, row - 1); c <= std::min<GO>(kN - 1, row + 1); ++c) cols.push_back(c);
    graph->insertGlobalIndices(row, static_cast<LO>(cols.size()), cols.data());
  }
  graph->fillComplete();
  return graph;
}

/// The solution of A x = b by a fresh factory and solver (default Stratimikos list).
std::vector<double> freshSolve(const RCP<const Thyra::LinearOpBase<double>>& op, const Thyra::VectorBase<double>& b) {
  Teuchos::ParameterList pl("Stratimikos");
  auto factory = solvers::createLinearSolveFactory(pl, Tpetra::getDefaultComm()->getSize());
  auto lows = Thyra::linearOpWithSolve<double>(*factory, op);
  auto x = Thyra::createMember(op->domain());
  Thyra::assign(x.ptr(), 0.0);
  lows->solve(Thyra::NOTRANS, b, x.ptr());
  return test::gatherAll(*x);
}

}  // namespace

// The default Belos + Ifpack2 RILUK solver on a W whose values change between Newton iterations
// in the same matrix object with a fixed graph (as our models assemble it): the second set-up
// runs Ifpack2's numeric phase alone (one initialize(), two compute() on the same object), and
// the solution is the one a fresh solver gives for the second matrix, bit for bit (the symbolic
// phase depends on the pattern alone). A matrix without a fixed graph gets a new preconditioner
// at every set-up, as Thyra's factory gives. 1 and 2 ranks.
TEST(LinearSolverFactory, Ifpack2KeepsItsSymbolicSetUpWhileThePatternStays) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(kN, 0, comm));
  for (bool fixedGraph : {true, false}) {
    SCOPED_TRACE(fixedGraph ? "fixed graph" : "graph of its own");
    auto A = fixedGraph ? Teuchos::rcp(new CrsMatrix(tridiagonalGraph(map))) : Teuchos::rcp(new CrsMatrix(map, 3));
    fill(*A, [](int) { return 4.0; });
    Teuchos::ParameterList pl("Stratimikos");
    auto factory = solvers::createLinearSolveFactory(pl, comm->getSize());
    const auto op = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const Tpetra::Operator<double, LO, GO>>(A));
    auto lows = factory->createOp();
    auto b = Thyra::createMember(op->range()), x = Thyra::createMember(op->domain());
    Thyra::seed_randomize<double>(7);
    Thyra::randomize(-1.0, 1.0, b.ptr());
    for (auto diag : {+[](int) { return 4.0; }, +[](int i) { return 4.0 + std::cos(0.37 * i); }}) {
      fill(*A, diag);
      Thyra::initializeOp<double>(*factory, op, lows.ptr());
    }
    Thyra::assign(x.ptr(), 0.0);
    lows->solve(Thyra::NOTRANS, *b, x.ptr());
    EXPECT_EQ(test::gatherAll(*x), freshSolve(op, *b));
    // Last: Belos hands its preconditioner out only by removing it (extract_prec()).
    const auto ifpack2 = ifpack2Of(*lows);
    ASSERT_TRUE(nonnull(ifpack2));
    EXPECT_EQ(ifpack2->getNumInitialize(), 1);
    EXPECT_EQ(ifpack2->getNumCompute(), fixedGraph ? 2 : 1);
  }
}
