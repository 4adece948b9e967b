#pragma once
/// \file PlasticSpringKernel.hpp
/// \brief A test law with history: a perfectly plastic axial spring (elastic shear and bending
/// springs beside it) on the cells of a chain. Test code only, not a shipped law.

#include <cmath>
#include <string>
#include <vector>

#include "grainbridge/core/CellKernel.hpp"

namespace grainbridge::test {

/// \brief Cell c joins points c and c + 1 (spacing L). With dn = q_x^b - q_x^a,
/// dt = q_y^b - q_y^a, dw = omega^b - omega^a and one history variable per cell, the plastic
/// opening p:
///
///   elastic predictor  f = k (dn - p_committed);
///   |f| <= f_y:  p_trial = p_committed, N = f,             axial tangent k;
///   |f| >  f_y:  p_trial = dn - sign(f) f_y / k, N = sign(f) f_y, axial tangent 0
///
/// (perfect plasticity, one-step return mapping, consistent tangent). Shear T = k_t dt and
/// moment M = k_w dw are elastic. Gradient (-N, -T, -M, N, T, M); stored energy of the trial
/// state U = 1/2 k (dn - p_trial)^2 + 1/2 k_t dt^2 + 1/2 k_w dw^2. The gradient is the derivative
/// of the incremental potential U + f_y |p_trial - p_committed| minimised over p_trial, so the
/// tangent is its symmetric Hessian.
class PlasticSpringKernel final : public CellKernel {
 public:
  /// The parameters of every test: k = 100, f_y = 1 (yield opening 0.01), k_t = 40, k_w = 5,
  /// spacing 1, lumped mass 2 (rotational 0.2).
  struct Parameters {
    double k, yieldForce, kt, kw, spacing, mass;
  };
  static constexpr Parameters kDefault{100.0, 1.0, 40.0, 5.0, 1.0, 2.0};

  explicit PlasticSpringKernel(const Parameters& p = kDefault) : p_(p) {}
  const Parameters& parameters() const { return p_; }

  std::string pointWord() const override { return "node"; }
  std::string cellWord() const override { return "spring"; }
  double pointPosition(long long point) const override { return p_.spacing * static_cast<double>(point); }

  int historySize() const override { return 1; }
  std::vector<std::string> historyNames() const override { return {"plastic opening"}; }
  void initialHistory(long long /*cell*/, double* h) const override { h[0] = 0.0; }

  /// The response from the initial history (p = 0).
  void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                    double* hessian) const override {
    const double virgin = 0.0;
    double trial;
    evaluateCellWithHistory(cell, q, &virgin, &trial, energy, gradient, hessian);
  }

  void evaluateCellWithHistory(long long /*cell*/, const double* q, const double* committed,
                               double* trial, double* energy, double* gradient,
                               double* hessian) const override {
    const double dn = q[3] - q[0], dt = q[4] - q[1], dw = q[5] - q[2];
    const double f = p_.k * (dn - committed[0]);
    double p = committed[0], N = f, kn = p_.k;
    if (std::abs(f) > p_.yieldForce) {
      const double s = f > 0.0 ? 1.0 : -1.0;
      p = dn - s * p_.yieldForce / p_.k;
      N = s * p_.yieldForce;
      kn = 0.0;
    }
    trial[0] = p;
    const double T = p_.kt * dt, M = p_.kw * dw;
    if (energy) *energy = 0.5 * p_.k * (dn - p) * (dn - p) + 0.5 * p_.kt * dt * dt + 0.5 * p_.kw * dw * dw;
    if (gradient) {
      const double g[kCellDofs] = {-N, -T, -M, N, T, M};
      for (int i = 0; i < kCellDofs; ++i) gradient[i] = g[i];
    }
    if (hessian) {
      // B^T diag(kn, k_t, k_w) B with B = [-I, I]: component j of point a couples to the same
      // component of points a and b with the signs of B.
      const double kd[kDofsPerPoint] = {kn, p_.kt, p_.kw};
      for (int i = 0; i < kCellDofs * kCellDofs; ++i) hessian[i] = 0.0;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          for (int j = 0; j < kDofsPerPoint; ++j)
            hessian[(a * kDofsPerPoint + j) * kCellDofs + b * kDofsPerPoint + j] = (a == b ? 1.0 : -1.0) * kd[j];
    }
  }

  void pointMass(long long /*point*/, double* m) const override {
    m[0] = m[1] = p_.mass;
    m[2] = 0.1 * p_.mass;
  }

 private:
  Parameters p_;
};

}  // namespace grainbridge::test
