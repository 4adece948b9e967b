// The fused explicit step (issue 16, point 3) against the generic path, for every bond law: the
// registered Central Difference stepper (its fused kick-drift / kick passes over the Tpetra views,
// and the model's residual through the law-specific bond loop, ParticleChainKernel::internalForces)
// against a reference written here with Thyra vector operations whose residual is evaluated with
// W requested (the model's per-cell assembly, one virtual law call per bond: the path the Newton
// solvers use). Both step the same scene from the same state; after every step the states (x, x',
// x'') and the committed bond histories must agree to round-off, for unbreakable chains of each
// law, a heterogeneous chain (one law object per bond), a chain that breaks, a chain of frictional
// contacts that slide and a chain struck by a striker. And the kernel's three bond loops (the law's
// own, the generic BondLaw one, the per-cell one of CellKernel) give the same forces. Runs on 1 and
// 2 ranks (dem_fused_explicit_step_test_np2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/dem/BondSweep.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;

namespace {

using Vec = Teuchos::RCP<Thyra::VectorBase<double>>;
constexpr double R = 5.0e-4;

RCP<dem::ParticleChainModel> makeModel(Teuchos::ParameterList de) {
  return rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

/// A smooth field of amplitude \p amplitude on the free dofs (the same on any number of ranks).
void setVelocity(const dem::ParticleChainModel& model, double amplitude) {
  auto v = Thyra::createMember(model.get_x_space());
  std::vector<double> values(static_cast<size_t>(v->space()->dim()));
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = amplitude * (i % 3 == 2 ? 1.0 / R : 1.0) * std::sin(0.37 * static_cast<double>(i) + 0.2);
  test::scatterAll(values, *v);
  auto xDot = model.getNominalValues().get_x_dot();
  Thyra::V_StVpV(v.ptr(), 1.0, *xDot, *v);  // keeps a striker's initial velocity
  const_cast<dem::ParticleChainModel&>(model).setNominalState(Teuchos::null, v);
}

/// Central differences written with Thyra operations, the residual evaluated with W requested
/// (MechanicsModelEvaluator's per-cell assembly), the history committed after every step; at a
/// break the left limit of the force closes the step, as in CentralDifferenceStepper.
struct ReferenceStepper {
  RCP<dem::ParticleChainModel> model;
  Vec x, v, a, r, zero, minv;
  Thyra::ModelEvaluatorBase::InArgs<double> in;
  Thyra::ModelEvaluatorBase::OutArgs<double> out;
  double t = 0.0;

  explicit ReferenceStepper(const RCP<dem::ParticleChainModel>& m) : model(m) {
    const auto nominal = model->getNominalValues();
    x = nominal.get_x()->clone_v();
    v = nominal.get_x_dot()->clone_v();
    a = Thyra::createMember(model->get_x_space());
    r = Thyra::createMember(model->get_f_space());
    zero = Thyra::createMember(model->get_x_space());
    Thyra::assign(zero.ptr(), 0.0);
    const solvers::MassMatrixInverse mass(*model, nominal, Teuchos::null);
    minv = mass.inverseDiagonal()->clone_v();
    in = model->createInArgs();
    in.set_x(x);
    in.set_x_dot(v);
    in.set_x_dot_dot(zero);
    in.set_beta(1.0);
    out = model->createOutArgs();
    out.set_f(r);
    out.set_W_op(model->create_W_op());
    accelerate();
  }
  void accelerate() {
    in.set_t(t);
    model->evalModel(in, out);
    Thyra::assign(a.ptr(), 0.0);
    Thyra::ele_wise_prod(-1.0, *minv, *r, a.ptr());
  }
  void step(double dt) {
    Thyra::Vp_StV(v.ptr(), 0.5 * dt, *a);
    Thyra::Vp_StV(x.ptr(), dt, *v);
    t += dt;
    accelerate();
    Thyra::Vp_StV(v.ptr(), 0.5 * dt, *a);
    if (model->lastEvaluationBranched()) {
      // A bond broke at x: the closing half kick takes the force's left limit (BranchingResidual),
      // the jump found by the per-cell assembly here and by the force sweep in the fused step.
      auto jump = Thyra::createMember(model->get_f_space()), rate = Thyra::createMember(model->get_x_space());
      model->residualJump(*jump);
      Thyra::assign(rate.ptr(), 0.0);
      Thyra::ele_wise_prod(1.0, *minv, *jump, rate.ptr());
      Thyra::Vp_StV(v.ptr(), -0.5 * dt, *rate);
    }
    model->commitState();
  }
};

/// The registered stepper through the Stepper interface, the history committed after every step.
struct FusedStepper {
  RCP<dem::ParticleChainModel> model;
  std::unique_ptr<solvers::Stepper> stepper;
  solvers::SolutionState state;

  FusedStepper(const RCP<dem::ParticleChainModel>& m, double dt) : model(m) {
    const auto& entry = solvers::stepperRegistry().at("Central Difference", "Solver Type");
    Teuchos::ParameterList p;
    p.set("Time Step", dt);
    p.set("Final Time", 1.0);
    p.validateParametersAndSetDefaults(*entry.validParameters());
    stepper = entry.create(p);
    state = solvers::SolutionState::nominal(*model);
    solvers::StepperContext context;
    context.model = model;
    context.name = "fused explicit step test";
    stepper->initialize(context, state);
  }
  solvers::RateCheck step(double dt) {
    const solvers::StepResult result = stepper->takeStep(state, dt, state.t + dt);
    state.t += dt;
    model->commitState();
    return result.rates;
  }
};

/// max |u - w| / max |w| (max |u - w| if w is zero).
double relativeDifference(const std::vector<double>& u, const std::vector<double>& w) {
  double d = 0.0, s = 0.0;
  for (size_t i = 0; i < w.size(); ++i) {
    d = std::max(d, std::abs(u[i] - w[i]));
    s = std::max(s, std::abs(w[i]));
  }
  return s > 0.0 ? d / s : d;
}

/// Committed history of every cell, gathered on every rank (empty without history).
std::vector<double> history(const MechanicsModelEvaluator& model) {
  const CellState* s = model.cellState();
  if (!s) return {};
  const ChainTopology& topo = model.topology();
  std::vector<double> local(static_cast<size_t>(topo.numCells() * s->size()), 0.0), all(local.size());
  for (long long c = s->firstCell(); c < s->firstCell() + s->numCells(); ++c)
    if (topo.ownsCell(c))
      for (int i = 0; i < s->size(); ++i) local[static_cast<size_t>(c * s->size() + i)] = s->committed(c)[i];
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                                  all.data());
  return all;
}

struct Scenario {
  std::string name;
  std::function<Teuchos::ParameterList()> scene;
  double velocity;  ///< amplitude of the initial velocity field, m/s
  int steps;
  bool breaks = false, slides = false;
  /// The step, or 0: 0.4 of the critical step at the initial state (unbonded spheres at rest have
  /// no stiffness, so no critical step: they get one well below that of their loaded contacts).
  double dt = 0.0;
};

Teuchos::ParameterList clamped(Teuchos::ParameterList de) {
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  return de;
}

/// A clamped chain of \p n breakable Hertz bonds.
Teuchos::ParameterList breakableHertz(int n) {
  auto de = clamped(test::chainList(n, "Hertz-Mindlin", R));
  de.sublist("Bond").set("Breakable", true);
  return de;
}

/// A breakable Hertz chain pulled at its right end fast enough to break bonds.
Teuchos::ParameterList pulledBreakable() {
  auto de = breakableHertz(16);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Tensile Strength", 2.0e6);
  bond.set("Shear Strength", 2.0e7);
  test::prescribe(de, "pull", {15}, {"x"}, 2.0e-3);  // ramp: 2 mm/s
  return de;
}

/// Spheres in frictional contact (every pair unbonded), pressed together by an end force, with a
/// transverse velocity field that makes the contacts slide.
Teuchos::ParameterList slidingContacts() {
  auto de = breakableHertz(12);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Friction Coefficient", 0.2);
  Teuchos::Array<int> all;
  for (int b = 0; b < 11; ++b) all.push_back(b);
  bond.set("Unbonded Pairs", all);
  test::load(de, "press", {11}, "x", -2.0e3);  // ramped to -2e3 N at t = 1 s
  return de;
}

std::vector<Scenario> scenarios() {
  return {
      {"Linear", [] { return clamped(test::chainList(20, "Linear", R)); }, 1e-3, 300},
      {"Hertz-Mindlin", [] { return clamped(test::chainList(20, "Hertz-Mindlin", R)); }, 1e-3, 300},
      {"Parallel Bond", [] { return clamped(test::chainList(20, "Parallel Bond", R)); }, 1e-3, 300},
      {"heterogeneous Parallel Bond",
       [] {
         auto de = clamped(test::chainList(20, "Parallel Bond", R));
         Teuchos::ParameterList& d = de.sublist("Radius Distribution");
         d.set("Type", "Uniform");
         d.set("Lower Bound", 0.8 * R);
         d.set("Upper Bound", 1.2 * R);
         return de;
       },
       1e-3, 300},
      {"breaking Hertz-Mindlin", pulledBreakable, 0.0, 1500, true},
      {"sliding frictional contacts", slidingContacts, 5e-2, 2000, false, true, 2.0e-8},
      {"Linear struck by a striker",  // springs: the impact may pull a bond open
       [] {
         auto de = clamped(test::chainList(10, "Linear", R));
         Teuchos::ParameterList& s = de.sublist("Striker");
         s.set("Radius", 1.0e-3);
         s.set("Mass", 4.0e-6);
         s.set("Initial Velocity", 0.5);
         s.set("Initial Gap", 1.0e-7);
         return de;
       },
       0.0, 400},
  };
}

}  // namespace

