// The coupled model against a full-DE reference (issue 4): the same scene solved with particles
// everywhere. For the seed's example (11 particles, 4 elements of 2d) and a long chain (101
// particles of DE window, continuum to 1000 d in elements of 5d), axial compression and
// transverse shear, every strategy x calibration x section is solved with the project's solvers
// and compared with the reference in the DE window (the particles of the coupled model, ghosts
// included) and at the continuum's end node. The table is printed; with GB_REFERENCE_OUT set the
// profiles are written as CSV there (tools/plot_reference.gp draws docs/images/reference_*.png).
// docs/verification.md, "Coupled model against a full-DE reference", reports and reads the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Tpetra_Core.hpp>

#include "CoupledScenes.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/ContinuumCalibration.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/micropolar/BeamCrossSection.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"
#include "grainbridge/micropolar/MicropolarMaterial.hpp"

using namespace grainbridge;
using namespace grainbridge::test;
using coupling::ContinuumCalibration;
using coupling::CoupledModelEvaluator;

namespace {

// ---- The scenes. --------------------------------------------------------------------------------

/// Glued quartz grains of the seed (E = 2.9e10 Pa, nu = 0.25 in CoupledScenes), Hertz-Mindlin.
constexpr double kRadius = 5.0e-4, kOverlap = 5.0e-7;
/// kappa/mu = 1/2 (Homogenized needs >= 1/3 for nu = 0.25, docs/theory/calibration.md §4).
constexpr double kKappa = 5.8e9;

/// A chain geometry, in particle spacings d.
struct Layout {
  std::string name;      ///< "seed" or "long"
  int window;            ///< particles of the coupled model (0 .. window-1)
  int elementSpacings;   ///< element length / d
  int meshStart;         ///< a / d: Bridging Scale and Arlequin mesh start (= Arlequin overlap start)
  int ghostStart;        ///< b / d (Bridging Scale); c = (window - 1) d
  int meshEnd;           ///< mesh end / d, Bridging Scale and Arlequin
  int interfaceMeshEnd;  ///< mesh end / d, Interface (its mesh starts at the last particle)
};

const Layout kSeed{"seed", 11, 2, 4, 6, 12, 18};       // the brief's (and Fig. 4's) layout
const Layout kLong{"long", 101, 5, 40, 60, 1000, 1000};  // a, b, c = 10 x the seed's

struct StrategyDef {
  std::string strategy, enforcement, label, slug;
};
const std::vector<StrategyDef> kStrategies = {
    {"Bridging Scale", "Lagrange Multipliers", "Bridging Scale", "bs"},
    {"Arlequin", "Lagrange Multipliers", "Arlequin-Lagrange", "arl"},
    {"Arlequin", "Penalty", "Arlequin-Penalty", "pen"},
    {"Interface", "Lagrange Multipliers", "Interface", "if"}};

struct CalibrationDef {
  std::string name, slug;
};
const std::vector<CalibrationDef> kCalibrations = {
    {"None", "none"}, {"Volume Fraction", "vf"}, {"Homogenized", "hom"}};

/// Two sections of the continuum: the glued contact disc (the widest section Homogenized admits,
/// as in input/coupled_axial_bridging_scale.xml) and a grain-sized 1 mm x 1 mm square (the
/// section the seed's continuum has, which Homogenized refuses).
struct SectionDef {
  std::string name, slug;
  double radius;  ///< circular radius; 0: the 1 mm x 1 mm square of CoupledScenes
};
const std::vector<SectionDef> kSections = {{"contact disc r=11um", "disc", 1.1e-5},
                                           {"grain square 1mm", "square", 0.0}};

enum Component { kU = 0, kV = 1, kTheta = 2 };

struct CaseDef {
  std::string name;  ///< e.g. "seed axial"
  std::string slug;  ///< e.g. "seed_axial"
  Layout layout;
  bool transverse;
};

/// The bond stiffnesses of the glued chain linearised at delta0 (the Hessian of the bond law).
ContinuumCalibration::ChainStiffness chainStiffness() {
  CoupledSceneSpec s;
  s.law = "Hertz-Mindlin";
  s.overlap = kOverlap;
  s.radius = kRadius;
  auto scene = coupledScene(s);
  Teuchos::ParameterList de = scene->sublist("Discrete Elements");
  validateAndSetDefaults(de, *dem::ParticleChain::getValidParameters());
  const dem::ParticleChain chain(de);
  return ContinuumCalibration::chainStiffness(chain);
}

double spacing() { return 2.0 * kRadius - kOverlap; }

/// Load of a case (N, applied at the end: the reference's last particle, the coupled model's
/// last node). Axial: -1e-5 N, so that the bond compression dn/delta0 = |F| / (k_n delta0) =
/// 5.8e-5 and the Hertz law's departure from its linearisation (|dn| / (4 delta0) in the
/// compliance) is 1.4e-5: the one difference a linear continuum cannot remove, small enough to
/// leave the coupling errors visible above it (1e-3 N would make it 1.4e-3). Transverse: the
/// force that makes the largest bond rotation of the reference 1e-5 rad (F L / k_b, L the
/// Bridging Scale mesh end; the seed's longer Interface reference turns 1.5e-5 rad):
/// small-strain kinematics make the transverse response linear except through k_b(delta)
/// (measured 8e-9 against the linear closed form).
double loadOf(const CaseDef& c) {
  if (!c.transverse) return -1.0e-5;
  const auto k = chainStiffness();
  const double d = spacing(), kb = k.EI / d;
  return 1.0e-5 * kb / (c.layout.meshEnd * d);
}

// ---- Profiles and solves. ---------------------------------------------------------------------

/// (x, u, v, theta) of a set of points.
struct Profile {
  std::vector<double> x;
  std::vector<double> f[3];
  size_t size() const { return x.size(); }
};

Profile profileOf(const MechanicsModelEvaluator& module, const Vector& allDofs) {
  const auto q = gatherAll(allDofs);
  Profile p;
  const long long n = static_cast<long long>(q.size()) / kDofsPerPoint;
  for (long long i = 0; i < n; ++i) {
    p.x.push_back(module.kernel().pointPosition(i));
    for (int k = 0; k < 3; ++k) p.f[k].push_back(q[static_cast<size_t>(i * kDofsPerPoint + k)]);
  }
  return p;
}

/// Every solve is direct (Amesos2 KLU2 through Stratimikos, allowed on one rank, which is how
/// this test runs): the multipliers make W a saddle-point matrix whose zero diagonal block
/// incomplete LU cannot pivot on (input/coupled_axial_arlequin.xml does the same), and the long
/// cantilever is so ill-conditioned in bending (k_t L^3 / (3 EI) = 1e7 m/N per N/m) that the
/// default Belos + RILUK left the reference 5.8e-5 off the chain's closed form (KLU2: 8e-9).
/// \p relTol: Newton's relative residual tolerance (tolerance()). 1e-12 axially. Transversely
/// the residual has a round-off floor eps k |v| / P: the slip dt ~ P / k_t is a tiny difference
/// of displacements v, so the shear forces carry eps k_t |v| of noise. On the seed that is
/// 1e-9 .. 3e-7 of the load; on the long cantilever (dt ~ 4e-16 m against v ~ 3e-3 m) it is
/// 3e-3 (chain, homogenized continuum) .. 9e-2 (the square's stiff shear). The first iterate
/// leaves the second-order axial force of k_b(delta), 1/2 dk_b/ddelta dw^2, of the order of the
/// load (it moves the particles by ~1e-15 m only); the second reaches the floor. So 1e-4 on the
/// seed and 0.1 on the long chain, both 2 iterations (the achieved ratio is printed per row).
Teuchos::ParameterList piroList(double relTol) {
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "NOX");
  piro.sublist("Stratimikos").set("Linear Solver Type", "Amesos2");
  // Constant loads: one step reaches them (the problems are nearly linear, Newton converges in
  // 2-3 iterations).
  piro.sublist("Load Stepping").set("Number of Steps", 1);
  piro.sublist("Newton").set("Relative Tolerance", relTol);
  return piro;
}

