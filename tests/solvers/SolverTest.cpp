// Solvers on the DE chain: static solutions against the closed-form discrete solution, Newton's
// quadratic convergence, energy conservation of the explicit and implicit integrators, the
// critical time step against the analytic spectrum of a spring-mass chain.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include <Piro_InvertMassMatrixDecorator.hpp>
#include <Thyra_DefaultModelEvaluatorWithSolveFactory.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "../dem/ChainFixtures.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"
#include "grainbridge/solvers/SolverFactory.hpp"

using namespace grainbridge;

namespace {


Teuchos::RCP<dem::ParticleChainModel> makeModel(Teuchos::ParameterList de) {
  return Teuchos::rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

/// Runs the solver named in \p piro on \p model and returns the final free state.
std::vector<double> solve(const Teuchos::RCP<dem::ParticleChainModel>& model,
                          const Teuchos::ParameterList& piro, solvers::SolverStatistics* stats = nullptr,
                          const Teuchos::RCP<Piro::ObserverBase<double>>& observer = Teuchos::null) {
  return test::solveFinalState(model, piro, stats, observer);
}

Teuchos::ParameterList staticPiro(int steps, double relTol = 1e-12) {
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "NOX");
  piro.sublist("Load Stepping").set("Number of Steps", steps);
  piro.sublist("Newton").set("Relative Tolerance", relTol);
  return piro;
}

/// Records H_n = T + U - dt^2/8 a^T M a, the energy that central differences conserve exactly
/// for a linear system (it follows from multiplying the scheme by (x_{n+1} - x_{n-1}) / 2).
class ShadowEnergyRecorder : public Piro::ObserverBase<double> {
 public:
  ShadowEnergyRecorder(Teuchos::RCP<const MechanicsModelEvaluator> m,
                       Teuchos::RCP<const Thyra::VectorBase<double>> massDiag, double dt)
      : model_(std::move(m)), mass_(std::move(massDiag)), dt_(dt) {}
  using Piro::ObserverBase<double>::observeSolution;
  void observeSolution(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
                       const Thyra::VectorBase<double>& a, double t) override {
    const auto f = model_->evaluateFields(x, &v, &a, t);
    auto Ma = a.clone_v();
    Thyra::assign(Ma.ptr(), 0.0);
    Thyra::ele_wise_prod(1.0, *mass_, a, Ma.ptr());
    const double mech = f.energies.kinetic + f.energies.potential;
    shadow.push_back(mech - dt_ * dt_ / 8.0 * Thyra::dot(a, *Ma));
    mechanical.push_back(mech);
  }
  std::vector<double> shadow, mechanical;

 private:
  Teuchos::RCP<const MechanicsModelEvaluator> model_;
  Teuchos::RCP<const Thyra::VectorBase<double>> mass_;
  double dt_;
};

double maxDeviation(const std::vector<double>& v) {
  double d = 0.0;
  for (double e : v) d = std::max(d, std::abs(e - v.front()));
  return d / std::abs(v.front());
}

/// Massmatrix diagonal and critical step of a model at rest.
double criticalStep(const dem::ParticleChainModel& model, Teuchos::RCP<const Thyra::VectorBase<double>>* diag = nullptr) {
  auto in = model.getNominalValues();
  solvers::MassMatrixInverse Minv(model, in, Teuchos::null);
  if (diag) *diag = Minv.diagonal();
  return solvers::criticalTimeStep(model, in, *Minv.diagonal());
}

/// Sets a smooth initial velocity (first bending and axial shapes) on every free dof.
void setInitialVelocity(dem::ParticleChainModel& model, double amplitude) {
  auto v = Thyra::createMember(model.get_x_space());
  const int n = v->space()->dim();
  std::vector<double> vs(n);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i / 3 + 1) / (n / 3);
    vs[i] = amplitude * (i % 3 == 2 ? 1000.0 * s : std::sin(0.5 * kPi * s) * (i % 3 == 0 ? 1.0 : 0.7));
  }
  test::scatterAll(vs, *v);
  model.setNominalState(Teuchos::null, v);
}

}  // namespace

