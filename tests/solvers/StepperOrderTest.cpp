// Temporal order of accuracy of every registered stepper on independent oscillators (one free,
// one forced from rest: the forced one catches a load evaluated at the wrong time in the step),
// against their closed-form solutions; and the Integrator's retries and its hand-over of the last
// good state.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <Piro_ObserverBase.hpp>
#include <Tpetra_Core.hpp>

#include "HarmonicOscillatorModel.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;

namespace {

/// Frequencies with no special phase at T = 1 (a free oscillator at a turning point would hide its
/// amplitude error from x and its phase error from x').
std::vector<test::Oscillator> oscillators() {
  test::Oscillator free, forced;
  free.m = 1.0;
  free.k = 4.3 * 4.3;  // omega = 4.3: x(1) = -0.83, x'(1) = 3.1
  free.x0 = 1.0;
  free.v0 = 2.0;
  forced.m = 2.0;
  forced.k = 2.0 * 49.0;  // omega = 7
  forced.F = 1.0;
  forced.Omega = 2.0;  // x(1) = 8.0e-3, x'(1) = -2.6e-2
  return {free, forced};
}

/// Keeps the last state it sees.
class LastState : public Piro::ObserverBase<double> {
 public:
  using Piro::ObserverBase<double>::observeSolution;
  void observeSolution(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
                       const Thyra::VectorBase<double>&, double t) override {
    this->x = test::gatherAll(*test::Extract::getConstTpetraVector(Teuchos::rcpFromRef(x)));
    this->v = test::gatherAll(*test::Extract::getConstTpetraVector(Teuchos::rcpFromRef(v)));
    time = t;
    ++calls;
  }
  std::vector<double> x, v;
  double time = 0.0;
  int calls = 0;
};

/// Errors of x and x' of each oscillator at T = 1.
struct Errors {
  std::vector<double> x, v;
};

/// Errors of x and x' at T = 1 after N steps of \p type with \p extra settings.
Errors errorsAfter(int N, const std::string& type, const Teuchos::ParameterList& extra) {
  const auto osc = oscillators();
  auto model = Teuchos::rcp(new test::HarmonicOscillatorModel(osc, Tpetra::getDefaultComm()));
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", type);
  auto& p = piro.sublist(type);
  p.setParameters(extra);
  p.set("Final Time", 1.0);
  p.set("Time Step", 1.0 / N);
  piro.sublist("Newton").set("Relative Tolerance", 1e-13);
  auto last = Teuchos::rcp(new LastState);
  solvers::SolverStatistics stats;
  test::solveFinalState(model, piro, &stats, last);
  EXPECT_EQ(stats.steps, N);
  EXPECT_EQ(last->calls, N + 1);
  EXPECT_NEAR(last->time, 1.0, 1e-14);
  Errors e;
  for (size_t i = 0; i < osc.size(); ++i) {
    e.x.push_back(std::abs(last->x[i] - osc[i].exact(1.0)));
    e.v.push_back(std::abs(last->v[i] - osc[i].exactRate(1.0)));
  }
  return e;
}

struct OrderCase {
  std::string type, label;
  Teuchos::ParameterList settings;
  int order;
};

std::vector<OrderCase> orderCases() {
  std::vector<OrderCase> cases;
  const auto add = [&](const std::string& type, const std::string& label, Teuchos::ParameterList s, int order) {
    cases.push_back({type, label, std::move(s), order});
  };
  add("Central Difference", "Central Difference", {}, 2);
  add("Velocity Verlet", "Velocity Verlet", {}, 2);
  add("Newmark", "Newmark average acceleration", {}, 2);
  add("Trapezoid Rule", "Trapezoid Rule", {}, 2);
  Teuchos::ParameterList dissipative;
  dissipative.set("Gamma", 0.6);
  dissipative.set("Beta", 0.3025);  // (gamma + 1/2)^2 / 4: unconditionally stable, order 1
  add("Newmark", "Newmark gamma = 0.6", dissipative, 1);
  for (double rho : {1.0, 0.8, 0.5, 0.0}) {
    Teuchos::ParameterList s;
    s.set("Spectral Radius", rho);
    add("Generalized Alpha", "Generalized Alpha rho_inf = " + std::to_string(rho).substr(0, 3), s, 2);
  }
  return cases;
}

}  // namespace

