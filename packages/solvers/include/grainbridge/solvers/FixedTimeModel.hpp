#pragma once
/// \file FixedTimeModel.hpp
/// \brief A model seen at a fixed (pseudo-)time, with an adjustable initial guess.

#include <Thyra_ModelEvaluatorDelegatorBase.hpp>

namespace grainbridge::solvers {

/// \brief The static problem of a second-order model at a fixed time: evaluates the model at
/// t = setTime() with x' = x'' = 0 and W = df/dx (beta = 1, alpha = W_x_dot_dot_coeff = 0), and
/// reports setInitialGuess() as its nominal x.
///
/// Piro's NOXSolver forwards only the parameters to its model, not t, starts from the model's
/// nominal x, and NOX leaves beta at Thyra's default 0; load stepping therefore solves this
/// wrapper once per step.
class FixedTimeModel : public Thyra::ModelEvaluatorDelegatorBase<double> {
 public:
  explicit FixedTimeModel(const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model)
      : Thyra::ModelEvaluatorDelegatorBase<double>(model), nominal_(model->getNominalValues()) {}

  void setTime(double t) { t_ = t; }
  void setInitialGuess(const Teuchos::RCP<const Thyra::VectorBase<double>>& x) {
    nominal_.set_x(x);
  }
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override { return nominal_; }

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override {
    auto inner = getUnderlyingModel()->createInArgs();
    inner.setArgs(in, true);
    inner.set_t(t_);
    if (inner.supports(Thyra::ModelEvaluatorBase::IN_ARG_x_dot)) inner.set_x_dot(Teuchos::null);
    if (inner.supports(Thyra::ModelEvaluatorBase::IN_ARG_x_dot_dot)) inner.set_x_dot_dot(Teuchos::null);
    if (inner.supports(Thyra::ModelEvaluatorBase::IN_ARG_alpha)) inner.set_alpha(0.0);
    if (inner.supports(Thyra::ModelEvaluatorBase::IN_ARG_beta)) inner.set_beta(1.0);
    if (inner.supports(Thyra::ModelEvaluatorBase::IN_ARG_W_x_dot_dot_coeff))
      inner.set_W_x_dot_dot_coeff(0.0);
    getUnderlyingModel()->evalModel(inner, out);
  }

  double t_ = 0.0;
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
};

}  // namespace grainbridge::solvers
