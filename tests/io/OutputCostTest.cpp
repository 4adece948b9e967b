// Output cost bounded by the interval (issue 16, point 2): ChainOutputObserver evaluates the
// model's fields only at the steps it writes (every Interval steps and the last one) and, while
// a held dof moves, at the steps whose reactions enter W_ext; the energy balance it writes at
// those steps is the one of a run that evaluates every step (Interval = 1, the reference: the
// trapezoidal W_ext of every step over the full fields, as before issue 16). Runs on 1 and 2
// ranks (io_output_cost_test_np2): on 2 ranks the loads sit on both ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Tpetra_Core.hpp>

#include "../dem/ChainFixtures.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/io/ChainOutputObserver.hpp"
#include "grainbridge/io/SecondOrderObserver.hpp"

using namespace grainbridge;

namespace {

constexpr int kParticles = 12;
constexpr double kDt = 2.0e-7;  // Linear bonds k_n = 1e6 N/m, m = 1.4e-6 kg: dt_crit ~ 1.2e-6 s
constexpr int kSteps = 200;

/// The model of a DE chain (the same topology, kernel, conditions and points) that counts the
/// observers' field evaluations.
class CountingChain : public MechanicsModelEvaluator {
 public:
  explicit CountingChain(const dem::ParticleChainModel& chain)
      : MechanicsModelEvaluator(chain.topologyPointer(), chain.kernelPointer(), chain.conditions(),
                                chain.moduleName(), chain.points()) {}
  void evaluateFieldsInto(ChainFields& fields, const Thyra::VectorBase<double>& x,
                          const Thyra::VectorBase<double>* xDot, const Thyra::VectorBase<double>* xDotDot, double t,
                          double loadFactor = 1.0) const override {
    ++evaluations;
    MechanicsModelEvaluator::evaluateFieldsInto(fields, x, xDot, xDotDot, t, loadFactor);
  }
  mutable long long evaluations = 0;
};

void condition(Teuchos::ParameterList& de, const std::string& name, const std::string& type, int particle,
               const std::string& component, const std::string& function, double value, const char* timeName,
               double time) {
  Teuchos::ParameterList& c = de.sublist("Boundary Conditions").sublist(name);
  c.set("Type", type);
  c.set("Particles", Teuchos::Array<int>(1, particle));
  c.set("Components", Teuchos::Array<std::string>(1, component));
  if (function.empty()) return;
  c.sublist("Function").set("Type", function);
  c.sublist("Function").set("Value", value);
  c.sublist("Function").set(timeName, time);
}

/// Linear bonds, particle 0 clamped, force pulses on particles 3 and 11 (one per rank on 2
/// ranks); with \p movingEnd, particle 11 is pulled along x by a ramp over the first 75 steps
/// (its reaction does work) instead of being pushed.
Teuchos::ParameterList chain(bool movingEnd) {
  Teuchos::ParameterList de = test::chainList(kParticles, "Linear");  // k_n = 1e6 N/m
  for (const char* c : {"x", "y", "rotation"}) condition(de, std::string("clamp ") + c, "Displacement", 0, c, "", 0, "", 0);
  condition(de, "push 3", "Force", 3, "y", "Half Sine Pulse", 0.02, "Duration", 30 * kDt);
  condition(de, "push 3 along", "Force", 3, "x", "Half Sine Pulse", -0.05, "Duration", 20 * kDt);
  if (movingEnd)
    condition(de, "pull", "Displacement", kParticles - 1, "x", "Ramp", 2.0e-8, "Ramp Time", 75 * kDt);
  else
    condition(de, "push end", "Force", kParticles - 1, "x", "Half Sine Pulse", -0.05, "Duration", 40 * kDt);
  return de;
}

/// energy.csv by step: kinetic, potential, external_work, total.
std::map<long long, std::vector<double>> readEnergy(const std::filesystem::path& file) {
  std::map<long long, std::vector<double>> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    rows[static_cast<long long>(v.at(0))] = {v.at(2), v.at(3), v.at(4), v.at(5)};
  }
  return rows;
}

using Rows = std::map<long long, std::vector<double>>;

/// The independent reference: every step's fields of a model of its own (the same scene), and
/// W_ext by the trapezoidal rule over the full vectors, F = f_ext with the reaction M a + f_int
/// on the held dofs (the observers' rule before issue 16), computed here with Tpetra's dot; it
/// passes every state on to \p inner.
class EveryStep : public io::SecondOrderObserver {
 public:
  EveryStep(RCP<const PhysicsModule> model, RCP<io::SecondOrderObserver> inner)
      : model_(std::move(model)), inner_(std::move(inner)) {}
  Rows rows;

