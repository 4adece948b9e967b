// Continuum calibration (Coupling -> Continuum Calibration, docs/theory/calibration.md): the
// Homogenized micropolar beam stores the chain's energy in uniform stretch, shear and curvature
// (both models evaluated, Linear and Hertz-Mindlin bonds), None keeps the scene, Volume Fraction
// scales by an independently computed phi, and inadmissible cases are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <functional>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Tpetra_Core.hpp>

#include "ModelTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/ContinuumCalibration.hpp"
#include "grainbridge/coupling/LongWaveSpeeds.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"

using namespace grainbridge;
using coupling::ContinuumCalibration;

namespace {

constexpr double kE = 2.9e10, kNu = 0.25;  // quartz, as in the seed

/// A "Discrete Elements" list of \p n particles of radius \p R (or the given radii), quartz.
Teuchos::ParameterList chainList(int n, double R, const std::string& law, double delta0,
                                 const std::vector<double>& radii = {}) {
  Teuchos::ParameterList de("Discrete Elements");
  de.set("Number of Particles", n);
  de.set("Radius", R);
  if (!radii.empty()) de.set("Radii", Teuchos::Array<double>(radii.begin(), radii.end()));
  de.set("Density", 2650.0);
  de.set("Young's Modulus", kE);
  de.set("Poisson's Ratio", kNu);
  de.set("Origin", 0.0);
  auto& bond = de.sublist("Bond");
  bond.set("Law", law);
  bond.set("Initial Overlap", delta0);
  de.sublist("Boundary Conditions");
  return de;
}

Teuchos::ParameterList linearChain(int n, double R, double kn, double kt, double kb,
                                   double delta0 = 0.0) {
  auto de = chainList(n, R, "Linear", delta0);
  de.sublist("Bond").set("Normal Stiffness", kn);
  de.sublist("Bond").set("Tangential Stiffness", kt);
  de.sublist("Bond").set("Bending Stiffness", kb);
  return de;
}

/// A "Micropolar Continuum" list: Lame material, circular section of radius \p Rs, no mesh yet.
Teuchos::ParameterList beamList(double Rs, double lambda, double mu, double kappa, double gamma,
                                double alpha = 0.0, double beta = 0.0) {
  Teuchos::ParameterList p("Micropolar Continuum");
  auto& m = p.sublist("Material");
  m.set("Elastic Constants", "Lame");
  m.set("Lambda", lambda);
  m.set("Mu", mu);
  m.set("Kappa", kappa);
  m.set("Alpha", alpha);
  m.set("Beta", beta);
  m.set("Gamma", gamma);
  m.set("Density", 2650.0);
  m.set("Micro-Inertia", 1e-9);
  auto& s = p.sublist("Cross Section");
  s.set("Shape", "Circular");
  s.set("Radius", Rs);
  p.sublist("Boundary Conditions");
  return p;
}

/// Sets the mesh of \p fe: nodes at every \p stride-th of \p x (x.size() - 1 divisible by stride).
void meshOn(Teuchos::ParameterList& fe, const std::vector<double>& x, int stride,
            const std::string& shear) {
  Teuchos::Array<double> nodes;
  for (size_t i = 0; i < x.size(); i += stride) nodes.push_back(x[i]);
  fe.sublist("Mesh").set("Node Coordinates", nodes);
  fe.set("Shear Formulation", shear);
}

Teuchos::RCP<dem::ParticleChainModel> chainModel(Teuchos::ParameterList de) {
  return Teuchos::rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

Teuchos::RCP<micropolar::MicropolarBeamModel> beamModel(Teuchos::ParameterList fe) {
  return Teuchos::rcp(new micropolar::MicropolarBeamModel(fe, Tpetra::getDefaultComm()));
}

std::vector<double> positions(const dem::ParticleChainModel& m) {
  std::vector<double> x;
  for (long long i = 0; i < m.chain().numParticles(); ++i) x.push_back(m.chain().position(i));
  return x;
}

std::vector<double> nodes(const micropolar::MicropolarBeamModel& m) { return m.mesh().nodes(); }

/// A field (u, v, theta) of x.
using Field = std::function<void(double x, double& u, double& v, double& theta)>;

/// Stored energy of \p model (no boundary conditions: every dof free) in the state that takes
/// \p f at the points \p x (particle centres or nodes).
double storedEnergy(const MechanicsModelEvaluator& model, const std::vector<double>& x, const Field& f) {
  std::vector<double> q;
  for (double xi : x) {
    double u = 0, v = 0, t = 0;
    f(xi, u, v, t);
    q.insert(q.end(), {u, v, t});
  }
  auto state = Thyra::createMember(model.get_x_space());
  test::scatterAll(q, *state);
  return model.evaluateFields(*state, nullptr, nullptr, 0.0).energies.potential;
}

/// The three uniform states. Curvature is taken about the chain's midpoint c (a rigid motion
/// of the state about x = 0; centring keeps the round-off of its large transverse values small).
Field stretch(double e) {
  return [e](double x, double& u, double& v, double& t) { u = e * x, v = 0, t = 0; };
}
Field shear(double g) {
  return [g](double x, double& u, double& v, double& t) { u = 0, v = g * x, t = 0; };
}
Field curvature(double k, double c) {
  return [k, c](double x, double& u, double& v, double& t) {
    u = 0, v = 0.5 * k * (x - c) * (x - c), t = k * (x - c);
  };
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// Reads the material of a (calibrated) continuum list as the FE model does.
micropolar::MicropolarMaterial materialOf(const Teuchos::ParameterList& fe) {
  return beamModel(fe)->element().material();
}

/// Hertz-Mindlin reference stiffnesses of equal quartz spheres, independently of the code:
/// E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu)), a = sqrt(R/2 delta0).
void hertzStiffness(double R, double delta0, double& kn, double& kt, double& kb) {
  const double Es = kE / (2.0 * (1.0 - kNu * kNu)), Gs = kE / (4.0 * (2.0 - kNu) * (1.0 + kNu));
  const double a = std::sqrt(0.5 * R * delta0);
  kn = 2.0 * Es * a, kt = 8.0 * Gs * a, kb = 0.5 * Es * a * a * a;
}

void expectRefused(const std::function<void()>& f, const std::vector<std::string>& words) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' not in: " << what;
  }
}

}  // namespace