double tolerance(const CaseDef& c) { return c.transverse ? (c.layout.meshEnd > 100 ? 1e-1 : 1e-4) : 1e-12; }

std::string loadXml(const CaseDef& c, const std::string& key) {
  return condition("Load", "Force", key, -1, c.transverse ? "y" : "x", loadOf(c));
}

/// The full-DE reference: particles 0 .. meshEnd (same spacing, radius and bond law), clamped at
/// particle 0 and loaded at the last particle as the coupled scene loads its last node.
Profile solveReference(const CaseDef& c, int meshEnd) {
  CoupledSceneSpec s;
  s.law = "Hertz-Mindlin";
  s.overlap = kOverlap;
  s.radius = kRadius;
  s.particles = meshEnd + 1;
  s.deConditions = clamp("Particles", 0) + loadXml(c, "Particles");
  auto scene = coupledScene(s);
  auto model = Teuchos::rcp(new dem::ParticleChainModel(scene->sublist("Discrete Elements"), Tpetra::getDefaultComm()));
  const auto xs = solveFinalState(model, piroList(tolerance(c)));
  auto x = Thyra::createMember(model->get_x_space());
  scatterAll(xs, *x);
  const auto fields = model->evaluateFields(*x, nullptr, nullptr, 1.0);
  return profileOf(*model, *fields.q);
}

