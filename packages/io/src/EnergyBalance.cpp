#include "grainbridge/io/EnergyBalance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"

namespace grainbridge::io {

namespace {

/// " (the state is blowing up; largest at <where>)" for the messages of a non-finite balance.
std::string blowingUp(const std::function<std::string()>& where) {
  const std::string place = where ? where() : "";
  return std::string(" (the state is blowing up") + (place.empty() ? "" : "; largest at " + place) + ")";
}

}  // namespace

void EnergyBalance::update(const std::vector<RCP<const Vector>>& q,
                           const std::vector<RCP<const Vector>>& F, double mechanical,
                           const std::function<std::string()>& where, double dissipated,
                           const std::vector<RCP<const Vector>>& damping) {
  // A finite but exploding state (e.g. an unstable time step the scene allowed) overflows its
  // energies first: stop before anything non-finite is recorded or written.
  checkMechanical(mechanical, where);
  const double work = work_ + (first_ ? 0.0 : trapezoid(q, F, lastF_));
  const double dampingWork = dampingWork_ + (first_ || damping.empty() ? 0.0 : trapezoid(q, damping, lastDamping_));
  accept(work, dampingWork, mechanical, dissipated, where);
  lastQ_ = q;
  lastF_ = F;
  lastDamping_ = damping;
}

void EnergyBalance::record(double externalWork, double mechanical, const std::function<std::string()>& where,
                           double dissipated) {
  checkMechanical(mechanical, where);
  accept(externalWork, dampingWork_, mechanical, dissipated, where);
}

void EnergyBalance::checkMechanical(double mechanical, const std::function<std::string()>& where) {
  if (!std::isfinite(mechanical))
    throw RunError("non-finite mechanical energy T + U = " + std::to_string(mechanical) + blowingUp(where));
}

void EnergyBalance::accept(double work, double dampingWork, double mechanical, double dissipated,
                           const std::function<std::string()>& where) {
  if (!std::isfinite(work))
    throw RunError("non-finite external work W_ext = " + std::to_string(work) + blowingUp(where));
  if (!std::isfinite(dampingWork))
    throw RunError("non-finite damping work W_damp = " + std::to_string(dampingWork) + blowingUp(where));
  work_ = work;
  dampingWork_ = dampingWork;
  total_ = mechanical + dissipated + dampingWork_ - work_ - exchanged_;
  if (first_) total0_ = total_;
  first_ = false;
  maxMechanical_ = std::max(maxMechanical_, std::abs(mechanical));
  maxError_ = std::max(maxError_, std::abs(total_ - total0_));
}

double EnergyBalance::trapezoid(const std::vector<RCP<const Vector>>& q, const std::vector<RCP<const Vector>>& F,
                                const std::vector<RCP<const Vector>>& last) const {
  double w = 0.0;
  for (size_t m = 0; m < q.size() && m < F.size(); ++m) {
    if (is_null(F[m]) && (m >= last.size() || is_null(last[m]))) continue;
    Vector dq(*q[m], Teuchos::Copy), Fm(q[m]->getMap());
    dq.update(-1.0, *lastQ_[m], 1.0);
    if (nonnull(F[m])) Fm.update(0.5, *F[m], 0.0);
    if (m < last.size() && nonnull(last[m])) Fm.update(0.5, *last[m], 1.0);
    w += Fm.dot(dq);
  }
  return w;
}

void EnergyBalance::exchange(double change, const std::vector<RCP<const Vector>>& q,
                             const std::vector<RCP<const Vector>>& F, const std::vector<RCP<const Vector>>& damping) {
  if (!std::isfinite(change)) throw RunError("non-finite energy change " + std::to_string(change) + " of a changed system");
  exchanged_ += change;
  lastQ_ = q;
  lastF_ = F;
  lastDamping_ = damping;
}

void EnergyBalance::save(Checkpoint& checkpoint, const std::string& name) const {
  // A run whose system changed cannot be checkpointed (the driver refuses it: docs/adaptivity.md).
  if (exchanged_ != 0.0) throw std::logic_error("EnergyBalance: a balance with exchanged energy cannot be saved");
  checkpoint.setReals(name + ".balance", {work_, total_, total0_, maxError_, maxMechanical_, dampingWork_});
  checkpoint.setInteger(name + ".started", first_ ? 0 : 1);
}

void EnergyBalance::resume(const Checkpoint& checkpoint, const std::string& name,
                           const std::vector<RCP<const Vector>>& q, const std::vector<RCP<const Vector>>& F,
                           const std::vector<RCP<const Vector>>& damping) {
  const auto& v = checkpoint.reals(name + ".balance");
  if (v.size() != 6) throw InputError("checkpoint " + checkpoint.source() + ": record " + name + ".balance is not 6 numbers");
  work_ = v[0];
  total_ = v[1];
  total0_ = v[2];
  maxError_ = v[3];
  maxMechanical_ = v[4];
  dampingWork_ = v[5];
  first_ = checkpoint.integer(name + ".started") == 0;
  lastQ_ = q;
  lastF_ = F;
  lastDamping_ = damping;
}

double EnergyBalance::maxRelativeError() const {
  return maxMechanical_ > 0.0 ? maxError_ / maxMechanical_ : maxError_;
}

}  // namespace grainbridge::io