TEST(LoadSteppingSolver, LinearCantileverMatchesTheClosedFormDiscreteSolution) {
  const int N = 6;
  const double R = 5e-4, kn = 1e6, kt = 4e5, kb = 0.05, Fx = 0.01, Fy = 1e-4, M = 1e-6;
  auto de = test::chainList(N, "Linear", R);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  test::load(de, "axial", {N - 1}, "x", Fx);
  test::load(de, "shear", {N - 1}, "y", Fy);
  test::load(de, "moment", {N - 1}, "rotation", M);
  auto model = makeModel(de);
  const auto x = solve(model, staticPiro(1));

  // Closed form: every bond carries N = Fx and V = Fy; the bending moment grows by Fy d per bond
  // towards the clamp: k_b dw_j = M + Fy l_b + Fy d (N - 2 - j); touching spheres: l_a = l_b = R.
  const double d = 2 * R, la = R, lb = R;
  std::vector<double> qx(N, 0.0), qy(N, 0.0), w(N, 0.0);
  for (int j = 0; j + 1 < N; ++j) {
    const double dw = (M + Fy * lb + Fy * d * (N - 2 - j)) / kb;
    qx[j + 1] = qx[j] + Fx / kn;
    w[j + 1] = w[j] + dw;
    qy[j + 1] = qy[j] + Fy / kt + la * w[j] + lb * w[j + 1];
  }
  double scale[3] = {0, 0, 0};
  for (int i = 1; i < N; ++i) {
    scale[0] = std::max(scale[0], std::abs(qx[i]));
    scale[1] = std::max(scale[1], std::abs(qy[i]));
    scale[2] = std::max(scale[2], std::abs(w[i]));
  }
  // Newton on a linear problem with a preconditioned GMRES (tolerance 1e-14) linear solve:
  // round-off ~ cond * eps ~ 1e-12 for this 15x15 system.
  double worst = 0.0;
  for (int i = 1; i < N; ++i)
    worst = std::max({worst, std::abs(x[3 * (i - 1)] - qx[i]) / scale[0],
                      std::abs(x[3 * (i - 1) + 1] - qy[i]) / scale[1],
                      std::abs(x[3 * (i - 1) + 2] - w[i]) / scale[2]});
  std::cout << "[verification] linear cantilever: max relative error vs closed form " << worst << "\n";
  for (int i = 1; i < N; ++i) {
    EXPECT_NEAR(x[3 * (i - 1) + 0], qx[i], 1e-10 * scale[0]) << "particle " << i;
    EXPECT_NEAR(x[3 * (i - 1) + 1], qy[i], 1e-10 * scale[1]) << "particle " << i;
    EXPECT_NEAR(x[3 * (i - 1) + 2], w[i], 1e-10 * scale[2]) << "particle " << i;
  }
}

