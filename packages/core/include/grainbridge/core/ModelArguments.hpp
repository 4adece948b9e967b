#pragma once
/// \file ModelArguments.hpp
/// \brief The in- and out-arguments every grainbridge model evaluator shares: a second-order
/// model in x with x', x'', t, alpha, beta, W_x_dot_dot_coeff and one parameter, the load factor.

#include <string>

#include <Thyra_ModelEvaluatorBase.hpp>
#include <Thyra_VectorStdOps.hpp>

namespace grainbridge {

/// In-arguments of a second-order model with one parameter vector (the load factor).
inline Thyra::ModelEvaluatorBase::InArgs<double> secondOrderInArgs(const std::string& description) {
  using MEB = Thyra::ModelEvaluatorBase;
  MEB::InArgsSetup<double> in;
  in.setModelEvalDescription(description);
  in.set_Np(1);
  in.setSupports(MEB::IN_ARG_x, true);
  in.setSupports(MEB::IN_ARG_x_dot, true);
  in.setSupports(MEB::IN_ARG_x_dot_dot, true);
  in.setSupports(MEB::IN_ARG_t, true);
  in.setSupports(MEB::IN_ARG_alpha, true);
  in.setSupports(MEB::IN_ARG_beta, true);
  in.setSupports(MEB::IN_ARG_W_x_dot_dot_coeff, true);
  return in;
}

/// Out-arguments: f, a full-rank nonconstant W with adjoint, \p numResponses responses.
inline Thyra::ModelEvaluatorBase::OutArgs<double> secondOrderOutArgs(const std::string& description,
                                                                     int numResponses) {
  using MEB = Thyra::ModelEvaluatorBase;
  MEB::OutArgsSetup<double> out;
  out.setModelEvalDescription(description);
  out.set_Np_Ng(1, numResponses);
  out.setSupports(MEB::OUT_ARG_f, true);
  out.setSupports(MEB::OUT_ARG_W_op, true);
  out.set_W_properties(MEB::DerivativeProperties(MEB::DERIV_LINEARITY_NONCONST, MEB::DERIV_RANK_FULL, true));
  return out;
}

/// The nominal point: x = x' = x'' = 0, t = 0, load factor 1, beta = 1, alpha = 0, no mass term.
inline void setRestNominalValues(Thyra::ModelEvaluatorBase::InArgs<double>& nominal,
                                 const Teuchos::RCP<const Thyra::VectorSpaceBase<double>>& xSpace,
                                 const Teuchos::RCP<const Thyra::VectorSpaceBase<double>>& pSpace) {
  auto zero = [&] {
    auto v = Thyra::createMember(xSpace);
    Thyra::assign(v.ptr(), 0.0);
    return v;
  };
  nominal.set_x(zero());
  nominal.set_x_dot(zero());
  nominal.set_x_dot_dot(zero());
  auto p0 = Thyra::createMember(pSpace);
  Thyra::assign(p0.ptr(), 1.0);
  nominal.set_p(0, p0);
  nominal.set_t(0.0);
  nominal.set_beta(1.0);
  nominal.set_alpha(0.0);
  nominal.set_W_x_dot_dot_coeff(0.0);
}

}  // namespace grainbridge