TEST(ContinuumCalibration, OptionHasADefaultAValidatorAndRefusesUnknownModes) {
  Teuchos::ParameterList valid("Coupling");
  ContinuumCalibration::addValidParameter(valid);
  EXPECT_EQ(valid.get<std::string>("Continuum Calibration"), "None");
  EXPECT_EQ(ContinuumCalibration::parameterName(), "Continuum Calibration");
  auto v = ContinuumCalibration::validator();
  EXPECT_EQ(v->getIntegralValue("Volume Fraction"), static_cast<int>(ContinuumCalibration::Mode::VolumeFraction));
  EXPECT_EQ(v->getIntegralValue("Homogenized"), static_cast<int>(ContinuumCalibration::Mode::Homogenized));
  Teuchos::ParameterList scene("Coupling");
  scene.set("Continuum Calibration", "Homogenised");
  EXPECT_ANY_THROW(scene.validateParameters(valid));
  expectRefused([] { ContinuumCalibration::mode("Homogenised"); },
                {"Coupling->Continuum Calibration", "\"Homogenized\"", "\"None\""});
  const auto de = linearChain(5, 5e-4, 1e6, 4e5, 0.1);
  const auto fe = beamList(5e-4, 1.16e10, 1.16e10, 0.0, 0.0);
  expectRefused([&] { ContinuumCalibration::calibrate("volume fraction", de, fe); },
                {"Continuum Calibration", "Volume Fraction"});
}

TEST(ContinuumCalibration, NoneReturnsTheSceneUnchanged) {
  const auto de = linearChain(5, 5e-4, 1e6, 4e5, 0.1);
  auto fe = beamList(5e-4, 1.1e10, 1.2e10, 3e9, 7.0, 1.0, 2.0);
  fe.sublist("Mesh").set("Number of Elements", 4);
  const auto out = ContinuumCalibration::calibrate("None", de, fe);
  EXPECT_TRUE(out == fe);
  const auto mat = materialOf(out);
  EXPECT_EQ(mat.lambda(), 1.1e10);
  EXPECT_EQ(mat.mu(), 1.2e10);
  EXPECT_EQ(mat.kappa(), 3e9);
  EXPECT_EQ(mat.gamma(), 7.0);
}

