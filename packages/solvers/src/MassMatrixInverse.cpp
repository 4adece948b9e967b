#include "grainbridge/solvers/MassMatrixInverse.hpp"

#include <limits>
#include <sstream>
#include <string>

#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_LinearOpWithSolveHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/LumpedMass.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/core/UnknownDescription.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

namespace {

/// Is every off-diagonal entry of the locally owned rows zero (on every rank)?
bool isDiagonalMatrix(const CrsMatrix& M) {
  int diagonal = 1;
  const auto& rowMap = *M.getRowMap();
  const auto& colMap = *M.getColMap();
  for (LO r = 0; r < static_cast<LO>(rowMap.getNodeNumElements()) && diagonal; ++r) {
    typename CrsMatrix::local_inds_host_view_type cols;
    typename CrsMatrix::values_host_view_type vals;
    M.getLocalRowView(r, cols, vals);
    for (size_t k = 0; k < cols.extent(0); ++k)
      if (colMap.getGlobalElement(cols(k)) != rowMap.getGlobalElement(r) && vals(k) != 0.0) {
        diagonal = 0;
        break;
      }
  }
  int all = 0;
  Teuchos::reduceAll<int, int>(*rowMap.getComm(), Teuchos::REDUCE_MIN, diagonal, Teuchos::outArg(all));
  return all == 1;
}

/// The smallest global id of an entry of the mass diagonal \p m that is not positive (a free
/// unknown without inertia: the Lagrange multipliers of Arlequin, a particle of zero density),
/// or -1 if there is none; the same answer on every rank.
GO firstWithoutInertia(const Vector& m) {
  const auto& map = *m.getMap();
  const auto v = m.getLocalViewHost(Tpetra::Access::ReadOnly);
  GO first = std::numeric_limits<GO>::max();
  for (size_t i = 0; i < v.extent(0); ++i)
    if (!(v(i, 0) > 0.0)) {
      first = map.getGlobalElement(static_cast<LO>(i));
      break;
    }
  GO all = first;
  Teuchos::reduceAll<int, GO>(*map.getComm(), Teuchos::REDUCE_MIN, first, Teuchos::outArg(all));
  return all == std::numeric_limits<GO>::max() ? -1 : all;
}

/// The last non-empty line of \p text.
std::string lastLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  return last;
}

}  // namespace

MassMatrixInverse::MassMatrixInverse(
    const Thyra::ModelEvaluator<double>& model, const Thyra::ModelEvaluatorBase::InArgs<double>& point,
    const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lowsFactory) {
  // A free unknown without inertia has no equation of motion for an explicit step (a mass
  // matrix must be positive definite): a property of the scene, refused before the first step.
  const auto refuseWithoutInertia = [&model](const Vector& diagonal) {
    const GO bad = firstWithoutInertia(diagonal);
    if (bad < 0) return;
    const auto* names = dynamic_cast<const UnknownDescription*>(&model);
    const bool owned = diagonal.getMap()->isNodeGlobalElement(bad);
    throw InputError("the mass matrix has no positive diagonal entry for " +
                     describeUnknown(*diagonal.getMap()->getComm(), names, bad, owned) +
                     ": an explicit stepper cannot integrate an unknown without inertia (Lagrange "
                     "multipliers have none: use an implicit stepper such as Newmark, or Enforcement = Penalty)");
  };
  const auto keepDiagonal = [this, &model](const RCP<Vector>& d) {
    auto dinv = rcp(new Vector(d->getMap()));
    dinv->reciprocal(*d);
    diagonal_ = Thyra::createVector<double, LO, GO, Node>(d, model.get_x_space());
    inverseDiagonal_ = Thyra::createVector<double, LO, GO, Node>(dinv, model.get_x_space());
  };

  // A lumped mass is its diagonal: no W graph or mass matrix is built (LumpedMass).
  const auto* lumped = dynamic_cast<const LumpedMass*>(&model);
  if (lumped && lumped->hasLumpedMass()) {
    auto m = Thyra::createMember(model.get_x_space());
    lumped->lumpedMass(*m);
    auto d = Extract::getTpetraVector(m);
    refuseWithoutInertia(*d);
    keepDiagonal(d);
    return;
  }

  auto Mop = evaluateW(model, point, 0.0, 0.0, 1.0);  // W = M
  auto M = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Mop));
  if (nonnull(M)) {
    auto d = rcp(new Vector(M->getRowMap()));
    M->getLocalDiagCopy(*d);
    refuseWithoutInertia(*d);
    if (isDiagonalMatrix(*M)) {
      keepDiagonal(d);
      return;
    }
  }
  TEUCHOS_TEST_FOR_EXCEPTION(is_null(lowsFactory), std::logic_error,
                             "MassMatrixInverse: a non-diagonal mass needs a linear solver");
  mass_ = Mop;  // kept anyway by its factorization
  lows_ = Thyra::linearOpWithSolve<double>(*lowsFactory, Mop);
}

void MassMatrixInverse::apply(const Thyra::VectorBase<double>& r, Thyra::VectorBase<double>& a) const {
  if (nonnull(inverseDiagonal_)) {
    Thyra::assign(Teuchos::ptrFromRef(a), 0.0);
    Thyra::ele_wise_prod(1.0, *inverseDiagonal_, r, Teuchos::ptrFromRef(a));
    return;
  }
  Thyra::assign(Teuchos::ptrFromRef(a), 0.0);
  // A state that blows up (an unstable step the scene allowed) overflows inside the iterative
  // solve before any vector of ours is non-finite: say so, with the size of the right-hand side.
  const auto failed = [&r](const std::string& why) {
    std::ostringstream os;
    os << "the solve with the mass matrix, M a = r, failed (|r|_inf = " << Thyra::norm_inf(r)
       << "; the state is blowing up if that is huge): " << why;
    return RunError(os.str());
  };
  Thyra::SolveStatus<double> status;
  try {
    status = Thyra::solve<double>(*lows_, Thyra::NOTRANS, r, Teuchos::ptrFromRef(a));
  } catch (const std::exception& e) {
    throw failed(lastLine(e.what()));  // Trilinos' own messages end with the reason
  }
  if (status.solveStatus == Thyra::SOLVE_STATUS_UNCONVERGED) throw failed("the linear solver did not converge");
}

}  // namespace grainbridge::solvers