/// The linearised chain's own solution of a case, from statics (the cantilever is statically
/// determinate): every bond carries the end force P and, transversely, the moment
/// P (L - x_mid) at its contact point (the midpoint for equal radii). Bond by bond, with the
/// Hessian (k_n, k_t, k_b) of the glued Hertz-Mindlin law: dn = P / k_n axially; transversely
/// dw = P (L - x_mid) / k_b and dt = P / k_t, and dt = v_b - v_a - d/2 (w_a + w_b) gives v.
Profile closedForm(const CaseDef& c, int meshEnd) {
  const auto k = chainStiffness();
  const double d = spacing(), kn = k.EA / d, kt = k.GA / d, kb = k.EI / d, P = loadOf(c), L = meshEnd * d;
  Profile p;
  for (int k2 = 0; k2 < 3; ++k2) p.f[k2].assign(static_cast<size_t>(meshEnd + 1), 0.0);
  for (int i = 0; i <= meshEnd; ++i) p.x.push_back(i * d);
  for (int i = 0; i < meshEnd; ++i) {
    const size_t a = static_cast<size_t>(i), b = a + 1;
    if (!c.transverse) {
      p.f[kU][b] = p.f[kU][a] + P / kn;
      continue;
    }
    p.f[kTheta][b] = p.f[kTheta][a] + P * (L - (i + 0.5) * d) / kb;
    p.f[kV][b] = p.f[kV][a] + 0.5 * d * (p.f[kTheta][a] + p.f[kTheta][b]) + P / kt;
  }
  return p;
}

/// One row of the table.
struct Row {
  std::string caseName, strategy, calibration, section;
  bool refused = false;  ///< the calibration refused the scene (InputError)
  bool failed = false;   ///< Newton did not reach the tolerance (RunError)
  std::string reason;
  // relative errors per component: max and RMS over the window, the end node, and the largest
  // error over the particles with x <= a (the pure DE region plus the first overlap particle).
  double maxErr[3] = {0, 0, 0}, rmsErr[3] = {0, 0, 0}, endErr[3] = {0, 0, 0}, leftErr[3] = {0, 0, 0};
  Profile particles, nodes;
  long long newtonIterations = 0;
  double residualRatio = 0.0;  ///< final / initial Newton residual norm
};

/// Reference value of component k at position x (x on a particle of the reference).
double refAt(const Profile& ref, double x, int k, double d) {
  const long long i = std::llround(x / d);
  EXPECT_LT(std::abs(x - i * d), 1e-9 * d) << "point at " << x << " is not on a reference particle";
  return ref.f[k][static_cast<size_t>(i)];
}

/// Largest |component k| of the reference over the window.
double windowScale(const Profile& ref, int window, int k) {
  double m = 0.0;
  for (int i = 0; i < window; ++i) m = std::max(m, std::abs(ref.f[k][static_cast<size_t>(i)]));
  return m;
}