TEST(ContinuumCalibration, VolumeFractionScalesEveryElasticConstantByPhi) {
  const double R = 5e-4, delta0 = 5e-7, Rs = 6e-4;
  // phi of equal spheres at spacing d = 2R - delta0 in a circular section of radius Rs.
  const double phiEqual = (4.0 / 3.0 * kPi * R * R * R) / (kPi * Rs * Rs * (2.0 * R - delta0));
  // Unequal radii: mean particle volume over the mean centre spacing.
  const std::vector<double> radii = {4e-4, 5e-4, 6e-4, 5e-4, 4.5e-4};
  double vol = 0.0, span = 0.0;
  for (size_t i = 0; i < radii.size(); ++i) {
    vol += 4.0 / 3.0 * kPi * std::pow(radii[i], 3) / radii.size();
    if (i > 0) span += radii[i - 1] + radii[i] - delta0;
  }
  const double phiMixed = vol / (kPi * Rs * Rs * span / (radii.size() - 1));

  struct Case {
    Teuchos::ParameterList de;
    double phi;
  };
  std::vector<Case> cases = {{chainList(7, R, "Hertz-Mindlin", delta0), phiEqual},
                             {chainList(5, R, "Hertz-Mindlin", delta0, radii), phiMixed}};
  for (auto& c : cases) {
    ASSERT_GT(c.phi, 0.0);
    ASSERT_LT(c.phi, 1.0);
    auto fe = beamList(Rs, 1.16e10, 1.16e10, 2e9, 3.0, 0.5, -1.0);
    fe.sublist("Mesh").set("Number of Elements", 3);
    const auto scene = materialOf(fe);
    const auto out = ContinuumCalibration::calibrate("Volume Fraction", c.de, fe);
    const auto m = materialOf(out);
    EXPECT_NEAR(m.lambda(), c.phi * 1.16e10, 1e-14 * 1.16e10);
    EXPECT_NEAR(m.mu(), c.phi * 1.16e10, 1e-14 * 1.16e10);
    EXPECT_NEAR(m.kappa(), c.phi * 2e9, 1e-14 * 2e9);
    EXPECT_NEAR(m.gamma(), c.phi * 3.0, 1e-14 * 3.0);
    EXPECT_NEAR(m.alpha(), c.phi * 0.5, 1e-14);
    EXPECT_NEAR(m.beta(), c.phi * -1.0, 1e-14);
    // The density is the mixture's, phi rho_s: the beam carries the chain's mass per length
    // (n particles of 4/3 pi R_i^3 rho_s per n mean spacings, rho_s = 2650 as in the scene).
    EXPECT_NEAR(m.density(), c.phi * scene.density(), 1e-14 * scene.density());
    const auto x = positions(*chainModel(c.de));
    double chainMass = 0.0;
    for (double r : (radii.size() == x.size() ? radii : std::vector<double>(x.size(), R)))
      chainMass += 2650.0 * 4.0 / 3.0 * kPi * r * r * r;
    const double meanSpacing = (x.back() - x.front()) / (x.size() - 1);
    EXPECT_NEAR(m.density() * kPi * Rs * Rs, chainMass / x.size() / meanSpacing, 1e-13 * chainMass / meanSpacing);
    EXPECT_EQ(m.microInertia(), scene.microInertia());
    // All three beam stiffnesses scale by phi: their ratios are the scene's, not the chain's.
    const auto sceneBeam = beamModel(fe), calBeam = beamModel(out);
    EXPECT_NEAR(calBeam->element().axialStiffness() / sceneBeam->element().axialStiffness(), c.phi, 1e-14);
    EXPECT_NEAR(calBeam->element().shearStiffness() / sceneBeam->element().shearStiffness(), c.phi, 1e-14);
    EXPECT_NEAR(calBeam->element().bendingStiffness() / sceneBeam->element().bendingStiffness(), c.phi, 1e-14);
  }

  // Young-Poisson input is scaled through its Lame constants and returned as Lame.
  auto fe = beamList(Rs, 0, 0, 2e9, 0.0);
  fe.sublist("Mesh").set("Number of Elements", 3);
  fe.sublist("Material").set("Elastic Constants", "Young-Poisson");
  fe.sublist("Material").set("Young's Modulus", kE);
  fe.sublist("Material").set("Poisson's Ratio", kNu);
  const auto out = ContinuumCalibration::calibrate("Volume Fraction", cases[0].de, fe);
  EXPECT_EQ(out.sublist("Material").get<std::string>("Elastic Constants"), "Lame");
  EXPECT_FALSE(out.sublist("Material").isParameter("Young's Modulus"));
  const auto m = materialOf(out);
  const double lambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), mu = kE / (2 * (1 + kNu)) - 1e9;
  EXPECT_NEAR(m.lambda(), phiEqual * lambda, 1e-14 * lambda);
  EXPECT_NEAR(m.mu(), phiEqual * mu, 1e-14 * mu);
  EXPECT_NEAR(m.kappa(), phiEqual * 2e9, 1e-14 * 2e9);
}

TEST(ContinuumCalibration, VolumeFractionAboveOneIsRefused) {
  const double R = 5e-4;
  const auto de = chainList(5, R, "Hertz-Mindlin", 5e-7);
  // A section of radius R/2 holds less than the spheres: phi = 8/3 / (2 - 1e-3) > 1.
  auto fe = beamList(0.5 * R, 1.16e10, 1.16e10, 0.0, 0.0);
  expectRefused([&] { ContinuumCalibration::calibrate("Volume Fraction", de, fe); },
                {"Coupling->Continuum Calibration", "\"Volume Fraction\"", "phi", "(0, 1]"});
}

TEST(ContinuumCalibration, ChainStiffnessIsTheLinearisedBondLawTimesTheSpacing) {
  const double R = 5e-4, delta0 = 5e-7, d = 2 * R - delta0;
  {
    auto m = chainModel(linearChain(6, R, 1e6, 4e5, 0.1, delta0));
    const auto s = ContinuumCalibration::chainStiffness(m->chain());
    EXPECT_NEAR(s.spacing, d, 1e-15 * d);
    EXPECT_NEAR(s.EA, 1e6 * d, 1e-13 * 1e6 * d);
    EXPECT_NEAR(s.GA, 4e5 * d, 1e-13 * 4e5 * d);
    EXPECT_NEAR(s.EI, 0.1 * d, 1e-13 * 0.1 * d);
    EXPECT_EQ(s.shearCurvature, 0.0);
    EXPECT_TRUE(s.uniform);
  }
  {
    auto m = chainModel(chainList(6, R, "Hertz-Mindlin", delta0));
    double kn, kt, kb;
    hertzStiffness(R, delta0, kn, kt, kb);
    const auto s = ContinuumCalibration::chainStiffness(m->chain());
    EXPECT_NEAR(s.EA, kn * d, 1e-13 * kn * d);
    EXPECT_NEAR(s.GA, kt * d, 1e-13 * kt * d);
    EXPECT_NEAR(s.EI, kb * d, 1e-13 * kb * d);
    EXPECT_TRUE(s.uniform);
  }
}

