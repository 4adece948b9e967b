#pragma once
/// \file NewmarkStepModel.hpp
/// \brief The nonlinear system of one implicit Newmark step, as a model NOX can solve.

#include <Thyra_ModelEvaluatorDelegatorBase.hpp>
#include <Thyra_VectorStdOps.hpp>

namespace grainbridge::solvers {

/// \brief Residual of one Newmark step in the unknown x_{n+1}:
///
///   a(x) = (x - x_pred) / (beta dt^2),  x_pred = x_n + dt v_n + dt^2 (1/2 - beta) a_n,
///   R(x) = f(x'' = a(x), x' = v(x), x, t_{n+1}),  dR/dx = beta_W K + 1/(beta dt^2) M,
///
/// with v(x) = v_n + dt ((1 - gamma) a_n + gamma a(x)) (Newmark 1959; Hughes 1987, sec. 9.1).
/// It hands x'' and W_x_dot_dot_coeff to the second-order model through InArgs, so the model
/// needs no knowledge of the integrator (unlike Piro's TransientDecorator).
class NewmarkStepModel : public Thyra::ModelEvaluatorDelegatorBase<double> {
 public:
  NewmarkStepModel(const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model, double beta,
                   double gamma)
      : Thyra::ModelEvaluatorDelegatorBase<double>(model), beta_(beta), gamma_(gamma) {}

  /// Prepares the step from (x_n, v_n, a_n) to t_{n+1} = tNext with step dt.
  void setStep(const Thyra::VectorBase<double>& xn, const Thyra::VectorBase<double>& vn,
               const Thyra::VectorBase<double>& an, double tNext, double dt) {
    if (xPred_.is_null()) {
      xPred_ = Thyra::createMember(xn.space());
      vPred_ = Thyra::createMember(xn.space());
      a_ = Thyra::createMember(xn.space());
      v_ = Thyra::createMember(xn.space());
    }
    dt_ = dt;
    t_ = tNext;
    Thyra::V_V(xPred_.ptr(), xn);
    Thyra::Vp_StV(xPred_.ptr(), dt, vn);
    Thyra::Vp_StV(xPred_.ptr(), dt * dt * (0.5 - beta_), an);
    Thyra::V_V(vPred_.ptr(), vn);
    Thyra::Vp_StV(vPred_.ptr(), dt * (1.0 - gamma_), an);
  }
  /// a_{n+1} and v_{n+1} of the solution x_{n+1}.
  void completeStep(const Thyra::VectorBase<double>& x, Thyra::VectorBase<double>& a,
                    Thyra::VectorBase<double>& v) const {
    acceleration(x, a);
    Thyra::V_V(Teuchos::ptrFromRef(v), *vPred_);
    Thyra::Vp_StV(Teuchos::ptrFromRef(v), gamma_ * dt_, a);
  }

 private:
  void acceleration(const Thyra::VectorBase<double>& x, Thyra::VectorBase<double>& a) const {
    Thyra::V_StVpStV(Teuchos::ptrFromRef(a), 1.0 / (beta_ * dt_ * dt_), x,
                     -1.0 / (beta_ * dt_ * dt_), *xPred_);
  }
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override {
    completeStep(*in.get_x(), *a_, *v_);
    auto inner = getUnderlyingModel()->createInArgs();
    inner.setArgs(in, true);
    inner.set_x_dot_dot(a_);
    inner.set_x_dot(v_);
    inner.set_t(t_);
    inner.set_alpha(gamma_ / (beta_ * dt_));
    inner.set_beta(1.0);
    inner.set_W_x_dot_dot_coeff(1.0 / (beta_ * dt_ * dt_));
    getUnderlyingModel()->evalModel(inner, out);
  }

  double beta_, gamma_, dt_ = 0.0, t_ = 0.0;
  Teuchos::RCP<Thyra::VectorBase<double>> xPred_, vPred_, a_, v_;
};

}  // namespace grainbridge::solvers