TEST(FusedExplicitStep, EqualsTheGenericThyraStepForEveryBondLaw) {
  for (const Scenario& sc : scenarios()) {
    SCOPED_TRACE(sc.name);
    auto reference = makeModel(sc.scene());
    auto fused = makeModel(sc.scene());
    setVelocity(*reference, sc.velocity);
    setVelocity(*fused, sc.velocity);
    const auto nominal = reference->getNominalValues();
    const solvers::MassMatrixInverse mass(*reference, nominal, Teuchos::null);
    // Below the critical step of the reference state (a striker's contact stiffens; its bound).
    const double dt = sc.dt > 0.0 ? sc.dt
                                   : 0.4 * solvers::estimateCriticalTimeStep(*reference, nominal, mass,
                                                                             solvers::CriticalStepMethod::Automatic)
                                               .timeStep;
    ReferenceStepper ref(reference);
    FusedStepper fast(fused, dt);
    double worst = 0.0;
    for (int k = 0; k < sc.steps; ++k) {
      ref.step(dt);
      const solvers::RateCheck check = fast.step(dt);
      ASSERT_TRUE(check.made);
      ASSERT_EQ(check.velocity, -1);
      ASSERT_EQ(check.acceleration, -1);
      if (k % 50 == 0 || k + 1 == sc.steps) {
        worst = std::max({worst, relativeDifference(test::gatherAll(*fast.state.x), test::gatherAll(*ref.x)),
                          relativeDifference(test::gatherAll(*fast.state.v), test::gatherAll(*ref.v)),
                          relativeDifference(test::gatherAll(*fast.state.a), test::gatherAll(*ref.a))});
        ASSERT_EQ(history(*fused), history(*reference)) << "step " << k + 1;
      }
    }
    std::cout << "[verification] fused explicit step vs generic, " << sc.name << ", " << sc.steps
              << " steps: max relative difference of x, x', x'' " << worst << "\n";
    // The two paths make the same operations in the same order; 1e-14 leaves room for a compiler
    // that contracts a multiply-add differently in the inlined and the virtual law.
    EXPECT_LE(worst, 1e-14);
    const ChainFields f = fused->evaluateFields(*fast.state.x, fast.state.v.get(), fast.state.a.get(), fast.state.t);
    if (sc.breaks) {
      EXPECT_GT(f.energies.failedCells, 0) << "the chain must break for the comparison to cover it";
    }
    if (sc.slides) {
      ASSERT_FALSE(f.energies.dissipated.empty());
      EXPECT_GT(f.energies.dissipated[0], 0.0) << "the contacts must slide (friction work) for the comparison to cover it";
    }
  }
}