TEST(LoadSteppingSolver, NewtonConvergesQuadraticallyOnHertzMindlinBonds) {
  auto de = test::chainList(11, "Hertz-Mindlin", 5e-4);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  test::load(de, "push", {-1}, "x", -0.5);  // 4x the preload: strongly nonlinear
  // A transverse load couples the normal, shear and bending parts of the law. Its size sets how
  // late the asymptotic regime starts: with 2e-6 N it is reached above round-off in one load
  // step (with 1e-5 N one more iterate would be needed: r_k+1 / r_k^2 stays ~5 there too, but
  // the three-point order estimate on the last iterates above the floor reads 1.5).
  test::load(de, "shear", {-1}, "y", 2e-6);
  auto model = makeModel(de);
  solvers::SolverStatistics st;
  solve(model, staticPiro(1, 1e-13), &st);
  const auto& r = st.lastResidualHistory;
  ASSERT_GE(r.size(), 4u);
  // Order estimates p_k = log(r_k+1 / r_k) / log(r_k / r_k-1) on iterates above the round-off
  // floor (1e-12 of the initial residual): Newton with the exact Jacobian has p -> 2.
  int checked = 0;
  double lastOrder = 0.0;
  for (size_t k = 1; k + 1 < r.size(); ++k) {
    if (r[k + 1] < 1e-12 * r[0]) break;
    lastOrder = std::log(r[k + 1] / r[k]) / std::log(r[k] / r[k - 1]);
    ++checked;
  }
  ASSERT_GE(checked, 1) << "too few iterations above round-off to measure the order";
  std::cout << "[verification] Hertz Newton: " << st.newtonIterations << " iterations, residuals";
  for (double v : r) std::cout << " " << v;
  std::cout << ", last order " << lastOrder << "\n";
  EXPECT_GT(lastOrder, 1.8) << [&] { std::string s; for (double v : r) s += (std::ostringstream() << v).str() + " "; return s; }();
  EXPECT_LE(st.newtonIterations, 8);
}

constexpr double kAxialStiffness = 1e6;

/// N glued particles (R = 0.5 mm, quartz), particle 0 clamped, Linear bonds with k_n = 1e6 N/m
/// and negligible k_t, k_b: the free dofs behave as N - 1 masses on axial springs.
Teuchos::RCP<dem::ParticleChainModel> axialSpringChain(int N) {
  auto de = test::chainList(N, "Linear", 5e-4);
  de.sublist("Bond").set("Normal Stiffness", kAxialStiffness);
  de.sublist("Bond").set("Tangential Stiffness", 1e-8 * kAxialStiffness);
  de.sublist("Bond").set("Bending Stiffness", 1e-16);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  return makeModel(de);
}

TEST(CriticalTimeStep, MatchesTheSpectrumOfAFixedFreeSpringChain) {
  // Axial springs dominate (k_t, k_b negligible): the free dofs behave as n masses m on springs
  // k, fixed at one end, with omega_j^2 = 4 k/m sin^2((2j - 1) pi / (2 (2n + 1))), j = 1..n.
  for (int N : {11, 201}) {  // 30 free dofs (dense LAPACK) and 600 (Anasazi Krylov-Schur)
    const double kn = kAxialStiffness;
    auto model = axialSpringChain(N);
    const double m = model->chain().mass(0), n = N - 1;
    const double s = std::sin((2 * n - 1) * kPi / (2 * (2 * n + 1)));
    const double omega2 = 4 * kn / m * s * s;
    auto in = model->getNominalValues();
    solvers::MassMatrixInverse Minv(*model, in, Teuchos::null);
    const double lambda = solvers::maxSquaredFrequency(*model, in, *Minv.diagonal());
    std::cout << "[verification] critical step, " << N << " particles: |lambda - analytic| / analytic = "
              << std::abs(lambda - omega2) / omega2 << "\n";
    EXPECT_NEAR(lambda, omega2, (N < 100 ? 1e-12 : 1e-8) * omega2) << N << " particles";
    EXPECT_NEAR(criticalStep(*model), 2.0 / std::sqrt(omega2), 1e-8 * 2.0 / std::sqrt(omega2));
  }
}