// Observed order log2(e(dt) / e(dt/2)) between N = 200 and 400 steps of T = 1 (omega dt <= 0.035,
// in the asymptotic range: the largest deviation from the theory is 0.056, generalized-alpha
// rho_inf = 0 on the forced x'; between 400 and 800 it is 0.026). Within 0.1 of the theory for x
// and x' of each oscillator, every stepper of the registry.
TEST(StepperOrder, EveryStepperHasItsTheoreticalOrder) {
  const auto cases = orderCases();
  const char* names[] = {"free", "forced"};
  std::vector<std::string> covered;
  for (const auto& c : cases) {
    const Errors coarse = errorsAfter(200, c.type, c.settings), fine = errorsAfter(400, c.type, c.settings);
    for (size_t i = 0; i < coarse.x.size(); ++i) {
      const double px = std::log2(coarse.x[i] / fine.x[i]), pv = std::log2(coarse.v[i] / fine.v[i]);
      std::cout << "[verification] order, " << c.label << ", " << names[i] << ": x " << px << " (errors "
                << coarse.x[i] << ", " << fine.x[i] << "), v " << pv << " (errors " << coarse.v[i] << ", "
                << fine.v[i] << "), theory " << c.order << "\n";
      EXPECT_NEAR(px, c.order, 0.1) << c.label << ", " << names[i];
      EXPECT_NEAR(pv, c.order, 0.1) << c.label << ", " << names[i];
    }
    covered.push_back(c.type);
  }
  // A stepper added to the registry without an order case fails here.
  // Multi-Time-Step needs a model with two blocks and Lagrange multipliers, which the oscillators
  // are not: its order is measured on the coupled scene (coupling_multi_time_step_test,
  // MultiTimeStep.ConvergesAtItsOrder).
  covered.push_back("Multi-Time-Step");
  for (const auto& name : solvers::stepperRegistry().names())
    EXPECT_NE(std::find(covered.begin(), covered.end(), name), covered.end()) << name << " has no order test";
}

// The stepper's own claim agrees with what is measured above.
TEST(StepperOrder, SteppersReportTheirOrder) {
  for (const auto& c : orderCases()) {
    const auto& entry = solvers::stepperRegistry().at(c.type, "Solver Type");
    Teuchos::ParameterList p(c.settings);
    p.validateParametersAndSetDefaults(*entry.validParameters());
    EXPECT_EQ(entry.create(p)->order(), c.order) << c.label;
  }
}

