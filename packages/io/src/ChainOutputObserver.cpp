#include "grainbridge/io/ChainOutputObserver.hpp"

#include <cmath>
#include <utility>
#include <iomanip>
#include <sstream>

#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/io/BlowUpLocation.hpp"

namespace grainbridge::io {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

ChainOutputObserver::ChainOutputObserver(Teuchos::RCP<const PhysicsModule> model,
                                         const std::string& directory, int interval, bool vtk)
    : model_(std::move(model)),
      interval_(std::max(1, interval)),
      directory_(directory),
      points_(*model_, directory, model_->pointRoles(), vtk),
      work_(*model_) {
  if (model_->hasHistory() && model_->kernel().failureVariable() >= 0)
    failures_ = std::make_unique<CellFailureTable>(*model_, directory);
  for (const auto& body : model_->points().bodies) bodies_.push_back(std::make_unique<BodyTable>(*model_, body, directory));
}

bool ChainOutputObserver::mustEvaluate(long long step, double t) const {
  if (step % interval_ == 0 || step_ < 0 || everyStep_) return true;
  const double dt = t - lastTime();
  if (t + 0.5 * dt >= finalTime_) return true;  // the last step (never with finalTime_ NaN)
  // The reactions of held dofs enter W_ext only over an interval in which a held dof moves; it
  // needs them at both ends, so a state is evaluated if its interval from the last one or the
  // next (predicted from the last step length; checked up to two steps ahead so that rounding of
  // the time grid cannot hide the start of a motion) has a held dof moving.
  return work_.prescribedMotion(lastTime(), t) || work_.prescribedMotion(t, t + dt) ||
         work_.prescribedMotion(t, t + 2.0 * dt);
}

void ChainOutputObserver::observeState(const Thyra::VectorBase<double>& x,
                                          const Thyra::VectorBase<double>& xDot,
                                          const Thyra::VectorBase<double>& xDotDot, double t) {
  const auto xt = Extract::getConstTpetraVector(Teuchos::rcpFromRef(x));
  if (!mustEvaluate(step_ + 1, t)) {
    // A step nobody writes: W_ext from the loads and held values alone, O(loaded + held dofs),
    // and the state kept (three vector copies) in case it is the last good one: a run that stops
    // within the next step writes it at finish() (exit 3 writes the last good state).
    work_.trial(*xt, t, nullptr);
    work_.accept();
    ++step_;
    lastEvaluated_ = false;
    hold(x, xDot, xDotDot, t);
    if (failures_) failures_->observe(step_, t);
    return;
  }
  ChainFields f = model_->evaluateFields(x, &xDot, &xDotDot, t);
  // A state the balance refuses (non-finite energy) is not a step: step_ and last_ stay at the
  // last good one, which finish() writes under its own number.
  // Dissipated energy (friction, breaks) has left T + U for good: the balance counts it.
  const double local = work_.trial(*xt, t, &f);
  recordBalance(f, work_.total(local));
  work_.accept();
  ++step_;
  last_ = f;
  lastEvaluated_ = true;
  held_ = false;
  if (failures_) failures_->observe(step_, t);
  if (step_ % interval_ == 0) write(f, t);
}

void ChainOutputObserver::recordBalance(const ChainFields& f, double externalWork) {
  balance_.record(externalWork, f.energies.kinetic + f.energies.potential,
                  [&] { return largestWorkDof({{model_.get(), f.q.get(), f.internal.get()}}); },
                  f.energies.totalDissipated());
}

void ChainOutputObserver::hold(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                               const Thyra::VectorBase<double>& xDotDot, double t) {
  heldT_ = t;
  held_ = true;
  const std::pair<RCP<Thyra::VectorBase<double>>*, const Thyra::VectorBase<double>*> copies[] = {
      {&heldX_, &x}, {&heldV_, &xDot}, {&heldA_, &xDotDot}};
  for (const auto& [held, from] : copies) {
    if (is_null(*held)) *held = from->clone_v();  // once; then copied into
    else Thyra::V_V(held->ptr(), *from);
  }
}

void ChainOutputObserver::prepareStop(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                      const Thyra::VectorBase<double>& xDotDot, double t) {
  if (lastEvaluated_ || step_ < 0) return;
  ChainFields f = model_->evaluateFields(x, &xDot, &xDotDot, t);
  recordBalance(f, work_.total(work_.localSum()));
  last_ = f;
  lastEvaluated_ = true;
}

void ChainOutputObserver::evaluateHeld() {
  ChainFields f = model_->evaluateFields(*heldX_, heldV_.get(), heldA_.get(), heldT_);
  recordBalance(f, work_.total(work_.localSum()));
  last_ = f;
  lastEvaluated_ = true;
}

void ChainOutputObserver::write(const ChainFields& f, double t) {
  lastWritten_ = step_;
  points_.write(step_, t, *f.q, *f.internal);
  for (const auto& body : bodies_) body->write(step_, t, *f.q, *f.v, *f.internal);
  onRankZero(*model_->topology().comm(), [&] {
    std::ostringstream row;
    if (!energy_.isOpen()) {
      energy_ = OutputFile(directory_ + "/energy.csv");
      row << "step,time,kinetic,potential,external_work,total";
      // A kernel with dissipation (breakable bonds): its dissipated energies and failed cells.
      const CellKernel& k = model_->kernel();
      const auto names = k.historyNames();
      for (int i : k.dissipationVariables()) row << ',' << names[static_cast<size_t>(i)];
      if (k.failureVariable() >= 0) row << ",failed_" << k.cellWord() << 's';
      row << '\n';
    }
    row << std::setprecision(17);
    const double T = f.energies.kinetic, U = f.energies.potential, D = f.energies.totalDissipated();
    row << step_ << ',' << t << ',' << T << ',' << U << ',' << balance_.externalWork() << ','
        << T + U + D - balance_.externalWork();
    for (double d : f.energies.dissipated) row << ',' << d;
    if (model_->kernel().failureVariable() >= 0) row << ',' << f.energies.failedCells;
    row << '\n';
    energy_.write(row.str());
  });
}

void ChainOutputObserver::saveCheckpoint(Checkpoint& checkpoint) const {
  checkpoint.setIntegers("output.steps", {step_, lastWritten_});
  balance_.save(checkpoint, "output.energy");
  work_.save(checkpoint, "output.energy.external_work");
  points_.save(checkpoint, "output." + model_->points().setName);
}

void ChainOutputObserver::resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x,
                                 const Thyra::VectorBase<double>& xDot, const Thyra::VectorBase<double>& xDotDot,
                                 double t) {
  const auto& steps = checkpoint.integers("output.steps");
  if (steps.size() != 2) throw InputError("checkpoint " + checkpoint.source() + ": record output.steps is not 2 integers");
  ChainFields f = model_->evaluateFields(x, &xDot, &xDotDot, t);
  balance_.resume(checkpoint, "output.energy", {}, {});  // record() integrates nothing itself
  work_.resume(checkpoint, "output.energy.external_work", *Extract::getConstTpetraVector(Teuchos::rcpFromRef(x)), t,
               f, balance_.externalWork());
  step_ = steps[0];
  lastWritten_ = steps[1];
  last_ = f;
  lastEvaluated_ = true;
  setLastTime(t);
  points_.resume(checkpoint, "output." + model_->points().setName, lastWritten_);
  if (failures_) failures_->resume(step_);
  for (const auto& body : bodies_) body->resume(lastWritten_);
  const long long written = lastWritten_;
  onRankZero(*model_->topology().comm(), [&] {
    energy_ = OutputFile::resume(directory_ + "/energy.csv", [written](long long s) { return s <= written; });
  });
}

void ChainOutputObserver::finish(const std::string& stopMessage) {
  if (step_ >= 0 && lastWritten_ != step_) {
    if (!lastEvaluated_ && held_) {
      evaluateHeld();
      write(last_, lastTime());
    } else if (lastEvaluated_) {
      write(last_, lastTime());
    }
  }
  points_.finish(stopMessage);
  if (failures_) failures_->finish();
  for (const auto& body : bodies_) body->finish();
  onRankZero(*model_->topology().comm(), [&] { energy_.close(); });
}

}  // namespace grainbridge::io