namespace {

/// The Homogenized continuum of \p de on a circular section of radius \p Rs with the scene's
/// kappa / mu = \p ratio stores the chain's energy in each uniform state: nodes at the particles
/// and at every second particle, both shear formulations. \p cubic(e) is the relative cubic term
/// of the bond law's stretch energy at strain e (0 for Linear, -e d / (6 delta0) for
/// Hertz-Mindlin): the DE stretch energy must equal the beam's times (1 + cubic(e)) to 1e-10.
void checkHomogenizedEnergies(const Teuchos::ParameterList& de, double Rs, double ratio,
                              const std::function<double(double)>& cubic) {
  const double mu0 = 1.16e10;
  const auto fe = beamList(Rs, 1.16e10, mu0, ratio * mu0, 2.0, 0.5, -1.0);
  const auto out = ContinuumCalibration::calibrate("Homogenized", de, fe);
  auto dem = chainModel(de);
  const auto s = ContinuumCalibration::chainStiffness(dem->chain());
  const auto x = positions(*dem);
  const double L = x.back() - x.front(), c = 0.5 * (x.front() + x.back());

  // The calibrated material: beam stiffnesses equal to the chain's, kappa / mu and
  // alpha : beta : gamma as in the scene.
  const auto mat = materialOf(out);
  EXPECT_NEAR(mat.kappa() / mat.mu(), ratio, 1e-13 * std::max(1.0, ratio));
  EXPECT_NEAR(mat.alpha() / mat.gamma(), 0.25, 1e-14);
  EXPECT_NEAR(mat.beta() / mat.gamma(), -0.5, 1e-14);
  EXPECT_GT(mat.gamma(), 0.0);

  // Strain amplitudes: small enough for the Hertz law (|dn| = 1e-5 delta0 at most), any value
  // is fine for the linear law.
  const double e = 1e-5 * 1e-3 * 5e-4 / s.spacing;  // dn = 5e-12 m
  const double g = 1e-6, k = 1e-3;
  for (int stride : {1, 2}) {
    for (const std::string shearForm : {"Reduced Integration", "Interdependent"}) {
      auto feMesh = out;
      meshOn(feMesh, x, stride, shearForm);
      auto fem = beamModel(feMesh);
      const auto xn = nodes(*fem);
      ASSERT_EQ(xn.back(), x.back());
      SCOPED_TRACE("stride " + std::to_string(stride) + ", " + shearForm);
      EXPECT_NEAR(fem->element().axialStiffness(), s.EA, 1e-13 * s.EA);
      EXPECT_NEAR(fem->element().shearStiffness(), s.GA, 1e-13 * s.GA);
      EXPECT_NEAR(fem->element().bendingStiffness(), s.EI, 1e-13 * s.EI);

      // Stretch (tension and compression).
      for (double sign : {1.0, -1.0}) {
        const double Ude = storedEnergy(*dem, x, stretch(sign * e));
        const double Ufe = storedEnergy(*fem, xn, stretch(sign * e));
        EXPECT_NEAR(Ufe, 0.5 * s.EA * e * e * L, 1e-12 * Ufe);
        EXPECT_LT(rel(Ude, Ufe * (1.0 + cubic(sign * e))), 1e-10) << Ude << " " << Ufe;
      }
      // Uniform curvature: no shear strain in either model, any shear formulation.
      {
        const double Ude = storedEnergy(*dem, x, curvature(k, c));
        const double Ufe = storedEnergy(*fem, xn, curvature(k, c));
        EXPECT_NEAR(Ude, 0.5 * s.EI * k * k * L, 1e-10 * Ude);
        EXPECT_LT(rel(Ude, Ufe), 1e-10) << Ude << " " << Ufe;
      }
      // Uniform shear: nodal v = g x, theta = 0. The reduced-integration element carries
      // GA g^2 / 2 per length exactly; the interdependent one relaxes to GA_e = GA phi/(1+phi)
      // (docs/theory/calibration.md, section 5).
      {
        const double Ude = storedEnergy(*dem, x, shear(g));
        const double Ufe = storedEnergy(*fem, xn, shear(g));
        EXPECT_NEAR(Ude, 0.5 * s.GA * g * g * L, 1e-10 * Ude);
        const double factor = fem->element().elementShearStiffness(0) / fem->element().shearStiffness();
        if (shearForm == "Reduced Integration") {
          EXPECT_EQ(factor, 1.0);
        }
        EXPECT_LT(rel(factor * Ude, Ufe), 1e-10) << Ude << " " << Ufe;
      }
    }
  }
}

}  // namespace

