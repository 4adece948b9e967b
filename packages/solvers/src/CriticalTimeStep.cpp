#include "grainbridge/solvers/CriticalTimeStep.hpp"

#include <algorithm>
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
#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/StiffeningModel.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/solvers/AbsoluteRowProduct.hpp"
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

/// Anasazi's restarts before it gives up. Each restart is 40 operator applications, so the budget
/// is 8000 applications: a spectrum whose top is so clustered that this does not suffice (a long
/// uniform chain) is the case the bound serves, and there it is tight.
constexpr int kMaximumRestarts = 200;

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
  pl.set("Maximum Restarts", kMaximumRestarts);
  pl.set("Convergence Tolerance", 1.0e-10);
  pl.set("Verbosity", static_cast<int>(Anasazi::Errors));
  Anasazi::BlockKrylovSchurSolMgr<double, MV, Operator> solver(problem, pl);
  if (solver.solve() != Anasazi::Converged || problem->getSolution().numVecs < 1)
    throw RunError("Anasazi did not converge computing the critical time step");
  return problem->getSolution().Evals[0].realpart;
}

/// max_i s_i sum_j |A_ij| s_j over all rows of \p A (skipping the diagonal when \p offDiagonal),
/// s given on A's row map (= its domain map: A is square on the free dofs); one reduction.
double maxScaledRowSum(const CrsMatrix& A, const Vector& s, bool offDiagonal) {
  Vector y(A.getRowMap());
  absoluteRowProduct(A, s, offDiagonal, y);
  auto sr = s.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto yv = y.getLocalViewHost(Tpetra::Access::ReadOnly);
  double local = 0.0;
  for (size_t r = 0; r < yv.extent(0); ++r) local = std::max(local, yv(r, 0) * sr(r, 0));
  double global = 0.0;
  Teuchos::reduceAll<int, double>(*A.getRowMap()->getComm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return global;
}

/// s = D^-1/2 for a positive diagonal D; false (on every rank) if some entry is not positive.
bool inverseSquareRoot(const Vector& d, Vector& s) {
  int bad = 0, anyBad = 0;
  {
    auto dv = d.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto sv = s.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < dv.extent(0); ++i) {
      bad |= !(dv(i, 0) > 0.0);
      sv(i, 0) = bad ? 0.0 : 1.0 / std::sqrt(dv(i, 0));
    }
  }
  Teuchos::reduceAll<int, int>(*d.getMap()->getComm(), Teuchos::REDUCE_MAX, bad, Teuchos::outArg(anyBad));
  return anyBad == 0;
}

bool isDense(const Thyra::ModelEvaluator<double>& model) {
  return static_cast<Tpetra::global_size_t>(model.get_x_space()->dim()) <= kDenseLimit;
}

}  // namespace

double maxSquaredFrequencyBound(const Thyra::ModelEvaluator<double>& model,
                                const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                                const MassMatrixInverse& Minv) {
  auto Kop = evaluateW(model, point, 0.0, 1.0, 0.0);  // W = K
  auto K = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Kop), true);
  RCP<const CrsMatrix> M;
  Vector d(K->getRowMap()), s(K->getRowMap());
  if (Minv.isDiagonal()) {
    d.assign(*Extract::getConstTpetraVector(Minv.diagonal()));
  } else {
    M = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Minv.mass()), true);
    M->getLocalDiagCopy(d);
  }
  if (!inverseSquareRoot(d, s)) return -1.0;  // a mass without a positive diagonal is not SPD
  // mu = lambda_min(M^)'s Gershgorin lower bound: 1 for a diagonal mass.
  const double mu = is_null(M) ? 1.0 : 1.0 - maxScaledRowSum(*M, s, true);
  if (!(mu > 0.0)) return -1.0;
  return maxScaledRowSum(*K, s, false) / mu;
}

