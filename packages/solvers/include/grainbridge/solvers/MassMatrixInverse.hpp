#pragma once
/// \file MassMatrixInverse.hpp
/// \brief Application of M^-1 on the free dofs, for explicit steps and initial accelerations.

#include <Teuchos_RCP.hpp>
#include <Thyra_LinearOpWithSolveBase.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>
#include <Thyra_ModelEvaluator.hpp>

namespace grainbridge::solvers {

/// \brief M^-1 of a second-order model, from its W_op with (alpha, beta, W_x_dot_dot_coeff) =
/// (0, 0, 1), which is M_ff.
///
/// A diagonal M (DE particles, lumped FE mass) is inverted entry by entry, exactly; any other M
/// is factored once through the given Stratimikos factory (the mass is constant).
class MassMatrixInverse {
 public:
  MassMatrixInverse(const Thyra::ModelEvaluator<double>& model,
                    const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                    const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lowsFactory);

  /// a = M^-1 r
  void apply(const Thyra::VectorBase<double>& r, Thyra::VectorBase<double>& a) const;
  bool isDiagonal() const { return nonnull(diagonal_); }
  /// The diagonal of M and its reciprocal (null unless isDiagonal()).
  Teuchos::RCP<const Thyra::VectorBase<double>> diagonal() const { return diagonal_; }
  Teuchos::RCP<const Thyra::VectorBase<double>> inverseDiagonal() const { return inverseDiagonal_; }
  /// M itself, as evaluated at construction (null if isDiagonal(): the diagonal says it all).
  const Teuchos::RCP<const Thyra::LinearOpBase<double>>& mass() const { return mass_; }

 private:
  Teuchos::RCP<const Thyra::LinearOpBase<double>> mass_;
  Teuchos::RCP<Thyra::VectorBase<double>> diagonal_, inverseDiagonal_;
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<double>> lows_;
};

}  // namespace grainbridge::solvers