TEST(ContinuumCalibration, HomogenizedLinearChainStoresTheChainEnergy) {
  // k_b / k_n = 1e-7 m^2 > I/A = Rs^2/4 = 6.25e-8 m^2: gamma > 0. Every kappa/mu is admissible
  // (3 k_n > 4 k_t).
  for (double ratio : {0.0, 0.25, 4.0}) {
    SCOPED_TRACE("kappa/mu " + std::to_string(ratio));
    checkHomogenizedEnergies(linearChain(11, 5e-4, 1e6, 4e5, 0.1, 5e-7), 5e-4, ratio,
                             [](double) { return 0.0; });
  }
  checkHomogenizedEnergies(linearChain(9, 2e-3, 3e7, 2e7, 400.0), 3e-3, 1.0,
                           [](double) { return 0.0; });
}

TEST(ContinuumCalibration, HomogenizedHertzChainStoresTheLinearisedEnergy) {
  // The Hertz energy at small strain: U = C sqrt(delta0) dn^2 (1 - dn/(6 delta0) - dn^2/(48
  // delta0^2) - ...), C = E* sqrt(R*). With |dn| = 1e-5 delta0 the cubic term is 1.7e-6 relative
  // and is included; the quartic one (2e-12) is below the 1e-10 tolerance. Shear and curvature
  // states leave dn = 0, where the law is exactly quadratic.
  for (double delta0Rel : {1e-3, 1e-2}) {
    const double R = 5e-4, delta0 = delta0Rel * R, d = 2 * R - delta0;
    const double a = std::sqrt(0.5 * R * delta0);
    SCOPED_TRACE("delta0 / R = " + std::to_string(delta0Rel));
    // Hertz: 3 k_n > 2 k_t always; kappa/mu >= 1/3 for nu = 0.25 (see the refusal test);
    // gamma >= 0 needs a section radius <= a.
    auto de = chainList(11, R, "Hertz-Mindlin", delta0);
    checkHomogenizedEnergies(de, 0.5 * a, 1.0, [d, delta0](double e) { return -e * d / (6.0 * delta0); });
  }
}

TEST(ContinuumCalibration, ReducedIntegrationBeamOnTheParticlesHasTheChainStiffness) {
  // With equal radii the chain's bond kinematics are the reduced-integration element's midpoint
  // strains times d: the tangent energies 1/2 q^T K q agree for every state, not only the
  // uniform ones.
  const double R = 5e-4, delta0 = 5e-7;
  const double a = std::sqrt(0.5 * R * delta0);
  std::vector<std::pair<Teuchos::ParameterList, double>> cases = {
      {linearChain(7, R, 1e6, 4e5, 0.1, delta0), 5e-4}, {chainList(7, R, "Hertz-Mindlin", delta0), 0.5 * a}};
  for (auto& [de, Rs] : cases) {
    auto out = ContinuumCalibration::calibrate("Homogenized", de, beamList(Rs, 1e10, 1e10, 1e10, 1.0));
    auto dem = chainModel(de);
    meshOn(out, positions(*dem), 1, "Reduced Integration");
    auto fem = beamModel(out);
    test::State s0;
    s0.x.assign(dem->get_x_space()->dim(), 0.0);
    const auto Kde = test::denseW(*dem, s0, 1.0, 0.0), Kfe = test::denseW(*fem, s0, 1.0, 0.0);
    // Relative to the largest entry of each block (k_n, k_t and k_b differ by ~10 decades).
    const int n = dem->get_x_space()->dim();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double scale = std::sqrt(std::abs(Kde[i * n + i] * Kde[j * n + j]));
        EXPECT_NEAR(Kfe[i * n + j], Kde[i * n + j], 1e-12 * scale) << i << " " << j;
      }
  }
}

// A long chain of equal grains is uniform although its spacings, differences of positions up to
// 100 m, carry round-off of ~eps x / d ~ 2e-11 relative (above the plain 1e-12 tolerance: the
// benchmark's 33333-particle window was refused). Homogenized must accept it.
TEST(ContinuumCalibration, ALongChainOfEqualGrainsIsUniformDespiteTheRoundOffOfItsSpacings) {
  const double R = 5e-4, delta0 = 5e-7, d = 2 * R - delta0;
  auto m = chainModel(chainList(100001, R, "Hertz-Mindlin", delta0));
  const auto& chain = m->chain();
  double worst = 0.0;
  for (long long b = 0; b + 1 < chain.numParticles(); ++b)
    worst = std::max(worst, std::abs(chain.position(b + 1) - chain.position(b) - d) / d);
  EXPECT_GT(worst, 1e-12) << "the chain is not long enough to show the round-off";
  const auto s = ContinuumCalibration::chainStiffness(chain);
  EXPECT_TRUE(s.uniform) << "largest spacing round-off " << worst;
  // The mean spacing is (x_n - x_0) / (n - 1), and x_n is a sum of n - 1 spacings: relative
  // round-off up to (n - 1) eps (measured 4e-12).
  EXPECT_NEAR(s.spacing, d, 1e5 * std::numeric_limits<double>::epsilon() * d);
}