// The O(N) Gershgorin bound of omega_max^2 (issue 16): for the same fixed-free axial chain every
// interior row of D^-1/2 K D^-1/2 sums to (k + 2k + k)/m, so the bound is the infinite chain's
// 4 k/m (the transverse and rotation rows carry 1e-8 of it), above the exact top eigenvalue by
// 1 - sin^2(...) = O(1/N^2). Checked at 30 free dofs (where Automatic takes the exact LAPACK
// eigenvalue) and at 600 and 30000 (where Automatic takes the bound and Eigenvalue runs Anasazi).
TEST(CriticalTimeStep, GershgorinBoundOfASpringChainIsFourKOverM) {
  for (int N : {11, 201, 10001}) {
    const double kn = kAxialStiffness;
    auto model = axialSpringChain(N);
    const double m = model->chain().mass(0), n = N - 1;
    const double s = std::sin((2 * n - 1) * kPi / (2 * (2 * n + 1)));
    const double exact = 4 * kn / m * s * s;
    auto in = model->getNominalValues();
    solvers::MassMatrixInverse Minv(*model, in, Teuchos::null);
    const double bound = solvers::maxSquaredFrequencyBound(*model, in, Minv);
    std::cout << "[verification] Gershgorin bound, " << N << " particles: bound / (4 k/m) - 1 = "
              << bound / (4 * kn / m) - 1 << ", bound / exact - 1 = " << bound / exact - 1 << "\n";
    // The transverse rows add at most 2.5e-8 k/m (k_t R^2 / (2/5 m R^2)): far below 4 k/m.
    EXPECT_NEAR(bound, 4 * kn / m, 1e-7 * 4 * kn / m) << N;
    EXPECT_GE(bound, exact * (1 - 1e-14)) << N;

    using solvers::CriticalStepMethod;
    const auto automatic = solvers::estimateCriticalTimeStep(*model, in, Minv, CriticalStepMethod::Automatic);
    const auto bounded = solvers::estimateCriticalTimeStep(*model, in, Minv, CriticalStepMethod::Bound);
    EXPECT_EQ(bounded.method, "Gershgorin bound");
    EXPECT_FALSE(bounded.exact);
    EXPECT_NEAR(bounded.timeStep, 2.0 / std::sqrt(bound), 1e-15 * bounded.timeStep);
    if (N < 100) {
      EXPECT_EQ(automatic.method, "LAPACK eigenvalue");
      EXPECT_TRUE(automatic.exact);
      EXPECT_NEAR(automatic.timeStep, 2.0 / std::sqrt(exact), 1e-12 * automatic.timeStep);
    } else {
      EXPECT_EQ(automatic.method, "Gershgorin bound");
      EXPECT_EQ(automatic.timeStep, bounded.timeStep);
    }
    if (N == 201) {  // Anasazi converges here (its budget is what a 10001-chain's top cluster exceeds)
      const auto eig = solvers::estimateCriticalTimeStep(*model, in, Minv, CriticalStepMethod::Eigenvalue);
      EXPECT_EQ(eig.method, "Anasazi eigenvalue");
      EXPECT_NEAR(eig.timeStep, 2.0 / std::sqrt(exact), 1e-8 * eig.timeStep);
    }
  }
}

// The bound holds wherever the spectrum is not known in closed form: Hertz-Mindlin bonds between
// particles of radii varying by a factor 4 (every bond and mass different), against the exact
// eigenvalue, and the lower bound it gives for dt never exceeds the true limit.
TEST(CriticalTimeStep, GershgorinBoundIsAboveTheTopEigenvalueOfAHeterogeneousChain) {
  for (int N : {11, 61}) {  // 30 and 180 free dofs: the exact eigenvalue is LAPACK's
    auto de = test::chainList(N, "Hertz-Mindlin");
    Teuchos::Array<double> radii(N);
    for (int i = 0; i < N; ++i) radii[i] = 2.5e-4 * (1.0 + 3.0 * (0.5 + 0.5 * std::sin(1.7 * i)));
    de.set("Radii", radii);
    test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
    auto model = makeModel(de);
    auto in = model->getNominalValues();
    solvers::MassMatrixInverse Minv(*model, in, Teuchos::null);
    const double exact = solvers::maxSquaredFrequency(*model, in, *Minv.diagonal());
    const double bound = solvers::maxSquaredFrequencyBound(*model, in, Minv);
    std::cout << "[verification] Gershgorin bound, heterogeneous Hertz chain of " << N
              << " particles: bound / exact = " << bound / exact << "\n";
    EXPECT_GE(bound, exact * (1 - 1e-14)) << N;
  }
}