double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                           const Thyra::VectorBase<double>& massDiagonal) {
  auto Kop = evaluateW(model, point, 0.0, 1.0, 0.0);  // W = K
  auto K = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(Kop), true);

  const RCP<const Vector> d = Extract::getConstTpetraVector(Teuchos::rcpFromRef(massDiagonal));
  Vector s(d->getMap());
  if (!inverseSquareRoot(*d, s)) throw RunError("the mass matrix has a zero or negative diagonal entry");
  K->leftScale(s);
  K->rightScale(s);
  return isDense(model) ? denseLargestEigenvalue(*K) : krylovLargestEigenvalue(K);
}

double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point, const MassMatrixInverse& Minv) {
  if (Minv.isDiagonal()) return maxSquaredFrequency(model, point, *Minv.diagonal());
  auto Kop = evaluateW(model, point, 0.0, 1.0, 0.0);  // W = K
  auto K = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Kop), true);
  auto M = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Minv.mass()), true);
  if (isDense(model)) return denseLargestEigenvalue(*K, M.get());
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

namespace {

/// dt_crit of the linearisation at \p point, by \p method.
CriticalStepEstimate linearisedEstimate(const Thyra::ModelEvaluator<double>& model,
                                        const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                                        const MassMatrixInverse& Minv, CriticalStepMethod method) {
  const bool dense = isDense(model);
  if (dense && method != CriticalStepMethod::Bound)
    return {stepOf(maxSquaredFrequency(model, point, Minv)), true, "LAPACK eigenvalue"};
  std::string anasaziFailure;
  if (method == CriticalStepMethod::Eigenvalue) {
    try {
      return {stepOf(maxSquaredFrequency(model, point, Minv)), true, "Anasazi eigenvalue"};
    } catch (const RunError& e) {
      anasaziFailure = e.what();  // falls back to the bound below
    }
  }
  const double bound = maxSquaredFrequencyBound(model, point, Minv);
  if (bound >= 0.0)
    return {stepOf(bound), false,
            anasaziFailure.empty() ? "Gershgorin bound" : "Gershgorin bound (Anasazi did not converge)"};
  // The mass is too far from diagonal for the bound: only an eigenvalue can tell.
  if (anasaziFailure.empty()) {
    try {
      return {stepOf(maxSquaredFrequency(model, point, Minv)), true,
              std::string(dense ? "LAPACK" : "Anasazi") +
                  " eigenvalue (no Gershgorin bound: the mass is not diagonally dominant)"};
    } catch (const RunError& e) {
      anasaziFailure = e.what();
    }
  }
  throw RunError("the critical time step cannot be estimated: the mass matrix is not diagonally dominant "
                 "enough for the Gershgorin bound and " + anasaziFailure +
                 "; give \"Time Step\" with \"Check Time Step\" = false to run without it");
}

}  // namespace

CriticalStepEstimate estimateCriticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                                              const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                                              const MassMatrixInverse& Minv, CriticalStepMethod method) {
  CriticalStepEstimate e = linearisedEstimate(model, point, Minv, method);
  // Cells that stiffen as they close (the DE striker's Hertz contact, open at t = 0) can raise
  // omega_max^2 by at most their bound (Weyl: lambda_max(A + B) <= lambda_max(A) + lambda_max(B)).
  // A module gives its kernel's bound, a model of several modules (the coupled one) its own.
  const auto* module = dynamic_cast<const PhysicsModule*>(&model);
  const auto* several = dynamic_cast<const StiffeningModel*>(&model);
  const double stiffening = module    ? module->kernel().stiffeningSquaredFrequency()
                            : several ? several->stiffeningSquaredFrequency()
                                      : 0.0;
  if (!(stiffening > 0.0)) return e;
  const double omega2 = std::isfinite(e.timeStep) ? 4.0 / (e.timeStep * e.timeStep) : 0.0;
  e.timeStep = stepOf(omega2 + stiffening);
  e.exact = false;
  e.method += " + contact stiffening bound";
  return e;
}

}  // namespace grainbridge::solvers
