#pragma once
/// \file ReusingIfpack2Factory.hpp
/// \brief Stratimikos' "Ifpack2" preconditioner factory, keeping the symbolic set-up of a
/// preconditioner whose matrix keeps its sparsity pattern (issue 16, point 6).

#include <Thyra_Ifpack2PreconditionerFactory.hpp>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::solvers {

/// \brief Thyra::Ifpack2PreconditionerFactory that reuses what it built.
///
/// Thyra's factory creates a new Ifpack2 preconditioner at every initializePrec(): at every
/// Newton iteration, both phases run, initialize() (the symbolic part: for RILUK the level-of-fill
/// graph of L and U) and compute() (the numeric factorization). Measured before this class, the
/// set-up was 96-97 % of a Belos Newton solve (docs/performance.md section 2).
///
/// Our models assemble W into the same matrix object with a fixed graph for the whole run
/// (create_W_op builds it on the model's graph; a static graph cannot change pattern). So when
/// the preconditioner already holds an Ifpack2 preconditioner of that very matrix, and the
/// matrix has a static graph, only compute() runs again, on the matrix's current values. Any
/// other case (the first call, another matrix, a matrix whose graph is not static, a
/// preconditioner from elsewhere) builds a new one, as Thyra does. For a given matrix both paths
/// give the same preconditioner: the symbolic phase depends on the pattern alone.
///
/// It is registered under Thyra's name, "Ifpack2" (createLinearSolveFactory), so that scenes and
/// parameters do not change.
class ReusingIfpack2Factory : public Thyra::Ifpack2PreconditionerFactory<CrsMatrix> {
 public:
  void initializePrec(const Teuchos::RCP<const Thyra::LinearOpSourceBase<double>>& fwdOp,
                      Thyra::PreconditionerBase<double>* prec,
                      const Thyra::ESupportSolveUse supportSolveUse) const override;
};

}  // namespace grainbridge::solvers
