#pragma once
/// \file FixedTimeModel.hpp
/// \brief A model seen at a fixed (pseudo-)time, with an adjustable initial guess.

#include <Thyra_ModelEvaluatorDelegatorBase.hpp>

namespace grainbridge::solvers {

/// \brief Delegates to a model, but evaluates it at time setTime() and reports
/// setInitialGuess() as its nominal x.
///
/// Piro's NOXSolver forwards only the parameters to its model, not t, and starts from the
/// model's nominal x; load stepping therefore solves this wrapper once per step.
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
    getUnderlyingModel()->evalModel(inner, out);
  }

  double t_ = 0.0;
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
};

}  // namespace grainbridge::solvers
