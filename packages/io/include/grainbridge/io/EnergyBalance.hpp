#pragma once
/// \file EnergyBalance.hpp
/// \brief The work done on a system by its surroundings, accumulated step by step.

#include <functional>
#include <string>
#include <vector>

#include "grainbridge/core/Types.hpp"

namespace grainbridge {
class Checkpoint;
}

namespace grainbridge::io {

/// \brief External work by the trapezoidal rule and the drift of T + U + D - W_ext (D the
/// dissipated energy, 0 for an elastic system).
///
///   W_ext += 1/2 (F_n + F_{n+1}) . (q_{n+1} - q_n),
/// with F the force the surroundings apply (loads and the reactions of held dofs), one pair of
/// vectors per module. Damping forces G (the handshake damping, FineScaleDamping) are integrated
/// by the same rule into the damping work
///   W_damp += 1/2 (G_n + G_{n+1}) . (q_{n+1} - q_n),
/// the energy they have removed (exact for the trapezoidal rule on a linear system, since
/// q_{n+1} - q_n = dt/2 (v_n + v_{n+1}) and G linear in v). For a conservative integrator
/// T + U + D + W_damp - W_ext stays constant.
class EnergyBalance {
 public:
  /// Records a step: per module its displacement and environment force (owned all-dof maps),
  /// and the total mechanical energy T + U of the system. A non-finite energy or work stops the
  /// run (RunError) before anything is recorded; \p where, if given, names the place of the
  /// blow-up in that message (e.g. largestWorkDof()).
  /// \p dissipated is the energy dissipated so far (friction work, energy released by breaks):
  /// it has left T + U, so the balance is T + U + D - W_ext.
  /// \p damping, if not empty, holds one damping force G per module (or null for none).
  void update(const std::vector<RCP<const Vector>>& q, const std::vector<RCP<const Vector>>& F,
              double mechanical, const std::function<std::string()>& where = {}, double dissipated = 0.0,
              const std::vector<RCP<const Vector>>& damping = {});
  /// Records a step whose external work \p externalWork is accumulated elsewhere (ExternalWork,
  /// which needs no field evaluation per step): the same checks and balance as update(), without
  /// a damping force. Steps need not be consecutive (the observers record the written ones).
  void record(double externalWork, double mechanical, const std::function<std::string()>& where = {},
              double dissipated = 0.0);
  /// Its accumulated values into records \p name.* (on every rank; they are the same on all).
  void save(Checkpoint& checkpoint, const std::string& name) const;
  /// Continues a balance saved by save() at the step whose displacements, environment forces and
  /// damping forces are \p q, \p F and \p damping (the next update() adds the work of the step
  /// after it).
  void resume(const Checkpoint& checkpoint, const std::string& name, const std::vector<RCP<const Vector>>& q,
              const std::vector<RCP<const Vector>>& F, const std::vector<RCP<const Vector>>& damping = {});
  /// The system itself changed between two records (a DE window that grew, docs/adaptivity.md):
  /// its T + U + D jumped by \p change without any work done on it. The jump is counted apart,
  /// E_x += change, so that T + U + D + W_damp - W_ext - E_x stays what it was; the next
  /// update() integrates from \p q, \p F and \p damping, the changed system's vectors.
  void exchange(double change, const std::vector<RCP<const Vector>>& q, const std::vector<RCP<const Vector>>& F,
                const std::vector<RCP<const Vector>>& damping = {});
  /// E_x: the sum of the jumps exchange() counted.
  double exchanged() const { return exchanged_; }
  double externalWork() const { return work_; }
  /// W_damp: the work of the damping forces so far (energy they removed, >= 0 for a damping).
  double dampingWork() const { return dampingWork_; }
  /// T + U + D + W_damp - W_ext - E_x of the last step.
  double total() const { return total_; }
  /// Largest |total - total_0| seen, relative to the largest |T + U| seen (D not included).
  double maxRelativeError() const;

 private:
  /// sum over modules of 1/2 (F_m + last_m) . (q_m - lastQ_m) (null forces count as zero).
  double trapezoid(const std::vector<RCP<const Vector>>& q, const std::vector<RCP<const Vector>>& F,
                   const std::vector<RCP<const Vector>>& last) const;
  /// RunError (naming \p where) unless \p mechanical is finite.
  static void checkMechanical(double mechanical, const std::function<std::string()>& where);
  /// The step's W_ext and W_damp become \p work and \p dampingWork (RunError if either is not
  /// finite) and the balance is updated.
  void accept(double work, double dampingWork, double mechanical, double dissipated, const std::function<std::string()>& where);
  std::vector<RCP<const Vector>> lastQ_, lastF_, lastDamping_;
  double dampingWork_ = 0.0, exchanged_ = 0.0;
  double work_ = 0.0, total_ = 0.0, total0_ = 0.0, maxError_ = 0.0, maxMechanical_ = 0.0;
  bool first_ = true;
};

}  // namespace grainbridge::io
