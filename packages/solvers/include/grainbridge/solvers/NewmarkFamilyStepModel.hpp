#pragma once
/// \file NewmarkFamilyStepModel.hpp
/// \brief The nonlinear system of one implicit step of the Newmark family (Newmark, HHT,
/// generalized-alpha), as a model NOX can solve.

#include <Thyra_ModelEvaluatorDelegatorBase.hpp>
#include <Thyra_VectorStdOps.hpp>

namespace grainbridge::solvers {

/// \brief The coefficients of a Newmark-family step. alpha_m = alpha_f = 0 is Newmark's method.
struct NewmarkCoefficients {
  double beta = 0.25, gamma = 0.5;
  double alphaM = 0.0, alphaF = 0.0;  ///< generalized-alpha weights (Chung & Hulbert 1993)
};

/// \brief Residual of one step in the unknown x_{n+1} (Newmark 1959; Chung & Hulbert 1993):
///
///   a(x) = (x - x_pred) / (beta dt^2),  x_pred = x_n + dt v_n + dt^2 (1/2 - beta) a_n,
///   v(x) = v_pred + gamma dt a(x),      v_pred = v_n + dt (1 - gamma) a_n,
///   R(x) = f(x'' = (1 - alpha_m) a(x) + alpha_m a_n, x' = (1 - alpha_f) v(x) + alpha_f v_n,
///            x = (1 - alpha_f) x + alpha_f x_n, t = t_{n+1} - alpha_f dt),
///   dR/dx = (1 - alpha_f) K + (1 - alpha_m) / (beta dt^2) M + (1 - alpha_f) gamma / (beta dt) C,
///
/// i.e. M a_{n+1-alpha_m} + f_int(x_{n+1-alpha_f}) = f_ext(t_{n+1-alpha_f}). It hands x'' and
/// W_x_dot_dot_coeff to the second-order model through InArgs, so the model needs no knowledge
/// of the integrator (unlike Piro's TransientDecorator). With alpha_m = alpha_f = 0 the
/// evaluation point is x itself (no averaging arithmetic, Newmark exactly).
class NewmarkFamilyStepModel : public Thyra::ModelEvaluatorDelegatorBase<double> {
 public:
  NewmarkFamilyStepModel(const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model, NewmarkCoefficients c)
      : Thyra::ModelEvaluatorDelegatorBase<double>(model), c_(c), averaged_(c.alphaM != 0.0 || c.alphaF != 0.0) {}

  /// Prepares the step from (x_n, v_n, a_n) to t_{n+1} = tNext with step dt.
  void setStep(const Thyra::VectorBase<double>& xn, const Thyra::VectorBase<double>& vn,
               const Thyra::VectorBase<double>& an, double tNext, double dt) {
    if (xPred_.is_null()) {
      xPred_ = Thyra::createMember(xn.space());
      vPred_ = Thyra::createMember(xn.space());
      a_ = Thyra::createMember(xn.space());
      v_ = Thyra::createMember(xn.space());
      if (averaged_) {
        xn_ = Thyra::createMember(xn.space());
        vn_ = Thyra::createMember(xn.space());
        an_ = Thyra::createMember(xn.space());
        xMid_ = Thyra::createMember(xn.space());
      }
    }
    dt_ = dt;
    t_ = tNext - c_.alphaF * dt;
    Thyra::V_V(xPred_.ptr(), xn);
    Thyra::Vp_StV(xPred_.ptr(), dt, vn);
    Thyra::Vp_StV(xPred_.ptr(), dt * dt * (0.5 - c_.beta), an);
    Thyra::V_V(vPred_.ptr(), vn);
    Thyra::Vp_StV(vPred_.ptr(), dt * (1.0 - c_.gamma), an);
    if (averaged_) {
      Thyra::V_V(xn_.ptr(), xn);
      Thyra::V_V(vn_.ptr(), vn);
      Thyra::V_V(an_.ptr(), an);
    }
  }
  /// a_{n+1} and v_{n+1} of the solution x_{n+1}.
  void completeStep(const Thyra::VectorBase<double>& x, Thyra::VectorBase<double>& a,
                    Thyra::VectorBase<double>& v) const {
    const double c = 1.0 / (c_.beta * dt_ * dt_);
    Thyra::V_StVpStV(Teuchos::ptrFromRef(a), c, x, -c, *xPred_);
    Thyra::V_V(Teuchos::ptrFromRef(v), *vPred_);
    Thyra::Vp_StV(Teuchos::ptrFromRef(v), c_.gamma * dt_, a);
  }

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override {
    completeStep(*in.get_x(), *a_, *v_);
    auto inner = getUnderlyingModel()->createInArgs();
    inner.setArgs(in, true);
    const double bdt2 = c_.beta * dt_ * dt_;
    if (averaged_) {
      // x_{n+1-alpha_f}, v_{n+1-alpha_f}, a_{n+1-alpha_m}, overwriting the work vectors.
      Thyra::V_StVpStV(xMid_.ptr(), 1.0 - c_.alphaF, *in.get_x(), c_.alphaF, *xn_);
      Thyra::V_StVpStV(v_.ptr(), 1.0 - c_.alphaF, *v_, c_.alphaF, *vn_);
      Thyra::V_StVpStV(a_.ptr(), 1.0 - c_.alphaM, *a_, c_.alphaM, *an_);
      inner.set_x(xMid_);
    }
    inner.set_x_dot_dot(a_);
    inner.set_x_dot(v_);
    inner.set_t(t_);
    inner.set_alpha((1.0 - c_.alphaF) * c_.gamma / (c_.beta * dt_));
    inner.set_beta(1.0 - c_.alphaF);
    inner.set_W_x_dot_dot_coeff((1.0 - c_.alphaM) / bdt2);
    getUnderlyingModel()->evalModel(inner, out);
  }

  NewmarkCoefficients c_;
  bool averaged_;
  double dt_ = 0.0, t_ = 0.0;
  Teuchos::RCP<Thyra::VectorBase<double>> xPred_, vPred_, a_, v_, xn_, vn_, an_, xMid_;
};

}  // namespace grainbridge::solvers