Row solveCoupled(const CaseDef& c, const StrategyDef& st, const CalibrationDef& cal, const SectionDef& sec,
                 const std::map<int, Profile>& refs) {
  const Layout& L = c.layout;
  const double d = spacing();
  const bool interface = st.strategy == "Interface";
  const int meshStart = interface ? L.window - 1 : L.meshStart;
  const int meshEnd = interface ? L.interfaceMeshEnd : L.meshEnd;
  CoupledSceneSpec s;
  s.strategy = st.strategy;
  s.enforcement = st.enforcement;
  s.law = "Hertz-Mindlin";
  s.overlap = kOverlap;
  s.radius = kRadius;
  s.calibration = cal.name;
  s.particles = L.window;
  s.elementSpacings = L.elementSpacings;
  s.elements = (meshEnd - meshStart) / L.elementSpacings;
  s.meshStartParticle = L.meshStart;
  s.ghostStartParticle = L.ghostStart;
  s.sectionRadius = sec.radius;
  s.kappa = kKappa;
  s.deConditions = clamp("Particles", 0);
  s.feConditions = loadXml(c, "Nodes");
  auto scene = coupledScene(s);
  Row row;
  row.caseName = c.name;
  row.strategy = st.label;
  row.calibration = cal.name;
  row.section = sec.name;
  Teuchos::RCP<CoupledModelEvaluator> model;
  try {
    model = Teuchos::rcp(new CoupledModelEvaluator(scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"),
                                                   scene->sublist("Coupling"), Tpetra::getDefaultComm()));
  } catch (const InputError& e) {
    row.refused = true;
    row.reason = e.what();
    return row;
  }
  solvers::SolverStatistics stats;
  std::vector<double> xs;
  try {
    xs = solveFinalState(model, piroList(tolerance(c)), &stats);
  } catch (const RunError& e) {  // reported as "no convergence" with the residual history
    row.failed = true;
    row.reason = e.what();
    return row;
  }
  row.newtonIterations = stats.newtonIterations;
  row.residualRatio = stats.lastResidualHistory.back() / stats.lastResidualHistory.front();
  auto x = Thyra::createMember(model->get_x_space());
  scatterAll(xs, *x);
  CoupledModelEvaluator::ModuleState q, n;
  model->moduleStates(*x, nullptr, nullptr, 1.0, 1.0, q, n);
  row.particles = profileOf(model->particleModule(), *q.q);
  row.nodes = profileOf(model->continuumModule(), *n.q);
  const Profile& ref = refs.at(meshEnd);
  const size_t np = row.particles.size();
  for (int k = 0; k < 3; ++k) {
    const double scale = windowScale(ref, L.window, k);
    if (scale == 0.0) continue;
    double sum = 0.0;
    for (size_t i = 0; i < np; ++i) {
      const double e = std::abs(row.particles.f[k][i] - refAt(ref, row.particles.x[i], k, d)) / scale;
      row.maxErr[k] = std::max(row.maxErr[k], e);
      sum += e * e;
      if (row.particles.x[i] <= meshStart * d * (1 + 1e-12) || interface) row.leftErr[k] = std::max(row.leftErr[k], e);
    }
    row.rmsErr[k] = std::sqrt(sum / static_cast<double>(np));
    const double xe = row.nodes.x.back(), re = refAt(ref, xe, k, d);
    row.endErr[k] = (row.nodes.f[k].back() - re) / std::abs(re);
  }
  return row;
}

const std::vector<CaseDef>& cases() {
  static const std::vector<CaseDef> all = {{"seed axial", "seed_axial", kSeed, false},
                                           {"seed transverse", "seed_transverse", kSeed, true},
                                           {"long axial", "long_axial", kLong, false},
                                           {"long transverse", "long_transverse", kLong, true}};
  return all;
}

/// Everything for one case: the references (by mesh end) and the rows.
struct CaseResult {
  CaseDef def;
  std::map<int, Profile> refs;
  std::vector<Row> rows;
  const Row& row(const std::string& strategy, const std::string& calibration, const std::string& section) const {
    for (const auto& r : rows)
      if (r.strategy == strategy && r.calibration == calibration && r.section == section) return r;
    throw std::logic_error("no row " + strategy + "|" + calibration + "|" + section);
  }
};

void writeCsv(const std::string& dir, const CaseResult& cr) {
  std::filesystem::create_directories(dir);
  const Layout& L = cr.def.layout;
  const double d = spacing();
  for (const auto& [end, ref] : cr.refs) {
    std::ofstream os(dir + "/" + cr.def.slug + "_reference_" + std::to_string(end) + ".csv");
    os.precision(12);
    os << "x,u,v,theta\n";
    for (size_t i = 0; i < ref.size(); ++i) os << ref.x[i] << ',' << ref.f[0][i] << ',' << ref.f[1][i] << ',' << ref.f[2][i] << '\n';
  }
  for (const auto& r : cr.rows) {
    if (r.refused || r.failed) continue;
    std::string st, cal, sec;
    for (const auto& s : kStrategies) if (s.label == r.strategy) st = s.slug;
    for (const auto& s : kCalibrations) if (s.name == r.calibration) cal = s.slug;
    for (const auto& s : kSections) if (s.name == r.section) sec = s.slug;
    const int meshEnd = st == "if" ? L.interfaceMeshEnd : L.meshEnd;
    const Profile& ref = cr.refs.at(meshEnd);
    double scale[3];
    for (int k = 0; k < 3; ++k) scale[k] = windowScale(ref, L.window, k);
    std::ofstream os(dir + "/" + cr.def.slug + "_" + st + "_" + cal + "_" + sec + ".csv");
    os.precision(12);
    // kind 0: particle (window), 1: node; e_*: (coupled - reference) / reference's window max.
    os << "kind,x,u,v,theta,e_u,e_v,e_theta\n";
    for (int kind = 0; kind < 2; ++kind) {
      const Profile& p = kind == 0 ? r.particles : r.nodes;
      for (size_t i = 0; i < p.size(); ++i) {
        os << kind << ',' << p.x[i];
        for (int k = 0; k < 3; ++k) os << ',' << p.f[k][i];
        for (int k = 0; k < 3; ++k)
          os << ',' << (scale[k] > 0 ? (p.f[k][i] - ref.f[k][static_cast<size_t>(std::llround(p.x[i] / d))]) / scale[k] : 0.0);
        os << '\n';
      }
    }
  }
}