 private:
  void observeState(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override {
    inner_->observeSolution(x, xDot, xDotDot, t);
    const ChainFields f = model_->evaluateFields(x, &xDot, &xDotDot, t);
    auto F = Teuchos::rcp(new Vector(*f.external, Teuchos::Copy));
    {
      auto Fv = F->getLocalViewHost(Tpetra::Access::ReadWrite);
      auto in = f.inertia->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto fi = f.internal->getLocalViewHost(Tpetra::Access::ReadOnly);
      for (size_t i = 0; i < Fv.extent(0); ++i)
        if (model_->dofSplit().isPrescribed(static_cast<LO>(i))) Fv(i, 0) = in(i, 0) + fi(i, 0);
    }
    if (nonnull(lastF_)) {
      Vector mean(*F, Teuchos::Copy), dq(*f.q, Teuchos::Copy);
      mean.update(0.5, *lastF_, 0.5);
      dq.update(-1.0, *lastQ_, 1.0);
      work_ += mean.dot(dq);
    }
    lastF_ = F;
    lastQ_ = f.q;
    const double T = f.energies.kinetic, U = f.energies.potential;
    rows[step_++] = {T, U, work_, T + U - work_};
  }
  RCP<const PhysicsModule> model_;
  RCP<io::SecondOrderObserver> inner_;
  RCP<const Vector> lastF_, lastQ_;
  double work_ = 0.0;
  long long step_ = 0;
};

struct Outcome {
  Rows energy;     ///< the observer's energy.csv
  Rows reference;  ///< EveryStep's, at every step
  long long evaluations = 0, steps = 0;
};

/// kSteps central-difference steps of the chain through the solver factory, observed by a
/// ChainOutputObserver writing every \p interval steps into a fresh directory.
Outcome run(bool movingEnd, int interval) {
  auto comm = Tpetra::getDefaultComm();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("grainbridge_output_cost_np" + std::to_string(comm->getSize()) + (movingEnd ? "_moving_" : "_loads_") +
                    std::to_string(interval));
  if (comm->getRank() == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  comm->barrier();
  auto de = chain(movingEnd);
  auto model = Teuchos::rcp(new CountingChain(dem::ParticleChainModel(de, comm)));
  auto observer = Teuchos::rcp(new io::ChainOutputObserver(model, dir.string(), interval));
  auto reference = Teuchos::rcp(new EveryStep(Teuchos::rcp(new dem::ParticleChainModel(de, comm)), observer));
  Teuchos::ParameterList piro;
  piro.set("Solver Type", "Central Difference");
  piro.sublist("Central Difference").set("Time Step", kDt);
  piro.sublist("Central Difference").set("Final Time", kSteps * kDt);
  test::solveFinalState(model, piro, nullptr, reference);
  observer->finish();
  Outcome o;
  o.evaluations = model->evaluations;
  o.reference = reference->rows;
  o.steps = observer->stepsObserved() - 1;
  comm->barrier();
  o.energy = readEnergy(dir / "energy.csv");
  comm->barrier();
  if (comm->getRank() == 0) std::filesystem::remove_all(dir);
  return o;
}

/// The balance of \p coarse at its written steps equals the every-step reference \p fine there.
/// Tolerance: the same fields at the same states (the stepping does not see the observer), and
/// W_ext summed from the same terms; only the association of the sum over steps and ranks can
/// differ (2 ranks), so round-off: 1e-12 of the largest energy in the run.
void expectSameBalance(const Rows& coarse, const Rows& fine, int interval) {
  double scale = 0.0;
  for (const auto& [step, row] : fine)
    for (double v : row) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0.0);
  const long long last = fine.rbegin()->first;
  ASSERT_EQ(last, kSteps);
  size_t compared = 0;
  for (const auto& [step, row] : coarse) {
    EXPECT_TRUE(step % interval == 0 || step == last) << "step " << step << " written with Interval " << interval;
    ASSERT_TRUE(fine.count(step)) << step;
    const auto& ref = fine.at(step);
    const char* names[] = {"kinetic", "potential", "external_work", "total"};
    for (size_t k = 0; k < 4; ++k)
      EXPECT_NEAR(row[k], ref[k], 1e-12 * scale) << names[k] << " at step " << step;
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<size_t>(kSteps / interval + 1 + (kSteps % interval != 0)));
}

}  // namespace

TEST(OutputCost, FieldsAreEvaluatedOnlyAtWrittenSteps) {
  const Outcome seven = run(false, 7);
  ASSERT_EQ(seven.steps, kSteps);
  // Steps 0, 7, ..., 196 and the last one, 200, written by finish(): nothing else.
  EXPECT_EQ(seven.evaluations, kSteps / 7 + 1 + 1);
  const Outcome every = run(false, 1);
  EXPECT_EQ(every.evaluations, kSteps + 1);
  // The loads do work: the comparison below is not one of zeros.
  EXPECT_GT(std::abs(every.energy.at(kSteps)[2]), 0.0);
}

TEST(OutputCost, BalanceAtWrittenStepsIsTheEveryStepOne) {
  const Outcome fine = run(false, 1), seven = run(false, 7);
  expectSameBalance(fine.energy, fine.reference, 1);  // Interval = 1 is the reference's balance
  expectSameBalance(seven.energy, fine.energy, 7);    // and so is Interval = 7 at its steps
  expectSameBalance(seven.energy, seven.reference, 7);
}

TEST(OutputCost, MovingHeldDofsAreEvaluatedWhileTheyMoveOnly) {
  const Outcome fine = run(true, 1);
  const Outcome seven = run(true, 7);
  expectSameBalance(fine.energy, fine.reference, 1);
  expectSameBalance(seven.energy, fine.energy, 7);
  // The pull does work through the reaction (the clamp alone would do none).
  EXPECT_GT(std::abs(fine.reference.at(75)[2] - fine.reference.at(0)[2]), 0.0);
  // Steps 0..76 (the ramp over 75 steps and the lookahead around its end), then the written
  // steps of 77..200 and the last one; the reaction's work is part of W_ext.
  EXPECT_LE(seven.evaluations, 77 + (kSteps - 77) / 7 + 2);
  EXPECT_GE(seven.evaluations, 75);
}
