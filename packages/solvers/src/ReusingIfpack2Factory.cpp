#include "grainbridge/solvers/ReusingIfpack2Factory.hpp"

#include <Ifpack2_Preconditioner.hpp>
#include <Thyra_DefaultPreconditioner.hpp>
#include <Thyra_TpetraLinearOp.hpp>

namespace grainbridge::solvers {

namespace {

using ThyraTpetraOp = Thyra::TpetraLinearOp<double, LO, GO, Node>;
using Ifpack2Prec = Ifpack2::Preconditioner<double, LO, GO, Node>;

/// The Tpetra operator behind \p op (a Thyra wrapper of one), or null.
RCP<const Tpetra::Operator<double, LO, GO, Node>> tpetraOf(const RCP<const Thyra::LinearOpBase<double>>& op) {
  const auto* tpetra = nonnull(op) ? dynamic_cast<const ThyraTpetraOp*>(op.get()) : nullptr;
  return tpetra ? tpetra->getConstTpetraOperator() : Teuchos::null;
}

}  // namespace

void ReusingIfpack2Factory::initializePrec(const Teuchos::RCP<const Thyra::LinearOpSourceBase<double>>& fwdOp,
                                           Thyra::PreconditionerBase<double>* prec,
                                           const Thyra::ESupportSolveUse supportSolveUse) const {
  auto* held = dynamic_cast<Thyra::DefaultPreconditioner<double>*>(prec);
  const RCP<const CrsMatrix> A =
      nonnull(fwdOp) ? Teuchos::rcp_dynamic_cast<const CrsMatrix>(tpetraOf(fwdOp->getOp())) : Teuchos::null;
  if (held && nonnull(A) && A->isStaticGraph()) {
    const RCP<const Ifpack2Prec> ifpack2 = Teuchos::rcp_dynamic_cast<const Ifpack2Prec>(tpetraOf(held->getUnspecifiedPrecOp()));
    if (nonnull(ifpack2) && ifpack2->isInitialized() &&
        ifpack2->getMatrix().get() == static_cast<const Tpetra::RowMatrix<double, LO, GO, Node>*>(A.get())) {
      // The same matrix, pattern fixed: the numeric phase alone, on its current values.
      Teuchos::rcp_const_cast<Ifpack2Prec>(ifpack2)->compute();
      return;
    }
  }
  Thyra::Ifpack2PreconditionerFactory<CrsMatrix>::initializePrec(fwdOp, prec, supportSolveUse);
}

}  // namespace grainbridge::solvers
