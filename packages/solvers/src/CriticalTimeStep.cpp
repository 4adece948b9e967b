#include "grainbridge/solvers/CriticalTimeStep.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <AnasaziBasicEigenproblem.hpp>
#include <AnasaziBlockKrylovSchurSolMgr.hpp>
#include <AnasaziTpetraAdapter.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
using Operator = Tpetra::Operator<double, LO, GO, Node>;

namespace {

constexpr Tpetra::global_size_t kDenseLimit = 400;

double denseLargestEigenvalue(const CrsMatrix& A) {
  const auto rowMap = A.getRowMap();
  const auto n = rowMap->getGlobalNumElements();
  auto repl = rcp(new Map(n, 0, rowMap->getComm(), Tpetra::LocallyReplicated));
  Import importer(rowMap, repl);
  std::vector<double> dense(n * n);
  Vector e(rowMap), y(rowMap), yr(repl);
  for (Tpetra::global_size_t j = 0; j < n; ++j) {
    e.putScalar(0.0);
    const GO gj = rowMap->getMinAllGlobalIndex() + static_cast<GO>(j);
    if (rowMap->isNodeGlobalElement(gj)) e.replaceGlobalValue(gj, 1.0);
    A.apply(e, y);
    yr.doImport(y, importer, Tpetra::INSERT);
    auto v = yr.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (Tpetra::global_size_t i = 0; i < n; ++i) dense[j * n + i] = v(i, 0);
  }
  Teuchos::LAPACK<int, double> lapack;
  std::vector<double> w(n);
  int info = 0, lwork = static_cast<int>(std::max<Tpetra::global_size_t>(1, 3 * n));
  std::vector<double> work(lwork);
  lapack.SYEV('N', 'U', static_cast<int>(n), dense.data(), static_cast<int>(n), w.data(),
              work.data(), lwork, &info);
  if (info != 0) throw RunError("LAPACK SYEV failed computing the critical time step");
  return w.back();
}

double krylovLargestEigenvalue(const RCP<CrsMatrix>& A) {
  using MV = MultiVector;
  auto x0 = rcp(new MV(A->getRowMap(), 1));
  x0->putScalar(1.0);  // deterministic start: results do not depend on a random seed
  {
    auto v = x0->getLocalViewHost(Tpetra::Access::ReadWrite);
    const GO first = A->getRowMap()->getMinGlobalIndex();
    for (size_t i = 0; i < v.extent(0); ++i) v(i, 0) += std::sin(0.37 * static_cast<double>(first + i));
  }
  auto problem = rcp(new Anasazi::BasicEigenproblem<double, MV, Operator>(A, x0));
  problem->setHermitian(true);
  problem->setNEV(1);
  problem->setProblem();
  Teuchos::ParameterList pl;
  pl.set("Which", "LM");
  pl.set("Block Size", 1);
  pl.set("Num Blocks", 40);
  pl.set("Maximum Restarts", 2000);
  pl.set("Convergence Tolerance", 1.0e-10);
  pl.set("Verbosity", static_cast<int>(Anasazi::Errors));
  Anasazi::BlockKrylovSchurSolMgr<double, MV, Operator> solver(problem, pl);
  if (solver.solve() != Anasazi::Converged || problem->getSolution().numVecs < 1)
    throw RunError("Anasazi did not converge computing the critical time step");
  return problem->getSolution().Evals[0].realpart;
}

}  // namespace

double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                           const Thyra::VectorBase<double>& massDiagonal) {
  auto Kop = evaluateW(model, point, 0.0, 1.0, 0.0);  // W = K
  auto K = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(Kop), true);

  const RCP<const Vector> d = Extract::getConstTpetraVector(Teuchos::rcpFromRef(massDiagonal));
  Vector s(d->getMap());
  {
    auto dv = d->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto sv = s.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < dv.extent(0); ++i) sv(i, 0) = 1.0 / std::sqrt(dv(i, 0));
  }
  K->leftScale(s);
  K->rightScale(s);
  const double lambda = K->getRowMap()->getGlobalNumElements() <= kDenseLimit
                            ? denseLargestEigenvalue(*K)
                            : krylovLargestEigenvalue(K);
  return lambda;
}

double criticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                        const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                        const Thyra::VectorBase<double>& massDiagonal) {
  const double lambda = maxSquaredFrequency(model, point, massDiagonal);
  if (!(lambda > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 / std::sqrt(lambda);
}

}  // namespace grainbridge::solvers
