#pragma once
/// \file ModelTesting.hpp
/// \brief Helpers for tests of second-order Thyra model evaluators: dense views of f and W,
/// central finite differences, scenes from XML strings.

#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Thyra_LinearOpBase.hpp>
#include <Thyra_ModelEvaluator.hpp>
#include <Thyra_VectorBase.hpp>
#include <Thyra_VectorStdOps.hpp>

namespace grainbridge::test {

inline Teuchos::RCP<Teuchos::ParameterList> parseXml(const std::string& xml) {
  return Teuchos::getParametersFromXmlString(xml);
}

/// All entries of a (distributed) Thyra vector, on every rank.
inline std::vector<double> gatherAll(const Thyra::VectorBase<double>& v) {
  const int n = v.space()->dim();
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) out[i] = Thyra::get_ele(v, i);
  return out;
}

/// Sets a Thyra vector from a full std::vector (each rank sets its part).
inline void scatterAll(const std::vector<double>& a, Thyra::VectorBase<double>& v) {
  for (int i = 0; i < static_cast<int>(a.size()); ++i) Thyra::set_ele(i, a[i], Teuchos::ptrFromRef(v));
}

/// Evaluation point helper of a second-order model.
struct State {
  std::vector<double> x, xDotDot;
  double t = 0.0;
};

/// f(x, x'', t) as a full vector.
inline std::vector<double> residual(const Thyra::ModelEvaluator<double>& model, const State& s) {
  auto x = Thyra::createMember(model.get_x_space());
  scatterAll(s.x, *x);
  auto in = model.createInArgs();
  in.set_x(x);
  in.set_t(s.t);
  if (!s.xDotDot.empty()) {
    auto a = Thyra::createMember(model.get_x_space());
    scatterAll(s.xDotDot, *a);
    in.set_x_dot_dot(a);
  }
  auto f = Thyra::createMember(model.get_f_space());
  auto out = model.createOutArgs();
  out.set_f(f);
  model.evalModel(in, out);
  return gatherAll(*f);
}

/// W = beta df/dx + coeff df/dx'' at x as a dense row-major matrix.
inline std::vector<double> denseW(const Thyra::ModelEvaluator<double>& model, const State& s,
                                  double beta, double coeff) {
  auto x = Thyra::createMember(model.get_x_space());
  scatterAll(s.x, *x);
  auto in = model.createInArgs();
  in.set_x(x);
  in.set_t(s.t);
  in.set_beta(beta);
  in.set_alpha(0.0);
  in.set_W_x_dot_dot_coeff(coeff);
  auto W = model.create_W_op();
  auto out = model.createOutArgs();
  out.set_W_op(W);
  model.evalModel(in, out);
  const int n = model.get_x_space()->dim();
  std::vector<double> dense(n * n);
  auto e = Thyra::createMember(model.get_x_space());
  auto y = Thyra::createMember(model.get_f_space());
  for (int j = 0; j < n; ++j) {
    Thyra::assign(e.ptr(), 0.0);
    Thyra::set_ele(j, 1.0, e.ptr());
    Thyra::apply(*W, Thyra::NOTRANS, *e, y.ptr());
    for (int i = 0; i < n; ++i) dense[i * n + j] = Thyra::get_ele(*y, i);
  }
  return dense;
}

/// Central finite-difference Jacobian df/dx (row-major), step h_j = eps * max(|x_j|, scale_j).
inline std::vector<double> finiteDifferenceJacobian(const Thyra::ModelEvaluator<double>& model,
                                                    const State& s, const std::vector<double>& h) {
  const int n = static_cast<int>(s.x.size());
  std::vector<double> J(n * n);
  for (int j = 0; j < n; ++j) {
    State p = s, m = s;
    p.x[j] += h[j];
    m.x[j] -= h[j];
    const auto fp = residual(model, p), fm = residual(model, m);
    for (int i = 0; i < n; ++i) J[i * n + j] = (fp[i] - fm[i]) / (2.0 * h[j]);
  }
  return J;
}

/// Largest |A - B| relative to the largest |B|.
inline double maxRelativeDifference(const std::vector<double>& A, const std::vector<double>& B) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < A.size(); ++i) {
    num = std::max(num, std::abs(A[i] - B[i]));
    den = std::max(den, std::abs(B[i]));
  }
  return den > 0 ? num / den : num;
}

}  // namespace grainbridge::test