// The DE kernel's residual loop (the law's own, compiled for its type), the generic BondLaw loop
// (a law that does not override BondLaw::sweep) and CellKernel's per-cell loop give the same forces.
TEST(FusedExplicitStep, TheBondLoopsOfALawAgree) {
  for (const char* law : {"Linear", "Hertz-Mindlin", "Parallel Bond"}) {
    SCOPED_TRACE(law);
    auto de = test::chainList(9, law, R);
    auto model = makeModel(de);
    const auto& kernel = dynamic_cast<const dem::ParticleChainKernel&>(*model->kernelPointer());
    const long long n = 9;
    std::vector<double> q(3 * n);
    for (size_t i = 0; i < q.size(); ++i) q[i] = 1e-9 * std::cos(0.7 * static_cast<double>(i));
    std::vector<double> fast(3 * n, -1.0), generic(3 * n, -2.0), perCell(3 * n, -3.0);
    CellForceSweep a(q.data(), 0, fast.data(), 0, n, 0, n - 1);
    kernel.internalForces(a);
    CellForceSweep b(q.data(), 0, generic.data(), 0, n, 0, n - 1);
    dem::BondSweep bonds(kernel.chain(), b, 0, n - 1, true);
    kernel.chain().bond(0).BondLaw::sweep(bonds);  // the default: virtual calls per bond
    b.finish();
    CellForceSweep c(q.data(), 0, perCell.data(), 0, n, 0, n - 1);
    kernel.CellKernel::internalForces(c);
    // Against an independent sum: f_p = dU_{p-1}/dq_p + dU_p/dq_p from evaluateCell.
    std::vector<double> sum(3 * n, 0.0);
    for (long long cell = 0; cell + 1 < n; ++cell) {
      double g[6];
      kernel.evaluateCell(cell, &q[3 * cell], nullptr, g, nullptr);
      for (int i = 0; i < 6; ++i) sum[3 * cell + i] += g[i];
    }
    EXPECT_LE(relativeDifference(fast, sum), 1e-15);
    EXPECT_LE(relativeDifference(generic, sum), 1e-15);
    EXPECT_LE(relativeDifference(perCell, sum), 1e-15);
  }
}