// Issue 16: a given Time Step is checked against the estimate unless Check Time Step is false,
// and then nothing is estimated at all; a step above the bound is refused naming the way out.
TEST(CentralDifferenceSolver, EstimatesTheCriticalStepOnlyWhenItIsNeeded) {
  // The axial chain of GershgorinBoundOfASpringChainIsFourKOverM: exact dt_crit = bound / s with
  // s = sin(399 pi / 802) = 1 - 6.9e-5.
  auto de = test::chainList(201, "Linear", 5e-4);
  de.sublist("Bond").set("Tangential Stiffness", 1e-2);
  de.sublist("Bond").set("Bending Stiffness", 1e-16);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  auto in = model->getNominalValues();
  solvers::MassMatrixInverse Minv(*model, in, Teuchos::null);
  const double bound = 2.0 / std::sqrt(solvers::maxSquaredFrequencyBound(*model, in, Minv));
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Central Difference");
  auto& cd = piro.sublist("Central Difference");
  cd.set("Final Time", 10 * 0.5 * bound);
  solvers::SolverStatistics st;
  solve(model, piro, &st);
  EXPECT_EQ(st.criticalStepMethod, "Gershgorin bound");
  EXPECT_NEAR(st.criticalTimeStep, bound, 1e-15 * bound);
  EXPECT_NEAR(st.timeStep, 0.5 * bound, 1e-12 * bound);

  // Above the bound: refused, naming the Eigenvalue estimate. (The window holds 4 such steps less
  // a hair, so the step is not shrunk below the bound to fit it.)
  cd.set("Time Step", 1.00003 * bound);
  cd.set("Final Time", 4 * 1.00003 * bound * (1 - 1e-9));
  try {
    solve(model, piro);
    FAIL() << "a step above the bound must be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Gershgorin bound"), std::string::npos) << what;
    EXPECT_NE(what.find("\"Critical Step Estimate\" to Eigenvalue"), std::string::npos) << what;
  }
  cd.set("Critical Step Estimate", "Eigenvalue");  // the exact limit is 1.000069 x the bound
  solve(model, piro, &st);
  EXPECT_EQ(st.criticalStepMethod, "Anasazi eigenvalue");
  EXPECT_GT(st.criticalTimeStep, 1.00003 * bound);

  cd.set("Critical Step Estimate", "Automatic");
  cd.set("Time Step", 0.5 * bound);
  cd.set("Final Time", 10 * 0.5 * bound);
  cd.set("Check Time Step", false);
  solve(model, piro, &st);
  EXPECT_EQ(st.criticalTimeStep, 0.0);
  EXPECT_EQ(st.criticalStepMethod.rfind("not computed", 0), 0u) << st.criticalStepMethod;
  EXPECT_EQ(st.steps, 10);
}