TEST(ContinuumCalibration, UnequalRadiiChainStiffnessIncludesTheLeverArmsAndHomogenizesInSeries) {
  // Radii growing along the chain: the contact point lies off the midpoint (e = l_a - d/2 =
  // (R_a^2 - R_b^2) / (2 d)), so uniform curvature slips the bonds and couples to shear.
  const std::vector<double> radii = {4e-4, 4.5e-4, 5e-4, 5.5e-4, 6e-4, 6.5e-4};
  auto de = chainList(6, 5e-4, "Hertz-Mindlin", 2e-7, radii);
  auto dem = chainModel(de);
  const auto s = ContinuumCalibration::chainStiffness(dem->chain());
  EXPECT_FALSE(s.uniform);
  EXPECT_LT(s.shearCurvature, 0.0);
  const auto x = positions(*dem);
  const double L = x.back() - x.front(), c = 0.5 * (x.front() + x.back());
  const double g = 1e-6, k = 1e-3;
  EXPECT_LT(rel(storedEnergy(*dem, x, shear(g)), 0.5 * s.GA * g * g * L), 1e-12);
  EXPECT_LT(rel(storedEnergy(*dem, x, curvature(k, c)), 0.5 * s.EI * k * k * L), 1e-10);
  const Field both = [&](double xi, double& u, double& v, double& t) {
    curvature(k, c)(xi, u, v, t);
    v += g * xi;
  };
  EXPECT_LT(rel(storedEnergy(*dem, x, both), (0.5 * s.GA * g * g + 0.5 * s.EI * k * k + s.shearCurvature * g * k) * L),
            1e-10);
  // Without the lever-arm term EI would be sum(k_b d^2) / L. The slip k_t e^2 term dominates
  // here (EI is ~40 times that): the Hertz bending bond k_b = E* a^3 / 2 is tiny.
  double EIplain = 0.0;
  for (long long b = 0; b + 1 < dem->chain().numParticles(); ++b) {
    double kr[3];
    dem->chain().bond(b).referenceStiffness(kr);
    const double d = x[b + 1] - x[b];
    EIplain += kr[2] * d * d / L;
  }
  EXPECT_GT(s.EI / EIplain, 10.0);
  // Homogenized takes the series averages of such a chain (docs/theory/calibration.md, 8):
  // (lambda + 2 mu + kappa) A = L / sum(d_i / EA_i), (mu + kappa) A = L / sum(d_i / GA_i).
  double cA = 0.0, cG = 0.0, length = 0.0;
  for (long long b = 0; b + 1 < dem->chain().numParticles(); ++b) {
    double kr[3];
    dem->chain().bond(b).referenceStiffness(kr);
    const double d = x[b + 1] - x[b];
    cA += 1.0 / kr[0];
    cG += 1.0 / kr[1];
    length += d;
  }
  const double Rs = 1e-6, A = kPi * Rs * Rs;
  const auto out = ContinuumCalibration::calibrate("Homogenized", de, beamList(Rs, 1e10, 1e10, 1e10, 0.0));
  const auto& m = out.sublist("Material");
  EXPECT_NEAR((m.get<double>("Lambda") + 2 * m.get<double>("Mu") + m.get<double>("Kappa")) * A, length / cA,
              1e-12 * length / cA);
  EXPECT_NEAR((m.get<double>("Mu") + m.get<double>("Kappa")) * A, length / cG, 1e-12 * length / cG);
}

TEST(ContinuumCalibration, HeterogeneousChainInTensionHasTheTipDisplacementOfItsHomogenizedBeam) {
  // A parallel-bond chain (linear springs) with random radii and moduli, clamped at particle 0,
  // pulled by F at the last particle. Statics of springs in series: the tip moves by
  // u = F sum_i 1 / k_n,i with k_n,i = pi R_bar_i^2 / (R_a / E_a + R_b / E_b) (the two halves of
  // the cement cylinder in series, R_bar = min(R_a, R_b)). The chain's own stiffness matrix,
  // solved for that load, gives it; so does the Homogenized beam, u = F L / ((lambda + 2 mu +
  // kappa) A) with L = x_last - x_0: the calibration's series average.
  const int n = 9;
  auto de = chainList(n, 5e-4, "Parallel Bond", 0.0);
  de.set("Seed", 17);
  auto& r = de.sublist("Radius Distribution");
  r.set("Type", "Uniform");
  r.set("Lower Bound", 4e-4);
  r.set("Upper Bound", 6e-4);
  auto& e = de.sublist("Young's Modulus Distribution");
  e.set("Type", "Weibull");
  e.set("Weibull Modulus", 4.0);
  e.set("Scale", kE);
  auto& clamp = de.sublist("Boundary Conditions").sublist("clamp");
  clamp.set("Type", "Displacement");
  clamp.set("Particles", Teuchos::Array<int>(1, 0));
  clamp.set("Components", Teuchos::Array<std::string>(Teuchos::tuple<std::string>("x", "y", "rotation")));
  auto dem = chainModel(de);
  const auto& chain = dem->chain();
  double compliance = 0.0;
  for (long long b = 0; b + 1 < n; ++b) {
    const double Ra = chain.radius(b), Rb = chain.radius(b + 1), Rbar = std::min(Ra, Rb);
    compliance += (Ra / chain.youngsModulus(b) + Rb / chain.youngsModulus(b + 1)) / (kPi * Rbar * Rbar);
  }
  const double F = 1e-3, uExact = F * compliance;
  // The chain: K u = f on the free dofs (particle 0 clamped), by Gaussian elimination.
  test::State s0;
  const int m = dem->get_x_space()->dim();
  ASSERT_EQ(m, 3 * (n - 1));
  s0.x.assign(m, 0.0);
  std::vector<double> f(m, 0.0);
  f[m - 3] = F;  // x of the last particle
  const auto u = test::denseSolve(test::denseW(*dem, s0, 1.0, 0.0), f);
  // Round-off of a 24-dof elimination with stiffnesses over ~12 decades: far below 1e-10.
  EXPECT_NEAR(u[m - 3], uExact, 1e-10 * uExact);
  const double Rs = 1e-4, A = kPi * Rs * Rs;
  const auto out = ContinuumCalibration::calibrate("Homogenized", de, beamList(Rs, 1e10, 1e10, 1e10, 1.0));
  const auto& mat = out.sublist("Material");
  const double EA = (mat.get<double>("Lambda") + 2 * mat.get<double>("Mu") + mat.get<double>("Kappa")) * A;
  const double L = chain.position(n - 1) - chain.position(0);
  EXPECT_NEAR(F * L / EA, uExact, 1e-12 * uExact);
  // The energy average (Voigt) would be stiffer: the heterogeneity matters here.
  EXPECT_GT(ContinuumCalibration::chainStiffness(chain).EA, 1.01 * EA);
}