// A blow-up found by the fused step's own check names the dof as the solver's scan did. One
// transverse velocity of 1e308 m/s at particle 8 (free dofs from particle 1): after the first
// step its displacement dt * 1e308 shears bond 7 with a finite force k_t d_t ~ 1e307 N, but
// particle 7's acceleration M^-1 f overflows, and so does its velocity: the first non-finite
// velocity is y of particle 7 (its x dof feels no shear), found in the step's kick pass.
TEST(FusedExplicitStep, NamesTheFirstNonFiniteVelocityAsTheSolverDid) {
  auto de = clamped(test::chainList(11, "Linear", R));
  auto model = makeModel(de);
  auto v = Thyra::createMember(model->get_x_space());
  std::vector<double> vs(static_cast<size_t>(v->space()->dim()), 0.0);
  vs[3 * 7 + 1] = 1e308;
  test::scatterAll(vs, *v);
  model->setNominalState(Teuchos::null, v);
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "Central Difference");
  piro.sublist("Central Difference").set("Final Time", 1e-5);
  piro.sublist("Central Difference").set("Time Step", 1e-8);
  piro.sublist("Central Difference").set("Check Time Step", false);
  try {
    test::solveFinalState(model, piro);
    FAIL() << "the overflow must stop the run";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("non-finite velocity at DE chain: dof y of particle 7"), std::string::npos) << what;
    EXPECT_NE(what.find("(t = 1e-08)"), std::string::npos) << what;
  }
}
