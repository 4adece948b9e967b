#include "grainbridge/io/ChainOutputObserver.hpp"

#include <cmath>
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
    : ScheduledOutput(interval),
      model_(std::move(model)),
      directory_(directory),
      points_(*model_, directory, model_->pointRoles(), vtk),
      work_(*model_) {
  if (model_->hasHistory() && model_->kernel().failureVariable() >= 0)
    failures_ = std::make_unique<CellFailureTable>(*model_, directory);
  for (const auto& body : model_->points().bodies) bodies_.push_back(std::make_unique<BodyTable>(*model_, body, directory));
}

void ChainOutputObserver::observeState(const Thyra::VectorBase<double>& x,
                                          const Thyra::VectorBase<double>& xDot,
                                          const Thyra::VectorBase<double>& xDotDot, double t) {
  const auto xt = Extract::getConstTpetraVector(Teuchos::rcpFromRef(x));
  if (!schedule_.mustEvaluate(step_ + 1, t, lastTime(),
                              [&](double t0, double t1) { return work_.prescribedMotion(t0, t1); })) {
    // A step nobody writes: W_ext from the loads and held values alone, O(loaded + held dofs),
    // and the state kept in case it is the last good one (OutputSchedule).
    work_.trial(*xt, t, nullptr);
    work_.accept();
    ++step_;
    schedule_.skipped(x, xDot, xDotDot, t);
    if (failures_) failures_->observe(step_, t);
    return;
  }
  const ChainFields& f = evaluateNext(x, xDot, xDotDot, t);
  // A state the balance refuses (non-finite energy) is not a step: step_ and last_ stay at the
  // last good one, which finish() writes under its own number.
  // Dissipated energy (friction, breaks) has left T + U for good: the balance counts it.
  const double local = work_.trial(*xt, t, &f);
  recordBalance(f, work_.total(local));
  work_.accept();
  ++step_;
  schedule_.evaluated();
  if (failures_) failures_->observe(step_, t);
  if (schedule_.writes(step_)) write(f, t);
  keepLast();
}

ChainFields& ChainOutputObserver::evaluateNext(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                               const Thyra::VectorBase<double>& xDotDot, double t) {
  model_->evaluateFieldsInto(next_, x, &xDot, &xDotDot, t);
  return next_;
}

void ChainOutputObserver::keepLast() {
  std::swap(last_, next_);
  // A written state's vectors are not needed again (finish() writes only a state that was not
  // written): its energies stay in last_, its vectors move to next_ for the next evaluation (any
  // next_ still held, the previous unwritten state's, are freed), so that between evaluations no
  // more than one state's fields are held after a written step (at 1e6 particles 144 MB each).
  if (lastWritten_ != step_) return;
  for (auto [kept, reused] : {std::pair{&last_.q, &next_.q}, {&last_.v, &next_.v}, {&last_.a, &next_.a},
                              {&last_.internal, &next_.internal}, {&last_.external, &next_.external},
                              {&last_.inertia, &next_.inertia}}) {
    *reused = *kept;
    *kept = Teuchos::null;
  }
}

void ChainOutputObserver::recordBalance(const ChainFields& f, double externalWork) {
  balance_.record(externalWork, f.energies.kinetic + f.energies.potential,
                  [&] { return largestWorkDof({{model_.get(), f.q.get(), f.internal.get()}}); },
                  f.energies.totalDissipated());
}

void ChainOutputObserver::evaluateLast(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                       const Thyra::VectorBase<double>& xDotDot, double t) {
  recordBalance(evaluateNext(x, xDot, xDotDot, t), work_.total(work_.localSum()));
  keepLast();
  schedule_.evaluated();
}

void ChainOutputObserver::write(const ChainFields& f, double t) {
  lastWritten_ = step_;
  points_.write(step_, t, f);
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
  balanceToSave().save(checkpoint, "output.energy");
  work_.save(checkpoint, "output.energy.external_work");
  points_.save(checkpoint, "output." + model_->points().setName);
}

void ChainOutputObserver::resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x,
                                 const Thyra::VectorBase<double>& xDot, const Thyra::VectorBase<double>& xDotDot,
                                 double t) {
  const auto& steps = checkpoint.integers("output.steps");
  if (steps.size() != 2) throw InputError("checkpoint " + checkpoint.source() + ": record output.steps is not 2 integers");
  const ChainFields& f = evaluateNext(x, xDot, xDotDot, t);
  balance_.resume(checkpoint, "output.energy", {}, {});  // record() integrates nothing itself
  work_.resume(checkpoint, "output.energy.external_work", *Extract::getConstTpetraVector(Teuchos::rcpFromRef(x)), t,
               f, balance_.externalWork());
  step_ = steps[0];
  lastWritten_ = steps[1];
  keepLast();
  schedule_.evaluated();
  setLastTime(t);
  points_.resume(checkpoint, "output." + model_->points().setName, lastWritten_);
  if (failures_) failures_->resume(step_);
  for (const auto& body : bodies_) body->resume(lastWritten_);
  const long long written = lastWritten_;
  onRankZero(*model_->topology().comm(), [&] {
    energy_ = OutputFile::resume(directory_ + "/energy.csv", [written](long long s) { return s <= written; });
  });
}

void ChainOutputObserver::finishFiles(const std::string& stopMessage) {
  points_.finish(stopMessage);
  if (failures_) failures_->finish();
  for (const auto& body : bodies_) body->finish();
  onRankZero(*model_->topology().comm(), [&] { energy_.close(); });
}

}  // namespace grainbridge::io