TEST(ContinuumCalibration, InadmissibleHomogenizationsAreRefusedWithTheirNumbers) {
  const double R = 5e-4, delta0 = 5e-7;
  const auto hertz = chainList(7, R, "Hertz-Mindlin", delta0);
  // A section as wide as the particles: the axial stress alone bends it harder than the contact
  // discs (EA I/A > EI_chain, a^2/4 < R^2/4), so gamma would be negative.
  expectRefused([&] { ContinuumCalibration::calibrate("Homogenized", hertz, beamList(R, 1e10, 1e10, 1e10, 0.0)); },
                {"Coupling->Continuum Calibration", "\"Homogenized\"", "Gamma would be negative", "I / A <="});
  // kappa = 0 (the default) with a Hertz chain: lambda = EA/A - 2 GA/A < -(2 mu)/3.
  const double a = std::sqrt(0.5 * R * delta0);
  expectRefused([&] { ContinuumCalibration::calibrate("Homogenized", hertz, beamList(0.5 * a, 1e10, 1e10, 0.0, 0.0)); },
                {"Continuum Calibration", "3 lambda + 2 mu + kappa", "Kappa / Mu >="});
  // The smallest admissible ratio for nu = 0.25: (4 s - 3) / (3 - 2 s) with s = k_t / k_n =
  // 2 (1 - nu) / (2 - nu) = 6/7, i.e. 1/3: just above it works, just below it is refused.
  EXPECT_NO_THROW(ContinuumCalibration::calibrate("Homogenized", hertz, beamList(0.5 * a, 1e10, 1e10, 0.334e10, 0.0)));
  EXPECT_THROW(ContinuumCalibration::calibrate("Homogenized", hertz, beamList(0.5 * a, 1e10, 1e10, 0.332e10, 0.0)),
               InputError);
  // Linear bonds with 3 k_n <= 2 k_t: no positive-definite material for any kappa/mu.
  expectRefused([&] {
    ContinuumCalibration::calibrate("Homogenized", linearChain(5, R, 1e6, 1.6e6, 1.0), beamList(1e-4, 1e10, 1e10, 1e12, 0.0));
  }, {"Continuum Calibration", "no positive-definite", "3 k_n > 2 k_t"});
  // One particle: nothing to calibrate against.
  expectRefused([&] {
    ContinuumCalibration::calibrate("Volume Fraction", chainList(1, R, "Hertz-Mindlin", delta0), beamList(R, 1e10, 1e10, 0.0, 0.0));
  }, {"Continuum Calibration", "Number of Particles"});
  // Bad scene lists are the modules' own input errors.
  auto bad = beamList(R, 1e10, -1e10, 0.0, 0.0);
  expectRefused([&] { ContinuumCalibration::calibrate("Volume Fraction", hertz, bad); }, {"Mu"});
}

