#include "grainbridge/micropolar/MicropolarMaterial.hpp"

#include <cmath>
#include <sstream>

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"

namespace grainbridge::micropolar {
namespace {


/// "Material->Mu" style name of a parameter, with or without a scene list.
std::string pathOf(const Teuchos::ParameterList* list, const std::string& name) {
  return list ? parameterPath(*list, name) : "Material->" + name;
}

/// InputError unless lo < v (lo <= v if closed) and finite; \p range describes it in words.
void require(const Teuchos::ParameterList* list, const std::string& name, double v, double lo,
             bool closed, const std::string& range) {
  const bool ok = std::isfinite(v) && (closed ? v >= lo : v > lo);
  if (ok) return;
  std::ostringstream os;
  os << "parameter \"" << pathOf(list, name) << "\" = " << v << " is out of range: allowed "
     << (closed ? "[" : "(") << lo << ", inf)";
  if (!range.empty()) os << " (" << range << ")";
  throw InputError(os.str());
}

}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> MicropolarMaterial::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Material"));
  Teuchos::setStringToIntegralParameter<int>(
      "Elastic Constants", "Lame",
      "Lame: Lambda and Mu are given; Young-Poisson: Young's Modulus and Poisson's Ratio are "
      "Eringen's technical constants, lambda = E nu/((1+nu)(1-2nu)), mu = E/(2(1+nu)) - kappa/2",
      Teuchos::tuple<std::string>("Lame", "Young-Poisson"), valid.get());
  valid->set("Lambda", 1.16e10, "Lame constant lambda in Pa (eq. 11); quartz 1.16e10");
  valid->set("Mu", 1.16e10, "Lame constant mu in Pa (> 0, eq. 11); quartz 1.16e10");
  valid->set("Young's Modulus", 2.9e10, "E in Pa (> 0), with Elastic Constants = Young-Poisson");
  valid->set("Poisson's Ratio", 0.25, "nu in (-1, 0.5), with Elastic Constants = Young-Poisson");
  valid->set("Kappa", 0.0, "Micropolar coupling modulus kappa in Pa (>= 0, eq. 11); 0: classical");
  valid->set("Alpha", 0.0, "Couple-stress modulus alpha in N (eq. 12); no work in the beam");
  valid->set("Beta", 0.0, "Couple-stress modulus beta in N (|beta| <= gamma, eq. 12); no work in the beam");
  valid->set("Gamma", 0.0, "Couple-stress modulus gamma in N (>= 0, eq. 12): m_13 = gamma theta'");
  valid->set("Density", 2650.0, "Mass density rho in kg/m^3 (> 0); quartz 2650");
  valid->set("Micro-Inertia", 0.0,
             "Micro-inertia j in m^2 (>= 0): intrinsic spin beta_3 = j theta_dot (eqs. 6, 10)");
  return valid;
}

MicropolarMaterial::MicropolarMaterial(double lambda, double mu, double kappa, double alpha,
                                       double beta, double gamma, double density,
                                       double microInertia)
    : lambda_(lambda), mu_(mu), kappa_(kappa), alpha_(alpha), beta_(beta), gamma_(gamma),
      rho_(density), j_(microInertia) {
  validate(nullptr);
}

MicropolarMaterial::MicropolarMaterial(const Teuchos::ParameterList& m) {
  kappa_ = m.get<double>("Kappa");
  require(&m, "Kappa", kappa_, 0.0, true, "kappa >= 0");
  if (m.get<std::string>("Elastic Constants") == "Young-Poisson") {
    const double E = getPositive(m, "Young's Modulus");
    const double nu = m.get<double>("Poisson's Ratio");
    requireInRange(m, "Poisson's Ratio", nu, -1.0, 0.5);
    if (nu == 0.5) requireInRange(m, "Poisson's Ratio", nu, -1.0, 0.4999999);
    lambda_ = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    mu_ = E / (2.0 * (1.0 + nu)) - 0.5 * kappa_;
    if (!(mu_ > 0.0)) {
      std::ostringstream os;
      os << "parameter \"" << parameterPath(m, "Kappa") << "\" = " << kappa_
         << " is out of range: with Young's Modulus " << E << " and Poisson's Ratio " << nu
         << " mu = E/(2(1+nu)) - kappa/2 must stay > 0, allowed [0, " << E / (1.0 + nu) << ")";
      throw InputError(os.str());
    }
  } else {
    lambda_ = m.get<double>("Lambda");
    mu_ = m.get<double>("Mu");
  }
  alpha_ = m.get<double>("Alpha");
  beta_ = m.get<double>("Beta");
  gamma_ = m.get<double>("Gamma");
  rho_ = m.get<double>("Density");
  j_ = m.get<double>("Micro-Inertia");
  validate(&m);
}

void MicropolarMaterial::validate(const Teuchos::ParameterList* list) const {
  const bool lame = !list || list->get<std::string>("Elastic Constants") == "Lame";
  // Which parameter a violated condition is reported on: the one the user typed.
  const std::string muName = lame ? "Mu" : "Young's Modulus";
  const std::string lambdaName = lame ? "Lambda" : "Poisson's Ratio";
  if (lame) require(list, "Mu", mu_, 0.0, false, "mu > 0: the shear modulus sigma_21 / gamma^sh");
  require(list, "Kappa", kappa_, 0.0, true, "kappa >= 0");
  require(list, muName, 2.0 * mu_ + kappa_, 0.0, false, "2 mu + kappa > 0");
  // eq. (15): sigma_11 = (lambda + 2mu + kappa) eps_11 must be a positive modulus; Eringen's
  // 3 lambda + 2 mu + kappa >= 0 is the stronger bound on lambda.
  if (lame) {
    const double lo = -(2.0 * mu_ + kappa_) / 3.0;
    if (!(std::isfinite(lambda_) && lambda_ >= lo)) {
      std::ostringstream os;
      os << "parameter \"" << pathOf(list, "Lambda") << "\" = " << lambda_
         << " is out of range: allowed [" << lo
         << ", inf) (3 lambda + 2 mu + kappa >= 0, which also makes lambda + 2 mu + kappa > 0)";
      throw InputError(os.str());
    }
  } else {
    require(list, lambdaName, lambda_ + 2.0 * mu_ + kappa_, 0.0, false, "lambda + 2 mu + kappa > 0");
  }
  require(list, "Gamma", gamma_, 0.0, true, "gamma >= 0");
  if (!(std::isfinite(beta_) && std::abs(beta_) <= gamma_)) {
    std::ostringstream os;
    os << "parameter \"" << pathOf(list, "Beta") << "\" = " << beta_ << " is out of range: allowed ["
       << -gamma_ << ", " << gamma_ << "] (|beta| <= gamma, Eringen's positive definiteness)";
    throw InputError(os.str());
  }
  {
    const double lo = -(beta_ + gamma_) / 3.0;
    if (!(std::isfinite(alpha_) && alpha_ >= lo)) {
      std::ostringstream os;
      os << "parameter \"" << pathOf(list, "Alpha") << "\" = " << alpha_
         << " is out of range: allowed [" << lo << ", inf) (3 alpha + beta + gamma >= 0)";
      throw InputError(os.str());
    }
  }
  require(list, "Density", rho_, 0.0, false, "");
  require(list, "Micro-Inertia", j_, 0.0, true, "");
}

}  // namespace grainbridge::micropolar