// Unknown Solver Types are refused naming every registered stepper.
TEST(StepperRegistry, UnknownNameListsTheKnownOnes) {
  try {
    solvers::stepperRegistry().at("Leapfrog", "Piro->Solver Type");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& name : solvers::stepperRegistry().names()) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

namespace {

/// x'' = 0 integrated exactly (x += dt v), refusing (converged = false) any step above dtMax:
/// the stand-in for a Newton solve that fails at large steps.
class FailsAboveStep : public solvers::Stepper {
 public:
  explicit FailsAboveStep(double dtMax) : dtMax_(dtMax) {}
  int order() const override { return 2; }
  void initialize(const solvers::StepperContext&, solvers::SolutionState& s) override {
    Thyra::assign(s.a.ptr(), 0.0);
  }
  solvers::StepResult takeStep(solvers::SolutionState& s, double dt, double) override {
    solvers::StepResult r;
    ++attempts;
    if (dt > dtMax_) {
      Thyra::assign(s.x.ptr(), -1e300);  // a failed step may leave garbage: the integrator restores
      r.converged = false;
      return r;
    }
    Thyra::Vp_StV(s.x.ptr(), dt, *s.v);
    return r;
  }
  int attempts = 0;

 private:
  double dtMax_;
};

/// The oscillators with a history that only counts the integrator's calls.
class CountingHistoryModel : public test::HarmonicOscillatorModel, public HistoryDependentModel {
 public:
  using test::HarmonicOscillatorModel::HarmonicOscillatorModel;
  void commitState() override { ++commits; }
  void restoreState() override { ++restores; }
  void saveHistory(Checkpoint&, const std::string&) const override {}  // its history is the two counters
  void loadHistory(const Checkpoint&, const std::string&) override {}
  int commits = 0, restores = 0;
};

}  // namespace

// A failed step is restored (state and the model's history) and retried as two halves, at most
// Maximum Retries halvings deep; the observed states stay on the grid. Steps of 1/4 with a stepper
// that only manages 1/10: two halvings (1/16), 3 failures and 4 accepted sub-steps per step.
TEST(Integrator, RetriesAFailedStepAsHalvesAndRestoresTheHistory) {
  test::Oscillator o;
  o.x0 = 1.0;
  o.v0 = 2.0;
  for (int retries : {2, 1}) {
    auto model = Teuchos::rcp(new CountingHistoryModel(std::vector<test::Oscillator>{o, o}, Tpetra::getDefaultComm()));
    Teuchos::ParameterList p;
    solvers::TimeStepControl::addValidParameters(p, 0.25, "dt", true);
    p.set("Final Time", 1.0);
    p.set("Maximum Retries", retries);
    auto stepper = std::make_unique<FailsAboveStep>(0.1);
    FailsAboveStep& s = *stepper;
    std::vector<double> times, xs;
    solvers::Integrator integrator(std::move(stepper), solvers::TimeStepControl(p, false),
                                   [&](const solvers::SolutionState& st) {
                                     times.push_back(st.t);
                                     xs.push_back(test::gatherAll(*test::Extract::getConstTpetraVector(st.x))[0]);
                                   });
    solvers::StepperContext context;
    context.model = model;
    context.name = "test";
    solvers::SolutionState state = solvers::SolutionState::nominal(*model);
    solvers::SolverStatistics stats;
    if (retries == 2) {
      integrator.integrate(context, state, stats);
      EXPECT_EQ(stats.steps, 4);
      EXPECT_EQ(stats.retries, 12);
      EXPECT_EQ(s.attempts, 4 * (1 + 2 + 4));
      EXPECT_EQ(model->commits, 16);
      EXPECT_EQ(model->restores, 12);
      ASSERT_EQ(times.size(), 5u);
      for (int k = 0; k <= 4; ++k) {
        EXPECT_DOUBLE_EQ(times[k], 0.25 * k);
        EXPECT_NEAR(xs[k], 1.0 + 2.0 * 0.25 * k, 1e-14);  // x'' = 0: x = x0 + v0 t, nothing of the garbage
      }
    } else {
      try {
        integrator.integrate(context, state, stats);
        FAIL() << "one halving (1/8) is not enough";
      } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("test: Newton did not converge in step 1 (t = 0.125) after 1 halvings"),
                  std::string::npos)
            << e.what();
      }
      EXPECT_EQ(model->commits, 0);
    }
  }
}

namespace {

/// The oscillators, whose evaluation at \p failAt throws (a bond that separates, say).
class FailsAtTime : public test::HarmonicOscillatorModel {
 public:
  FailsAtTime(const std::vector<test::Oscillator>& o, double failAt)
      : test::HarmonicOscillatorModel(o, Tpetra::getDefaultComm()), failAt_(failAt) {}

