#pragma once
/// \file MicropolarMaterial.hpp
/// \brief Linear isotropic micropolar elasticity (seed eqs. 11-12), read from a scene.

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::micropolar {

/// \brief The six elastic constants of Eringen's linear isotropic micropolar solid, its density
/// and its micro-inertia.
///
///   sigma_kl = lambda eps_rr delta_kl + (2 mu + kappa) eps_kl + kappa e_klm (r_m - phi_m)  (eq. 11)
///   m_kl     = alpha phi_r,r delta_kl + beta phi_k,l + gamma phi_l,k                      (eq. 12)
///
/// Scene sublist "Material" (see getValidParameters()). "Elastic Constants" selects the input:
///  - "Lame": Lambda and Mu are given directly (Pa);
///  - "Young-Poisson": Young's Modulus E and Poisson's Ratio nu are Eringen's technical constants
///    of the micropolar solid under uniform stress (no micro-rotation relative to the macro-
///    rotation, so only lambda and 2 mu + kappa act):
///      E = (2mu+kappa)(3lambda+2mu+kappa)/(2lambda+2mu+kappa), nu = lambda/(2lambda+2mu+kappa),
///    inverted as lambda = E nu / ((1+nu)(1-2nu)), mu = E / (2(1+nu)) - kappa/2.
/// Kappa, Alpha, Beta, Gamma are always given directly.
///
/// Validation (InputError naming the parameter path and the allowed range): mu > 0, kappa >= 0,
/// 2 mu + kappa > 0, lambda + 2 mu + kappa > 0 (the beam's axial modulus), Eringen's
/// positive-definiteness conditions 3 lambda + 2 mu + kappa >= 0, 3 alpha + beta + gamma >= 0,
/// gamma >= |beta| (hence gamma >= 0), rho > 0, j >= 0.
class MicropolarMaterial {
 public:
  MicropolarMaterial(double lambda, double mu, double kappa, double alpha, double beta, double gamma,
                     double density, double microInertia);
  /// Builds the material from a validated "Material" list (InputError on bad values).
  explicit MicropolarMaterial(const Teuchos::ParameterList& materialList);
  /// The valid parameters of "Material", with defaults and documentation.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  double lambda() const { return lambda_; }
  double mu() const { return mu_; }
  double kappa() const { return kappa_; }
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }
  double density() const { return rho_; }
  /// Micro-inertia j (m^2): intrinsic spin beta_3 = j dtheta/dt (seed eqs. 6, 10).
  double microInertia() const { return j_; }
  /// sigma_11 / eps_11 under the beam kinematics of eq. (13): lambda + 2 mu + kappa (eq. 15).
  double axialModulus() const { return lambda_ + 2.0 * mu_ + kappa_; }
  /// sigma_12 / gamma^sh = mu + kappa (eq. 15); sigma_21 / gamma^sh = mu.
  double shearModulus12() const { return mu_ + kappa_; }
  double shearModulus21() const { return mu_; }

 private:
  /// Throws InputError (naming \p path) unless the constants satisfy the conditions above.
  void validate(const Teuchos::ParameterList* list) const;

  double lambda_, mu_, kappa_, alpha_, beta_, gamma_, rho_, j_;
};

}  // namespace grainbridge::micropolar