// Inertia like stiffness (issue 13): with the beam's nodes on the particles and lumped masses,
// an interior node carries exactly an interior particle's mass and rotational inertia, computed
// here from the spheres (m = 4/3 pi R^3 rho, J = 2/5 m R^2), for Linear and Hertz-Mindlin chains.
TEST(ContinuumCalibration, HomogenizedBeamOnTheParticlesHasTheChainMassAndRotaryInertia) {
  const double R = 5e-4, delta0 = 5e-7;
  const double a = std::sqrt(0.5 * R * delta0);
  const double m = 2650.0 * 4.0 / 3.0 * kPi * R * R * R, J = 0.4 * m * R * R;
  std::vector<std::pair<Teuchos::ParameterList, double>> cases = {
      {linearChain(7, R, 1e6, 4e5, 0.1, delta0), 5e-4}, {chainList(7, R, "Hertz-Mindlin", delta0), 0.5 * a}};
  for (auto& [de, Rs] : cases) {
    auto out = ContinuumCalibration::calibrate("Homogenized", de, beamList(Rs, 1e10, 1e10, 1e10, 1.0));
    const auto mat = materialOf(out);
    const double A = kPi * Rs * Rs, I = 0.25 * kPi * Rs * Rs * Rs * Rs, d = 2.0 * R - delta0;
    EXPECT_NEAR(mat.density() * A, m / d, 1e-13 * m / d);
    EXPECT_NEAR(mat.density() * (I + mat.microInertia() * A), J / d, 1e-13 * J / d);
    EXPECT_GT(mat.microInertia(), 0.0);
    auto dem = chainModel(de);
    meshOn(out, positions(*dem), 1, "Reduced Integration");
    out.set("Mass", "Lumped");
    auto fem = beamModel(out);
    test::State s0;
    s0.x.assign(dem->get_x_space()->dim(), 0.0);
    const auto Mde = test::denseW(*dem, s0, 0.0, 1.0), Mfe = test::denseW(*fem, s0, 0.0, 1.0);
    const int n = dem->get_x_space()->dim();
    for (int p = 1; p + 1 < n / 3; ++p)
      for (int c = 0; c < 3; ++c) {
        const int i = 3 * p + c;
        const double expected = c < 2 ? m : J;
        EXPECT_NEAR(Mde[i * n + i], expected, 1e-13 * expected) << "particle " << p;
        EXPECT_NEAR(Mfe[i * n + i], expected, 1e-12 * expected) << "node " << p << " component " << c;
      }
  }
}

// A section whose own rotary inertia per mass I / A exceeds the grains' 2 R^2 / 5 cannot carry
// the chain's rotary inertia with j >= 0: j = 0 (the closest admissible value; statics do not
// depend on it), the mass per length still matches, and the rotational cut-off differs by
// sqrt(mu_r,chain / (rho I)) - 1, which the wave-speed comparison reports.
TEST(ContinuumCalibration, HomogenizedSectionTooDeepForTheGrainsRotaryInertiaGetsNoMicroInertia) {
  const double R = 5e-4, Rs = 1e-3;
  // k_b / k_n = 1e-6 m^2 >= I / A = Rs^2 / 4 = 2.5e-7 m^2 (gamma >= 0), but 2 R^2 / 5 = 1e-7 m^2.
  const auto de = linearChain(5, R, 1e6, 4e5, 1.0);
  auto fe = beamList(Rs, 1e10, 1e10, 1e10, 1.0);
  fe.sublist("Mesh").set("Number of Elements", 4);
  const auto out = ContinuumCalibration::calibrate("Homogenized", de, fe);
  const auto mat = materialOf(out);
  EXPECT_EQ(mat.microInertia(), 0.0);
  const double m = 2650.0 * 4.0 / 3.0 * kPi * R * R * R, d = 2.0 * R, A = kPi * Rs * Rs;
  EXPECT_NEAR(mat.density() * A, m / d, 1e-13 * m / d);
  std::string which;
  const double mismatch = coupling::LongWaveSpeeds::ofContinuum(out).largestRelativeDifference(
      coupling::LongWaveSpeeds::ofChain(de), &which);
  EXPECT_EQ(which, "rotational");
  EXPECT_NEAR(mismatch, std::abs(std::sqrt(0.4 * R * R / (0.25 * Rs * Rs)) - 1.0), 1e-12);
}

// The long-wave limits of a Linear chain in closed form, d sqrt(k / m): axial k_n, shear k_t,
// flexural d sqrt(k_b / m) (m^2/s), rotational cut-off d sqrt(k_t / J) (1/s); the Homogenized beam
// has the same four, None (the scene's quartz disc) differs.
TEST(ContinuumCalibration, HomogenizedBeamHasTheChainsLongWaveSpeeds) {
  const double R = 5e-4, kn = 1e6, kt = 4e5, kb = 0.1;
  const double m = 2650.0 * 4.0 / 3.0 * kPi * R * R * R, J = 0.4 * m * R * R, d = 2.0 * R;
  const auto de = linearChain(9, R, kn, kt, kb);
  const auto chain = coupling::LongWaveSpeeds::ofChain(de);
  EXPECT_NEAR(chain.axial, d * std::sqrt(kn / m), 1e-13 * chain.axial);
  EXPECT_NEAR(chain.shear, d * std::sqrt(kt / m), 1e-13 * chain.shear);
  EXPECT_NEAR(chain.flexural, d * std::sqrt(kb / m), 1e-13 * chain.flexural);
  EXPECT_NEAR(chain.rotational, d * std::sqrt(kt / J), 1e-13 * chain.rotational);
  auto fe = beamList(5e-4, 1e10, 1e10, 1e10, 1.0);
  fe.sublist("Mesh").set("Number of Elements", 4);
  const auto homogenized =
      coupling::LongWaveSpeeds::ofContinuum(ContinuumCalibration::calibrate("Homogenized", de, fe));
  EXPECT_LT(homogenized.largestRelativeDifference(chain), 1e-12);
  std::string which;
  const double none = coupling::LongWaveSpeeds::ofContinuum(fe).largestRelativeDifference(chain, &which);
  EXPECT_GT(none, 0.01);
  EXPECT_FALSE(which.empty());
}