void printTable(const CaseResult& cr) {
  const bool tr = cr.def.transverse;
  std::printf("\n[reference] %s (window %d particles, load %.4g N, reference %s)\n", cr.def.name.c_str(),
              cr.def.layout.window, loadOf(cr.def), cr.def.layout.meshEnd == cr.def.layout.interfaceMeshEnd
                  ? (std::to_string(cr.def.layout.meshEnd + 1) + " particles").c_str()
                  : (std::to_string(cr.def.layout.meshEnd + 1) + " / " + std::to_string(cr.def.layout.interfaceMeshEnd + 1) +
                     " (Interface) particles").c_str());
  if (tr)
    std::printf("[reference] %-18s %-16s %-20s %9s %9s %9s %9s %10s %10s %9s %s\n", "strategy", "calibration", "section",
                "max v", "rms v", "max th", "rms th", "end v", "end th", "x<=a", "Newton");
  else
    std::printf("[reference] %-18s %-16s %-20s %9s %9s %10s %9s %s\n", "strategy", "calibration", "section", "max u", "rms u",
                "end u", "x<=a", "Newton");
  for (const auto& r : cr.rows) {
    std::printf("[reference] %-18s %-16s %-20s ", r.strategy.c_str(), r.calibration.c_str(), r.section.c_str());
    if (r.refused || r.failed) {
      std::printf("%s (below)\n", r.refused ? "refused" : "no convergence");
      continue;
    }
    if (tr)
      std::printf("%9.2e %9.2e %9.2e %9.2e %+10.2e %+10.2e %9.1e %lld/%.0e\n", r.maxErr[kV], r.rmsErr[kV], r.maxErr[kTheta],
                  r.rmsErr[kTheta], r.endErr[kV], r.endErr[kTheta], std::max(r.leftErr[kV], r.leftErr[kTheta]),
                  r.newtonIterations, r.residualRatio);
    else
      std::printf("%9.2e %9.2e %+10.2e %9.1e %lld/%.0e\n", r.maxErr[kU], r.rmsErr[kU], r.endErr[kU], r.leftErr[kU],
                  r.newtonIterations, r.residualRatio);
  }
  std::vector<std::string> reasons;  // each refusal or failure once, in full
  for (const auto& r : cr.rows)
    if ((r.refused || r.failed) && std::find(reasons.begin(), reasons.end(), r.reason) == reasons.end()) {
      reasons.push_back(r.reason);
      std::printf("[reference]   %s, %s, %s: %s\n", r.strategy.c_str(), r.calibration.c_str(), r.section.c_str(), r.reason.c_str());
    }
}

const CaseResult& result(size_t i) {
  static std::vector<CaseResult> all;
  if (all.empty()) {
    const char* out = std::getenv("GB_REFERENCE_OUT");
    for (const auto& c : cases()) {
      CaseResult cr;
      cr.def = c;
      for (int end : {c.layout.meshEnd, c.layout.interfaceMeshEnd})
        if (!cr.refs.count(end)) cr.refs[end] = solveReference(c, end);
      for (const auto& st : kStrategies)
        for (const auto& sec : kSections)
          for (const auto& cal : kCalibrations) cr.rows.push_back(solveCoupled(c, st, cal, sec, cr.refs));
      printTable(cr);
      if (out && *out) writeCsv(out, cr);
      all.push_back(std::move(cr));
    }
  }
  return all.at(i);
}

// ---- Predictions from statics and the discretisations. -------------------------------------

/// Relative departure of the glued Hertz-Mindlin chain from its linearisation under the axial
/// end force P: P = k_n dn + 1/2 F_n''(delta0) dn^2 with F_n'' = k_n / (2 delta0), so
/// dn = dn_lin (1 - dn_lin / (4 delta0)), dn_lin = P / k_n.
double hertzDeparture(const CaseDef& c) {
  const double kn = chainStiffness().EA / spacing();
  return std::abs(loadOf(c)) / kn / (4.0 * kOverlap);
}

/// Largest lag of a linear interpolant of theta over an element of \p spacings particle spacings
/// behind theta itself at the particles inside it: theta'' = -P/EI is constant under an end load,
/// so the lag at x (from a node) is P x (h - x) / (2 EI); relative to the reference's largest theta
/// over the window.
double rotationLag(const CaseResult& cr, int spacings) {
  const double d = spacing(), EI = chainStiffness().EI, P = std::abs(loadOf(cr.def));
  double lag = 0.0;
  for (int j = 1; j < spacings; ++j) lag = std::max(lag, P * j * (spacings - j) * d * d / (2.0 * EI));
  return lag / windowScale(cr.refs.at(cr.def.layout.meshEnd), cr.def.layout.window, kTheta);
}

