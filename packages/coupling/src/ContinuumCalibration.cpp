#include "grainbridge/coupling/ContinuumCalibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"

namespace grainbridge::coupling {
namespace {

/// Bonds whose stiffnesses agree to this (relative) count as alike; a lever-arm offset below it
/// (relative to the spacing) counts as zero.
constexpr double kUniformTolerance = 1e-12;

const Teuchos::Array<std::string>& modeNames() {
  static const Teuchos::Array<std::string> names =
      Teuchos::tuple<std::string>("None", "Volume Fraction", "Homogenized");
  return names;
}

/// InputError "\"<path>\" = \"<mode>\" cannot be applied: <why>".
[[noreturn]] void refuse(const std::string& path, const std::string& mode, const std::string& why) {
  throw InputError("parameter \"" + path + "\" = \"" + mode + "\" cannot be applied: " + why);
}

/// a and b agree to the relative tolerance \p tol.
bool alike(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b)); }

}  // namespace

const std::string& ContinuumCalibration::parameterName() {
  static const std::string name = "Continuum Calibration";
  return name;
}

const std::string& ContinuumCalibration::defaultMode() {
  static const std::string name = "None";
  return name;
}

Teuchos::RCP<const Teuchos::StringToIntegralParameterEntryValidator<int>>
ContinuumCalibration::validator() {
  static const auto v = Teuchos::rcp(new Teuchos::StringToIntegralParameterEntryValidator<int>(
      modeNames(),
      Teuchos::tuple<std::string>(
          "the micropolar material as the scene gives it",
          "the seed's scaling: lambda, mu, kappa, alpha, beta, gamma times the solid volume "
          "fraction phi = mean(4/3 pi R^3) / (A d) of the spheres in the beam",
          "lambda, mu, kappa, gamma from the chain's bonds so that uniform stretch, shear and "
          "curvature store the same energy per length (keeps the scene's kappa/mu; a heterogeneous "
          "chain: its bonds' series averages)"),
      Teuchos::tuple<int>(static_cast<int>(Mode::None), static_cast<int>(Mode::VolumeFraction),
                          static_cast<int>(Mode::Homogenized)),
      parameterName()));
  return v;
}

void ContinuumCalibration::addValidParameter(Teuchos::ParameterList& couplingValid) {
  couplingValid.set(parameterName(), defaultMode(),
                    "Material of the micropolar continuum: None (as given), Volume Fraction (the "
                    "seed's scaling of every elastic constant by phi) or Homogenized (matched to "
                    "the chain's EA, GA, EI); docs/theory/calibration.md",
                    validator());
}