TEST(CentralDifferenceSolver, ConservesItsDiscreteEnergyOver10000Steps) {
  for (const std::string law : {"Linear", "Hertz-Mindlin"}) {
    auto de = test::chainList(11, law, 5e-4);
    test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
    auto model = makeModel(de);
    // Velocities of 1e-5 m/s: displacements ~1e-10 m, far below the glued overlap 5e-7 m.
    setInitialVelocity(*model, 1e-5);
    Teuchos::RCP<const Thyra::VectorBase<double>> mass;
    const double dt = 0.5 * criticalStep(*model, &mass);
    auto rec = Teuchos::rcp(new ShadowEnergyRecorder(model, mass, dt));
    Teuchos::ParameterList piro("Piro");
    piro.set("Solver Type", "Central Difference");
    piro.sublist("Central Difference").set("Time Step", dt);
    piro.sublist("Central Difference").set("Final Time", 10000 * dt);
    solvers::SolverStatistics st;
    solve(model, piro, &st, rec);
    EXPECT_EQ(st.steps, 10000);
    EXPECT_NEAR(st.timeStep, dt, 1e-12 * dt);
    ASSERT_EQ(rec->shadow.size(), 10001u);
    // Linear: H is an exact invariant of the scheme, only round-off remains (measured 3e-14).
    // Hertz-Mindlin: H is the invariant of the linearised scheme; at displacements ~1e-4 of the
    // overlap the nonlinear part of the energy is ~1e-4 of U and its O((omega dt)^2) error stays
    // bounded, measured 2.8e-7 over the 10^4 steps.
    std::cout << "[verification] central difference, " << law << ", 10^4 steps at dt_crit/2: max |H - H0|/H0 = "
              << maxDeviation(rec->shadow) << ", max |(T+U) - (T+U)_0| / (T+U)_0 = " << maxDeviation(rec->mechanical) << "\n";
    EXPECT_LT(maxDeviation(rec->shadow), 1e-6) << law;
    // The plain T + U oscillates at O((omega dt)^2): the invariant is what the test measures.
    EXPECT_GT(maxDeviation(rec->mechanical), 10 * maxDeviation(rec->shadow)) << law;
  }
}

// Stability at the edge: 10^5 steps at 0.99 of the computed critical step (Critical Step
// Fraction, the driver's way). For a linear system H = T + U - dt^2/8 a^T M a is an exact
// invariant of the scheme, and per mode H = (1 - (omega dt / 2)^2) x (T + U at the turning
// points), so T + U can never exceed H0 / (1 - 0.99^2) ~ 50 H0 in a stable run; an unstable step
// grows exponentially (|lambda| = 1.33 per step at 1.01, the next test).
TEST(CentralDifferenceSolver, StaysBoundedOver100000StepsAt099OfTheCriticalStep) {
  auto de = test::chainList(11, "Linear", 5e-4);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  setInitialVelocity(*model, 1e-5);
  Teuchos::RCP<const Thyra::VectorBase<double>> mass;
  const double dtCrit = criticalStep(*model, &mass);
  const double dt = 0.99 * dtCrit;
  auto rec = Teuchos::rcp(new ShadowEnergyRecorder(model, mass, dt));
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Central Difference");
  piro.sublist("Central Difference").set("Critical Step Fraction", 0.99);
  piro.sublist("Central Difference").set("Final Time", 1e5 * dt);
  solvers::SolverStatistics st;
  solve(model, piro, &st, rec);
  EXPECT_NEAR(static_cast<double>(st.steps), 1e5, 1.0);
  EXPECT_NEAR(st.timeStep, dt, 1e-9 * dt);
  double maxMech = 0.0;
  for (double m : rec->mechanical) maxMech = std::max(maxMech, m);
  const double H0 = rec->shadow.front();
  std::cout << "[verification] central difference, Linear, 10^5 steps at 0.99 dt_crit: max |H - H0|/H0 = "
            << maxDeviation(rec->shadow) << ", max (T+U) / H0 = " << maxMech / H0 << " (bound "
            << 1.0 / (1.0 - 0.99 * 0.99) << ")\n";
  EXPECT_LT(maxDeviation(rec->shadow), 1e-9);
  EXPECT_LT(maxMech / H0, 1.0 / (1.0 - 0.99 * 0.99));
}