 private:
  void evalModelImpl(const MEB::InArgs<double>& in, const MEB::OutArgs<double>& out) const override {
    if (std::abs(in.get_t() - failAt_) < 1e-12) throw RunError("the model fails here");
    test::HarmonicOscillatorModel::evalModelImpl(in, out);
  }
  double failAt_;
};

/// x, x', x'' and t of a state, gathered.
struct Snapshot {
  std::vector<double> x, v, a;
  double t = 0.0;
};
Snapshot snapshot(const solvers::SolutionState& s) {
  const auto all = [](const Teuchos::RCP<Thyra::VectorBase<double>>& v) {
    return test::gatherAll(*test::Extract::getConstTpetraVector(v));
  };
  return {all(s.x), all(s.v), all(s.a), s.t};
}

/// Central differences over [0, 1] in steps of 0.01 on \p model; \p observe sees every state
/// (it may throw), \p lastGood every state handed over at a failure.
void runCentralDifference(const Teuchos::RCP<test::HarmonicOscillatorModel>& model,
                          std::function<void(const Snapshot&)> observe, std::vector<Snapshot>& lastGood) {
  const auto& entry = solvers::stepperRegistry().at("Central Difference", "test");
  Teuchos::ParameterList p;
  p.set("Final Time", 1.0);
  p.set("Time Step", 0.01);
  p.validateParametersAndSetDefaults(*entry.validParameters());
  auto stepper = entry.create(p);
  EXPECT_TRUE(stepper->keepsPreviousState());
  solvers::Integrator integrator(std::move(stepper), solvers::TimeStepControl(p, true),
                                 [&](const solvers::SolutionState& s) { observe(snapshot(s)); });
  ASSERT_TRUE(integrator.handsOverLastGood());
  integrator.setLastGoodHook([&](const solvers::SolutionState& s) { lastGood.push_back(snapshot(s)); });
  test::integrateFromNominal(integrator, model, "Central Difference", 100);
}

void expectSameState(const Snapshot& got, const Snapshot& expected) {
  EXPECT_EQ(got.t, expected.t);
  EXPECT_EQ(got.x, expected.x);  // bit for bit: the vectors were only read since
  EXPECT_EQ(got.v, expected.v);
  EXPECT_EQ(got.a, expected.a);
}

}  // namespace

// Central differences keep the state a step starts from (ping-pong vectors), and the integrator
// hands it over when a step fails: in the stepper (the model throws at t_5; the state before it,
// t_4, unchanged bit for bit) or in the observation of step 5 (the step's state, then the one
// before it). The reference is an uninterrupted run's observed states.
TEST(Integrator, HandsOverTheLastGoodStateWhenAStepFails) {
  const auto osc = oscillators();
  std::vector<Snapshot> reference, none;
  runCentralDifference(Teuchos::rcp(new test::HarmonicOscillatorModel(osc, Tpetra::getDefaultComm())),
                       [&](const Snapshot& s) { reference.push_back(s); }, none);
  ASSERT_EQ(reference.size(), 101u);
  EXPECT_TRUE(none.empty()) << "a run that does not fail hands nothing over";
  ASSERT_NE(reference[5].x, reference[4].x);

  std::vector<Snapshot> handed;
  EXPECT_THROW(runCentralDifference(Teuchos::rcp(new FailsAtTime(osc, reference[5].t)), [](const Snapshot&) {}, handed),
               RunError);
  ASSERT_EQ(handed.size(), 1u) << "the stepper failed: only the state it started from";
  expectSameState(handed[0], reference[4]);

  handed.clear();
  EXPECT_THROW(runCentralDifference(Teuchos::rcp(new test::HarmonicOscillatorModel(osc, Tpetra::getDefaultComm())),
                                    [&](const Snapshot& s) {
                                      if (s.t == reference[5].t) throw RunError("the observer refuses step 5");
                                    },
                                    handed),
               RunError);
  ASSERT_EQ(handed.size(), 2u) << "the observation failed: the step's state, then the one before";
  expectSameState(handed[0], reference[5]);
  expectSameState(handed[1], reference[4]);
}