ContinuumCalibration::Mode ContinuumCalibration::mode(const std::string& name,
                                                      const std::string& optionPath) {
  const auto& names = modeNames();
  for (Teuchos::Array<std::string>::size_type i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Mode>(i);
  std::ostringstream os;
  os << "parameter \"" << optionPath << "\" = \"" << name << "\" is not allowed: allowed";
  for (const auto& n : names) os << " \"" << n << "\"";
  throw InputError(os.str());
}

ContinuumCalibration::ChainStiffness ContinuumCalibration::chainStiffness(const dem::ParticleChain& chain) {
  const long long n = chain.numParticles();
  if (n < 2)
    throw InputError("the continuum calibration needs a chain of at least two particles (one bond); "
                     "\"Number of Particles\" is " + std::to_string(n));
  ChainStiffness s;
  s.uniform = true;
  double length = 0.0;
  double first[3] = {0, 0, 0}, firstTol = 0.0;
  for (long long b = 0; b + 1 < n; ++b) {
    const double d = chain.position(b + 1) - chain.position(b);
    // d is a difference of positions: it carries round-off of up to ~eps (|x_b| + |x_b+1|), which
    // on a long chain (x / d ~ 1e5) exceeds kUniformTolerance; bonds alike up to that round-off
    // are alike (the stiffnesses are linear in d, the lever-arm offset is a length like d).
    const double tol = kUniformTolerance + 4.0 * std::numeric_limits<double>::epsilon() *
                                               (std::abs(chain.position(b)) + std::abs(chain.position(b + 1))) / d;
    double la = 0.0, lb = 0.0;
    chain.leverArms(b, la, lb);
    // The law linearised at the glued reference state dn = dt = dw = 0: its Hessian there.
    // (For Hertz-Mindlin, diag(2 E* a, 8 G* a, E* a^3 / 2) with a = sqrt(R* delta0); the preload
    // F_n(delta0) is carried by the glue and gives no linear term.)
    dem::BondLaw::Response r;
    if (!chain.bond(b).evaluate(0.0, 0.0, 0.0, r))
      throw InputError("bond " + std::to_string(b) + " is not admissible at its reference state");
    const double kn = r.hessian[0], kt = r.hessian[4], kb = r.hessian[8];
    // Offset of the contact point from the midpoint between the centres: uniform curvature
    // (theta = k x, v = k x^2 / 2) gives the slip dt = k d e (0 for equal radii).
    const double e = la - 0.5 * d;
    const double EA = kn * d, GA = kt * d, EI = (kb + kt * e * e) * d, C = kt * e * d;
    s.EA += EA * d;
    s.GA += GA * d;
    s.EI += EI * d;
    // Compliances in series (d_i / X_i), the relaxed bending without the slip term.
    s.seriesEA += d / EA;
    s.seriesGA += d / GA;
    s.seriesEI += d / (kb * d);
    s.shearCurvature += C * d;
    length += d;
    if (b == 0) {
      first[0] = EA, first[1] = GA, first[2] = EI;
    } else if (!alike(EA, first[0], tol + firstTol) || !alike(GA, first[1], tol + firstTol) ||
               !alike(EI, first[2], tol + firstTol)) {
      s.uniform = false;
    }
    if (b == 0) firstTol = tol;
    if (std::abs(e) > tol * d) s.uniform = false;
  }
  s.EA /= length;
  s.GA /= length;
  s.EI /= length;
  s.shearCurvature /= length;
  s.seriesEA = length / s.seriesEA;
  s.seriesGA = length / s.seriesGA;
  s.seriesEI = length / s.seriesEI;
  s.spacing = length / static_cast<double>(n - 1);
  return s;
}

ContinuumCalibration::ChainInertia ContinuumCalibration::chainInertia(const dem::ParticleChain& chain) {
  const long long n = chain.numParticles();
  if (n < 2)
    throw InputError("the chain's inertia per length needs a chain of at least two particles; "
                     "\"Number of Particles\" is " + std::to_string(n));
  double m = 0.0, J = 0.0;
  for (long long i = 0; i < n; ++i) {
    m += chain.mass(i);
    J += chain.rotationalInertia(i);
  }
  const double spacing = (chain.position(n - 1) - chain.position(0)) / static_cast<double>(n - 1);
  ChainInertia inertia;
  inertia.massPerLength = m / static_cast<double>(n) / spacing;
  inertia.rotaryInertiaPerLength = J / static_cast<double>(n) / spacing;
  return inertia;
}

double ContinuumCalibration::volumeFraction(const dem::ParticleChain& chain,
                                            const micropolar::BeamCrossSection& section) {
  const long long n = chain.numParticles();
  if (n < 2)
    throw InputError("the solid volume fraction needs a chain of at least two particles; "
                     "\"Number of Particles\" is " + std::to_string(n));
  double volume = 0.0;
  for (long long i = 0; i < n; ++i) volume += 4.0 / 3.0 * kPi * std::pow(chain.radius(i), 3);
  volume /= static_cast<double>(n);
  const double spacing =
      (chain.position(n - 1) - chain.position(0)) / static_cast<double>(n - 1);
  return volume / (section.area() * spacing);
}

micropolar::MicropolarMaterial ContinuumCalibration::homogenizedMaterial(
    const ChainStiffness& t, const ChainInertia& inertia, const micropolar::BeamCrossSection& section,
    const micropolar::MicropolarMaterial& scene, const std::string& optionPath) {
  const std::string mode = "Homogenized";
  const double A = section.area(), I = section.secondMoment();
  if (!(t.EA > 0.0 && t.GA > 0.0 && t.EI > 0.0)) {
    std::ostringstream os;
    os << "the chain's stiffnesses must be positive, EA = " << t.EA << " N, GA = " << t.GA
       << " N, EI = " << t.EI << " N m^2";
    refuse(optionPath, mode, os.str());
  }
  // EA = (lambda + 2 mu + kappa) A and GA = (mu + kappa) A fix the two beam moduli.
  const double M = t.EA / A, S = t.GA / A;
  // EI = M I + gamma A fixes gamma: the couple stress can only add bending stiffness.
  double gamma = (t.EI - M * I) / A;
  if (gamma < 0.0 && -gamma * A <= kUniformTolerance * t.EI) gamma = 0.0;  // round-off at the bound
  if (gamma < 0.0) {
    const double r2 = t.EI / t.EA;
    std::ostringstream os;
    os << "Gamma would be negative (" << gamma << " N): the chain's EI = " << t.EI
       << " N m^2 is smaller than the bending stiffness of the axial stress alone, "
       << "(lambda + 2 mu + kappa) I = EA I / A = " << M * I << " N m^2 (EA = " << t.EA
       << " N, I / A = " << I / A << " m^2). An admissible material needs a cross-section with "
       << "I / A <= EI / EA = " << r2 << " m^2 (a circle of radius <= " << 2.0 * std::sqrt(r2)
       << " m, a rectangle of height <= " << std::sqrt(12.0 * r2) << " m)";
    refuse(optionPath, mode, os.str());
  }
  // Eringen's 3 lambda + 2 mu + kappa >= 0 with lambda = M - mu - S and kappa = S - mu reads
  // 3 M - 2 S - 2 mu >= 0: mu <= (3 M - 2 S) / 2, impossible for every mu > 0 if 3 M <= 2 S.
  if (!(3.0 * M > 2.0 * S)) {
    std::ostringstream os;
    os << "no positive-definite micropolar material has the chain's stiffnesses: with EA = " << t.EA
       << " N and GA = " << t.GA << " N, 3 lambda + 2 mu + kappa = 3 EA/A - 2 GA/A - 2 mu = "
       << 3.0 * M - 2.0 * S << " Pa - 2 mu < 0 for every mu > 0 (needs 3 EA > 2 GA, i.e. "
       << "3 k_n > 2 k_t)";
    refuse(optionPath, mode, os.str());
  }
  // The fourth modulus: the scene's ratio kappa / mu.
  const double ratio = scene.kappa() / scene.mu();
  const double mu = S / (1.0 + ratio);
  const double kappa = S - mu;
  double lambda = M - mu - S;
  const double eringen = 3.0 * lambda + 2.0 * mu + kappa;
  if (eringen < 0.0 && -eringen <= kUniformTolerance * M) {
    lambda = -(2.0 * mu + kappa) / 3.0;  // round-off at the bound
  } else if (eringen < 0.0) {
    const double ratioMin = (4.0 * S - 3.0 * M) / (3.0 * M - 2.0 * S);
    std::ostringstream os;
    os << "with the scene's Kappa / Mu = " << ratio << ", lambda = " << lambda << " Pa, mu = " << mu
       << " Pa, kappa = " << kappa << " Pa give 3 lambda + 2 mu + kappa = " << eringen
       << " Pa < 0 (not positive definite); the chain's stiffnesses (lambda + 2 mu + kappa = "
       << M << " Pa, mu + kappa = " << S << " Pa) admit Kappa / Mu >= " << ratioMin
       << ": raise the Kappa of the scene's Material";
    refuse(optionPath, mode, os.str());
  }
  // alpha and beta do no work in the beam; they follow gamma (the scene's ratios), which keeps
  // |beta| <= gamma and 3 alpha + beta + gamma >= 0. With the scene's gamma = 0 (then beta = 0,
  // alpha >= 0) they are kept.
  double alpha = scene.alpha(), beta = scene.beta();
  if (scene.gamma() > 0.0) {
    const double s = gamma / scene.gamma();
    alpha *= s;
    beta *= s;
  }
  // Inertia like stiffness (docs/theory/calibration.md, section 7): rho A = mu_chain and
  // rho (I + j A) = mu_r,chain, so every long-wave speed of the beam is the chain's.
  const double rho = inertia.massPerLength / A;
  // j >= 0: a section deeper than the grains (I / A > mu_r / mu = 2 R^2 / 5) carries more rotary
  // inertia than the chain even with j = 0. That does not matter in statics, so it is not
  // refused; j = 0 is the closest admissible value and a dynamic run warns about the mismatch
  // of the rotational cut-off (LongWaveSpeeds, the driver's wave-speed check).
  const double j = std::max(0.0, inertia.rotaryInertiaPerLength / inertia.massPerLength - I / A);
  try {
    return micropolar::MicropolarMaterial(lambda, mu, kappa, alpha, beta, gamma, rho, j);
  } catch (const InputError& e) {
    refuse(optionPath, mode, std::string("the homogenized material is not admissible: ") + e.what());
  }
}

Teuchos::ParameterList ContinuumCalibration::calibrate(const std::string& modeName,
                                                       const Teuchos::ParameterList& deList,
                                                       const Teuchos::ParameterList& feList,
                                                       const std::string& optionPath) {
  const Mode m = mode(modeName, optionPath);
  Teuchos::ParameterList out(feList);
  if (m == Mode::None) return out;

  // Read both lists as their modules do, on copies (validation fills in defaults).
  Teuchos::ParameterList de(deList), fe(feList);
  validateAndSetDefaults(de, *dem::ParticleChain::getValidParameters());
  validateAndSetDefaults(fe, *micropolar::MicropolarBeamModel::getValidParameters());
  const dem::ParticleChain chain(de);
  const micropolar::MicropolarMaterial scene(fe.sublist("Material"));
  const micropolar::BeamCrossSection section(fe.sublist("Cross Section"));
  if (chain.numParticles() < 2)
    refuse(optionPath, modeName,
           "the chain has " + std::to_string(chain.numParticles()) +
               " particle; a calibration needs at least one bond (\"" +
               parameterPath(de, "Number of Particles") + "\" >= 2)");

  double lambda = 0, mu = 0, kappa = 0, alpha = 0, beta = 0, gamma = 0, density = 0, microInertia = 0;
  std::string how;
  if (m == Mode::VolumeFraction) {
    const double phi = volumeFraction(chain, section);
    if (!(phi > 0.0 && phi <= 1.0)) {
      std::ostringstream os;
      os << "the solid volume fraction phi = mean(4/3 pi R^3) / (A d) = " << phi
         << " is out of range: allowed (0, 1] (the area A = " << section.area() << " m^2 of \""
         << parameterPath(fe, "Cross Section") << "\" is smaller than the spheres' volume per length)";
      refuse(optionPath, modeName, os.str());
    }
    lambda = phi * scene.lambda();
    mu = phi * scene.mu();
    kappa = phi * scene.kappa();
    alpha = phi * scene.alpha();
    beta = phi * scene.beta();
    gamma = phi * scene.gamma();
    density = phi * scene.density();  // the mixture density: rho A = m / d with the grains' rho
    microInertia = scene.microInertia();
    std::ostringstream os;
    os << "Volume Fraction, phi = " << phi;
    how = os.str();
  } else {
    ChainStiffness cs = chainStiffness(chain);
    std::string averaging = "";
    if (!cs.uniform) {
      // A heterogeneous chain: the bonds in series (docs/theory/calibration.md, section 8).
      cs.EA = cs.seriesEA;
      cs.GA = cs.seriesGA;
      cs.EI = cs.seriesEI;
      averaging = " (series averages of a heterogeneous chain)";
    }
    const ChainInertia ci = chainInertia(chain);
    const auto h = homogenizedMaterial(cs, ci, section, scene, optionPath);
    lambda = h.lambda(), mu = h.mu(), kappa = h.kappa(), alpha = h.alpha(), beta = h.beta(),
    gamma = h.gamma(), density = h.density(), microInertia = h.microInertia();
    std::ostringstream os;
    os << "Homogenized" << averaging << ", EA = " << cs.EA << " N, GA = " << cs.GA << " N, EI = " << cs.EI
       << " N m^2, mass " << ci.massPerLength << " kg/m, rotary inertia " << ci.rotaryInertiaPerLength
       << " kg m per length";
    how = os.str();
  }

  Teuchos::ParameterList& mat = out.sublist("Material");
  const std::string doc = "set by " + optionPath + " = " + how;
  mat.set("Elastic Constants", std::string("Lame"), doc);
  mat.remove("Young's Modulus", false);
  mat.remove("Poisson's Ratio", false);
  mat.set("Lambda", lambda, doc);
  mat.set("Mu", mu, doc);
  mat.set("Kappa", kappa, doc);
  mat.set("Alpha", alpha, doc);
  mat.set("Beta", beta, doc);
  mat.set("Gamma", gamma, doc);
  mat.set("Density", density, doc);
  mat.set("Micro-Inertia", microInertia, doc);
  return out;
}

}  // namespace grainbridge::coupling