const std::vector<std::string>& strategyLabels() {
  static const std::vector<std::string> all = {"Bridging Scale", "Arlequin-Lagrange", "Arlequin-Penalty", "Interface"};
  return all;
}
const std::string kDisc = "contact disc r=11um", kSquare = "grain square 1mm";

/// The components a case loads at first order (the others are zero or second order).
std::vector<int> primary(const CaseDef& c) { return c.transverse ? std::vector<int>{kV, kTheta} : std::vector<int>{kU}; }

// ---- Tests. -----------------------------------------------------------------------------------

/// EA, GA, EI of the continuum of a calibration and section over the chain's (to read the table).
void printStiffnessRatios() {
  const auto k = chainStiffness();
  std::printf("[reference] chain: EA = %.4g N, GA = %.4g N, EI = %.4g N m^2; continuum / chain:\n", k.EA, k.GA, k.EI);
  for (const auto& sec : kSections)
    for (const auto& cal : kCalibrations) {
      CoupledSceneSpec s;
      s.law = "Hertz-Mindlin";
      s.overlap = kOverlap;
      s.radius = kRadius;
      s.sectionRadius = sec.radius;
      s.kappa = kKappa;
      auto scene = coupledScene(s);
      try {
        Teuchos::ParameterList fe =
            ContinuumCalibration::calibrate(cal.name, scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"));
        validateAndSetDefaults(fe, *micropolar::MicropolarBeamModel::getValidParameters());
        const micropolar::MicropolarMaterial m(fe.sublist("Material"));
        const micropolar::BeamCrossSection x(fe.sublist("Cross Section"));
        const double EA = m.axialModulus() * x.area(), GA = m.shearModulus12() * x.area(),
                     EI = m.axialModulus() * x.secondMoment() + m.gamma() * x.area();
        std::printf("[reference]   %-16s %-20s EA %9.3g  GA %9.3g  EI %9.3g\n", cal.name.c_str(), sec.name.c_str(), EA / k.EA,
                    GA / k.GA, EI / k.EI);
      } catch (const InputError&) {
        std::printf("[reference]   %-16s %-20s refused\n", cal.name.c_str(), sec.name.c_str());
      }
    }
}

TEST(FullDEReference, Table) {
  printStiffnessRatios();
  for (size_t i = 0; i < cases().size(); ++i) {
    const auto& cr = result(i);
    int solved = 0;
    for (const auto& r : cr.rows) solved += !r.refused && !r.failed;
    // The calibration refuses exactly Volume Fraction on the contact disc (phi = 1378 > 1) and
    // Homogenized on the square (gamma < 0): 4 of 6 calibrated scenes per strategy remain.
    for (const auto& r : cr.rows) {
      const bool expectRefused = (r.calibration == "Volume Fraction" && r.section == kDisc) ||
                                 (r.calibration == "Homogenized" && r.section == kSquare);
      EXPECT_EQ(r.refused, expectRefused) << cr.def.name << " " << r.strategy << " " << r.calibration << " " << r.section;
    }
    EXPECT_GE(solved, 12) << cr.def.name;
  }
}

TEST(FullDEReference, ReferenceIsTheChainsClosedForm) {
  // The reference is the full-DE solve; it must be the linearised chain's statics (closedForm)
  // up to the Hertz law's nonlinearity: axially dn_lin / (4 delta0) (second order, predicted),
  // transversely ~1e-8 (measured 8e-9 .. 1.9e-8: the k_b(delta) coupling and round-off).
  for (size_t i = 0; i < cases().size(); ++i) {
    const auto& cr = result(i);
    for (const auto& [end, ref] : cr.refs) {
      const Profile cf = closedForm(cr.def, end);
      for (int k : primary(cr.def)) {
        double e = 0.0, scale = 0.0;
        for (size_t j = 0; j < ref.size(); ++j) {
          e = std::max(e, std::abs(ref.f[k][j] - cf.f[k][j]));
          scale = std::max(scale, std::abs(cf.f[k][j]));
        }
        e /= scale;
        std::printf("[reference] %s, %d particles, %s: max|ref - closed form| / max|closed form| = %.3e%s\n",
                    cr.def.name.c_str(), end + 1, k == kU ? "u" : k == kV ? "v" : "theta", e,
                    cr.def.transverse ? "" : (" (predicted dn/(4 delta0) = " + std::to_string(hertzDeparture(cr.def) * 1e5) + "e-5)").c_str());
        if (cr.def.transverse) {
          EXPECT_LT(e, 1e-7) << cr.def.name;
        } else {
          EXPECT_NEAR(e / hertzDeparture(cr.def), 1.0, 0.05) << cr.def.name;
        }
      }
    }
  }
}

TEST(FullDEReference, StaticsLeaveThePureParticleRegionExact) {
  // The cantilever is statically determinate: every bond left of the coupling carries the end
  // force (and moment) whatever the continuum, so the particles at x <= a (every window particle
  // for Interface) must match the reference to the solver's floor. Axially that is round-off
  // (measured <= 3.3e-15); seed transverse the residual floor (<= 8.5e-9); on the long cantilever
  // the floor is set by the conditioning of the bending problem and the stiffness of the
  // continuum's shear (Homogenized <= 7.2e-6; None/Volume Fraction on the square up to 8e-3,
  // reported only).
  for (size_t i = 0; i < cases().size(); ++i) {
    const auto& cr = result(i);
    const bool longTransverse = cr.def.transverse && cr.def.layout.meshEnd > 100;
    for (const auto& r : cr.rows) {
      if (r.refused || r.failed) continue;
      double e = 0.0;
      for (int k : primary(cr.def)) e = std::max(e, r.leftErr[k]);
      const std::string what = cr.def.name + " " + r.strategy + " " + r.calibration;
      if (!cr.def.transverse) {
        EXPECT_LT(e, 1e-12) << what;
      } else if (!longTransverse) {
        EXPECT_LT(e, 1e-7) << what;
      } else if (r.calibration == "Homogenized") {
        EXPECT_LT(e, 5e-5) << what;
      }
    }
  }
}

TEST(FullDEReference, HomogenizedBridgingScaleAndInterfaceMatchTheChainAxially) {
  // Uniform stretch is exact for both with the homogenized continuum (coupling_patch_test), so
  // what remains is the linear continuum's lack of the Hertz stiffening: at most dn/(4 delta0)
  // in the window, and at the end node (L_FE / L) of it for Interface (its continuum covers L_FE
  // of the length L and is linear).
  for (size_t i : {0u, 2u}) {
    const auto& cr = result(i);
    const double eps = hertzDeparture(cr.def);
    const Row& bs = cr.row("Bridging Scale", "Homogenized", kDisc);
    EXPECT_LT(bs.maxErr[kU], eps) << cr.def.name;
    EXPECT_LT(std::abs(bs.endErr[kU]), eps) << cr.def.name;
    const Row& in = cr.row("Interface", "Homogenized", kDisc);
    const Layout& L = cr.def.layout;
    const double predicted = -eps * (L.interfaceMeshEnd - (L.window - 1)) / L.interfaceMeshEnd;
    std::printf("[reference] %s: Interface/Homogenized end u error %.4e, predicted -(L_FE/L) dn/(4 delta0) = %.4e\n",
                cr.def.name.c_str(), in.endErr[kU], predicted);
    EXPECT_NEAR(in.endErr[kU] / predicted, 1.0, 0.05) << cr.def.name;
  }
}

TEST(FullDEReference, InterfaceEndDeflectionIsTheReducedIntegrationDeficit) {
  // Seed transverse, Homogenized: the window is exact (statics) and so is the end rotation (the
  // one-point element integrates the linear moment exactly). The end deflection lacks the
  // complementary energy of the moment's variation inside each element: P h^3 / (12 EI) per
  // element of length h (the chain is that element with h = d, calibration.md §5). Interface
  // replaces 8 bonds by 4 elements of 2d: (4 (2d)^3 - 8 d^3) P / (12 EI) = 2 P d^3 / EI.
  const auto& cr = result(1);
  const Layout& L = cr.def.layout;
  const double d = spacing(), EI = chainStiffness().EI, P = loadOf(cr.def);
  const int nFE = L.interfaceMeshEnd - (L.window - 1), nEl = nFE / L.elementSpacings;
  const double h = L.elementSpacings * d;
  const double vEnd = cr.refs.at(L.interfaceMeshEnd).f[kV].back();
  const double predicted = -(nEl * h * h * h - nFE * d * d * d) * P / (12.0 * EI) / std::abs(vEnd);
  const Row& in = cr.row("Interface", "Homogenized", kDisc);
  std::printf("[reference] seed transverse: Interface/Homogenized end v error %.4e, predicted %.4e; end theta %.1e\n",
              in.endErr[kV], predicted, in.endErr[kTheta]);
  EXPECT_NEAR(in.endErr[kV] / predicted, 1.0, 0.02);
  EXPECT_LT(std::abs(in.endErr[kTheta]), 1e-7);
}

TEST(FullDEReference, BridgingScaleTransverseErrorIsTheInterpolatedRotation) {
  // Homogenized Bridging Scale, transverse: the continuum's nodal rotations are exact (statics),
  // but theta is quadratic under an end load and the particles inside the overlap's elements
  // (ghosts interpolated from the nodes, and the projection particles tied to them) take the
  // linear interpolant's rotation, which lags by P x (h - x) / (2 EI) (rotationLag). The bonds
  // then carry that lag into v: dt = v_b - v_a - d/2 (w_a + w_b) ~ 0 gives v_b - v_a = d/2
  // (w_a + w_b), so on the seed (h = 2d, one inner particle per bond over [a, c]) v falls behind
  // by (c - a)/2 times the lag at the end of the window. Both are asserted to 5 % on the seed;
  // on the long chain (h = 5d) theta within [0.8, 1.5] of its lag (measured 1.13: the lag of
  // v adds to the floor), v only reported.
  {
    const auto& cr = result(1);
    const Row& bs = cr.row("Bridging Scale", "Homogenized", kDisc);
    const Layout& L = cr.def.layout;
    const double d = spacing(), lag = rotationLag(cr, L.elementSpacings);
    const double EI = chainStiffness().EI, P = std::abs(loadOf(cr.def));
    const double vLag = ((L.window - 1 - L.meshStart) * d / 2.0) * (P * d * d / (2.0 * EI)) /
                        windowScale(cr.refs.at(L.meshEnd), L.window, kV);
    std::printf("[reference] seed transverse, Bridging Scale/Homogenized: max theta error %.4e (lag %.4e), max v error %.4e "
                "(predicted %.4e)\n", bs.maxErr[kTheta], lag, bs.maxErr[kV], vLag);
    EXPECT_NEAR(bs.maxErr[kTheta] / lag, 1.0, 0.05);
    EXPECT_NEAR(bs.maxErr[kV] / vLag, 1.0, 0.05);
    EXPECT_LT(std::abs(bs.endErr[kTheta]), 1e-7);  // the end rotation is exact, as for Interface
  }
  {
    const auto& cr = result(3);
    const Row& bs = cr.row("Bridging Scale", "Homogenized", kDisc);
    const double lag = rotationLag(cr, cr.def.layout.elementSpacings);
    std::printf("[reference] long transverse, Bridging Scale/Homogenized: max theta error %.4e (lag %.4e)\n",
                bs.maxErr[kTheta], lag);
    EXPECT_GT(bs.maxErr[kTheta] / lag, 0.8);
    EXPECT_LT(bs.maxErr[kTheta] / lag, 1.5);
  }
}

TEST(FullDEReference, InterfaceWindowIsExactWhereBridgingScaleLags) {
  // The brief's expectation was a larger transverse error for the sharp interface. Statics say
  // the opposite for this cantilever: the interface changes nothing left of it, while the
  // overlap methods put the interpolation lag into the window. Asserted on the seed (Interface
  // at the residual floor, 1.7e-10, against 3.5e-3); on the long chain both are near the floor
  // (7e-6 against 2e-5) and only reported.
  const auto& cr = result(1);
  const Row& in = cr.row("Interface", "Homogenized", kDisc);
  const Row& bs = cr.row("Bridging Scale", "Homogenized", kDisc);
  for (int k : {kV, kTheta}) EXPECT_LT(in.maxErr[k], 1e-4 * bs.maxErr[k]);
}

TEST(FullDEReference, HomogenizedBeatsTheUncalibratedContinua) {
  // Every overlap strategy: the homogenized continuum's window error is at least 2x smaller than
  // that of None (both sections) and Volume Fraction (measured ratios >= 4.9, the smallest for
  // Bridging Scale's transverse v on the seed); every strategy including Interface (whose window
  // is exact anyway): its end error at least 5x smaller (measured >= 10.8, same row).
  for (size_t i = 0; i < cases().size(); ++i) {
    const auto& cr = result(i);
    for (const auto& st : strategyLabels()) {
      const Row& hom = cr.row(st, "Homogenized", kDisc);
      if (hom.failed) continue;  // Arlequin-Penalty on the long cantilever: no convergence (reported)
      for (const auto& [cal, sec] : std::vector<std::pair<std::string, std::string>>{
               {"None", kDisc}, {"None", kSquare}, {"Volume Fraction", kSquare}}) {
        const Row& other = cr.row(st, cal, sec);
        if (other.failed) continue;
        for (int k : primary(cr.def)) {
          if (st != "Interface") {
            EXPECT_LT(2.0 * hom.maxErr[k], other.maxErr[k]) << cr.def.name << " " << st << " " << cal << " " << sec << " " << k;
          }
          EXPECT_LT(5.0 * std::abs(hom.endErr[k]), std::abs(other.endErr[k]))
              << cr.def.name << " " << st << " " << cal << " " << sec << " " << k;
        }
      }
    }
  }
}

}  // namespace