TEST(CentralDifferenceSolver, RefusesAnUnstableStepAndDetectsBlowUpWhenAllowed) {
  auto de = test::chainList(11, "Linear", 5e-4);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  setInitialVelocity(*model, 1e-5);
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Central Difference");
  piro.sublist("Central Difference").set("Critical Step Fraction", 1.01);
  piro.sublist("Central Difference").set("Final Time", 1e5 * 1.01 * criticalStep(*model));
  try {
    solve(model, piro);
    FAIL() << "an unstable step must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("critical step"), std::string::npos) << e.what();
  }
  piro.sublist("Central Difference").set("Allow Unstable Time Step", true);
  try {
    solve(model, piro);
    FAIL() << "the blow-up must be detected";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

// A NaN in a state stops the run naming the module, the component and the point (issue 6), here
// a velocity (the model checks displacements itself; the solver checks the rates), on 1 rank and,
// through solvers_test_np2, with the bad dof owned by one rank of two.
TEST(CentralDifferenceSolver, NamesTheModuleAndPointOfANonFiniteVelocity) {
  auto de = test::chainList(11, "Linear", 5e-4);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  auto v = Thyra::createMember(model->get_x_space());
  std::vector<double> vs(static_cast<size_t>(v->space()->dim()), 1e-6);
  vs[3 * 7 + 1] = std::numeric_limits<double>::quiet_NaN();  // free dofs start at particle 1: y of particle 8
  test::scatterAll(vs, *v);
  model->setNominalState(Teuchos::null, v);
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Central Difference");
  piro.sublist("Central Difference").set("Final Time", 10 * 0.5 * criticalStep(*model));
  try {
    solve(model, piro);
    FAIL() << "a NaN velocity must stop the run";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("non-finite velocity at DE chain: dof y of particle 8"), std::string::npos) << what;
    EXPECT_NE(what.find("free dof 22"), std::string::npos) << what;
  }
}

TEST(NewmarkSolver, AverageAccelerationConservesEnergyOfALinearChain) {
  auto de = test::chainList(11, "Linear", 5e-4);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  setInitialVelocity(*model, 1e-5);
  const double dt = 5.0 * criticalStep(*model);  // implicit: stable beyond the explicit limit
  Teuchos::RCP<const Thyra::VectorBase<double>> mass;
  criticalStep(*model, &mass);
  auto rec = Teuchos::rcp(new ShadowEnergyRecorder(model, mass, 0.0));  // records T + U
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Newmark");
  piro.sublist("Newmark").set("Time Step", dt);
  piro.sublist("Newmark").set("Final Time", 400 * dt);
  piro.sublist("Newton").set("Relative Tolerance", 1e-13);
  solvers::SolverStatistics st;
  solve(model, piro, &st, rec);
  EXPECT_EQ(st.steps, 400);
  // The trapezoidal rule conserves T + U of a linear undamped system exactly; what remains is
  // the Newton tolerance (1e-13 of the step residual) accumulated over 400 steps.
  std::cout << "[verification] Newmark average acceleration, 400 steps at 5 dt_crit: max |E - E0|/E0 = "
            << maxDeviation(rec->mechanical) << ", max Newton iterations per step " << st.maxNewtonIterations << "\n";
  EXPECT_LT(maxDeviation(rec->mechanical), 1e-9);
  // Linear problem: Newton converges in one iteration per step (plus at most one check).
  EXPECT_LE(st.maxNewtonIterations, 2);
}

TEST(PiroVelocityVerlet, CastsItsMassDecoratorToAWrongTypeSoWeProvideOurOwn) {
  // Piro 13.2's VelocityVerletSolver wraps the model in InvertMassMatrixDecorator and then
  // rcp_dynamic_casts that wrapper to DefaultModelEvaluatorWithSolveFactory, dereferencing the
  // result. The cast cannot succeed; this test pins the fact behind docs/solvers.md.
  auto de = test::chainList(4, "Linear", 5e-4);
  auto model = makeModel(de);
  auto strat = Teuchos::rcp(new Teuchos::ParameterList("Stratimikos"));
  strat->set("Linear Solver Type", "Amesos2");
  Teuchos::RCP<Thyra::ModelEvaluator<double>> base = model;
  auto decorator = Teuchos::rcp(new Piro::InvertMassMatrixDecorator<double>(strat, base, true, false, true));
  auto cast = Teuchos::rcp_dynamic_cast<Thyra::DefaultModelEvaluatorWithSolveFactory<double>>(decorator);
  EXPECT_TRUE(cast.is_null());
}
