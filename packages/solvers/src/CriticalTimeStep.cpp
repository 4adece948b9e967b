#include "grainbridge/solvers/CriticalTimeStep.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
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
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
using Operator = Tpetra::Operator<double, LO, GO, Node>;

namespace {

constexpr Tpetra::global_size_t kDenseLimit = 400;

/// The matrix as a dense column-major n x n array, the same on every rank.
std::vector<double> denseOf(const CrsMatrix& A) {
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
  return dense;
}

/// Largest eigenvalue of the symmetric A (M null) or of the symmetric-definite pencil (A, M).
double denseLargestEigenvalue(const CrsMatrix& A, const CrsMatrix* M = nullptr) {
  const int n = static_cast<int>(A.getRowMap()->getGlobalNumElements());
  std::vector<double> a = denseOf(A), b = M ? denseOf(*M) : std::vector<double>();
  Teuchos::LAPACK<int, double> lapack;
  std::vector<double> w(n);
  int info = 0, lwork = std::max(1, 3 * n);
  std::vector<double> work(lwork);
  if (M)
    lapack.SYGV(1, 'N', 'U', n, a.data(), n, b.data(), n, w.data(), work.data(), lwork, &info);
  else
    lapack.SYEV('N', 'U', n, a.data(), n, w.data(), work.data(), lwork, &info);
  if (info != 0)
    throw RunError(std::string("LAPACK ") + (M ? "SYGV" : "SYEV") + " failed computing the critical time step" +
                   (M && info > n ? " (the mass matrix is not positive definite)" : ""));
  return w.back();
}

/// y = M^-1 K x, self-adjoint in the M inner product (the operator of the generalized problem).
class MassInverseTimesStiffness : public Operator {
 public:
  MassInverseTimesStiffness(RCP<const CrsMatrix> K, const MassMatrixInverse& Minv,
                            RCP<const Thyra::VectorSpaceBase<double>> space)
      : K_(std::move(K)), Minv_(Minv), space_(std::move(space)) {}
  RCP<const Map> getDomainMap() const override { return K_->getDomainMap(); }
  RCP<const Map> getRangeMap() const override { return K_->getRangeMap(); }
  void apply(const MultiVector& X, MultiVector& Y, Teuchos::ETransp = Teuchos::NO_TRANS, double alpha = 1.0,
             double beta = 0.0) const override {
    MultiVector KX(K_->getRangeMap(), X.getNumVectors());
    K_->apply(X, KX);
    for (size_t j = 0; j < X.getNumVectors(); ++j) {
      auto kx = Thyra::createConstVector<double, LO, GO, Node>(KX.getVector(j), space_);
      auto a = rcp(new Vector(K_->getRangeMap()));
      auto ta = Thyra::createVector<double, LO, GO, Node>(a, space_);
      Minv_.apply(*kx, *ta);
      Y.getVectorNonConst(j)->update(alpha, *a, beta);
    }
  }

 private:
  RCP<const CrsMatrix> K_;
  const MassMatrixInverse& Minv_;
  RCP<const Thyra::VectorSpaceBase<double>> space_;
};

double krylovLargestEigenvalue(const RCP<const Operator>& A, const RCP<const Operator>& M = Teuchos::null) {
  using MV = MultiVector;
  auto x0 = rcp(new MV(A->getDomainMap(), 1));
  x0->putScalar(1.0);  // deterministic start: results do not depend on a random seed
  {
    auto v = x0->getLocalViewHost(Tpetra::Access::ReadWrite);
    const GO first = A->getDomainMap()->getMinGlobalIndex();
    for (size_t i = 0; i < v.extent(0); ++i) v(i, 0) += std::sin(0.37 * static_cast<double>(first + i));
  }
  auto problem = rcp(new Anasazi::BasicEigenproblem<double, MV, Operator>(A, x0));
  if (nonnull(M)) problem->setM(M);  // M^-1 K is self-adjoint in the M inner product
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

double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point, const MassMatrixInverse& Minv) {
  if (Minv.isDiagonal()) return maxSquaredFrequency(model, point, *Minv.diagonal());
  auto Kop = evaluateW(model, point, 0.0, 1.0, 0.0);  // W = K
  auto K = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Kop), true);
  auto M = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Minv.mass()), true);
  if (K->getRowMap()->getGlobalNumElements() <= kDenseLimit) return denseLargestEigenvalue(*K, M.get());
  return krylovLargestEigenvalue(rcp(new MassInverseTimesStiffness(K, Minv, model.get_x_space())), M);
}

namespace {

double stepOf(double lambda) { return lambda > 0.0 ? 2.0 / std::sqrt(lambda) : std::numeric_limits<double>::infinity(); }

}  // namespace

double criticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                        const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                        const Thyra::VectorBase<double>& massDiagonal) {
  return stepOf(maxSquaredFrequency(model, point, massDiagonal));
}

double criticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                        const Thyra::ModelEvaluatorBase::InArgs<double>& point, const MassMatrixInverse& Minv) {
  return stepOf(maxSquaredFrequency(model, point, Minv));
}

}  // namespace grainbridge::solvers
