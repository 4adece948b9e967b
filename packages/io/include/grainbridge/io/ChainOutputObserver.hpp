#pragma once
/// \file ChainOutputObserver.hpp
/// \brief Writes the point table and the energy balance of a chain module while a solver runs.

#include <memory>
#include <optional>
#include <string>
#include <vector>


#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/io/BodyTable.hpp"
#include "grainbridge/io/CellFailureTable.hpp"
#include "grainbridge/io/EnergyBalance.hpp"
#include "grainbridge/io/ExternalWork.hpp"
#include "grainbridge/io/ModuleOutput.hpp"
#include "grainbridge/io/OutputFile.hpp"
#include "grainbridge/io/OutputSchedule.hpp"
#include "grainbridge/io/ResumableOutput.hpp"
#include "grainbridge/io/SecondOrderObserver.hpp"

namespace grainbridge::io {

/// \brief Piro observer of one module.
///
/// Every observed step updates the external work by the trapezoidal rule,
///   W_ext += 1/2 (F_n + F_{n+1}) . (q_{n+1} - q_n),
/// with F the force the surroundings apply: f_ext on free dofs, the reaction M a + f_int on
/// prescribed dofs (ExternalWork: from the conditions alone, O(loaded + held dofs) per step).
/// The model's fields and energies are evaluated only at the steps written (every Output Interval
/// steps and the last one, at finish()) and, while a held dof moves, at the steps whose
/// reactions enter W_ext; the balance (and its maxRelativeEnergyError()) is that of those steps.
/// Every Output Interval steps (and at the end, see finish()) rank 0 appends
///  - to the point table: step,time,id,x0,<displacements>,<internal forces>,role
///    (role: prescribed if any dof of the point is prescribed, else free);
///  - to energy.csv: step,time,kinetic,potential,external_work,total (total = T + U - W_ext,
///    constant for a conservative integrator); a kernel with dissipation variables (breakable
///    bonds) adds one column per variable (friction_work, break_energy) and failed_<cells>
///    (failed_bonds), and total = T + U + D - W_ext with D their sum;
///  - with a failure variable, every step's newly failed cells to CellFailureTable
///    (bond_failures.csv);
///  - for every striking body of the points (PointDescription::bodies: the DE striker), its
///    record at the same steps to BodyTable (striker.csv);
///  - with \p vtk, the same steps as VTK files (VtkPointSetWriter): `<table name>.pvd` and
///    `vtk/<table name>_NNNNNN.vtu`.
/// A file that rank 0 cannot write throws RunError naming it on every rank (onRankZero()), so
/// the run stops on all ranks together.
class ChainOutputObserver : public SecondOrderObserver, public ResumableOutput {
 public:
  /// The tables and files are named after the module's points (PhysicsModule::points()).
  ChainOutputObserver(Teuchos::RCP<const PhysicsModule> model, const std::string& directory,
                      int interval, bool vtk = false);

  /// Collective: writes the last observed step if the interval skipped it, and flushes the files; \p
  /// stopMessage is empty for a completed run, else why it stopped (see PointSetWriter::finish()).
  void finish(const std::string& stopMessage = {});

  /// The time of the run's last step (the solver's Final Time): that step is evaluated as it is
  /// observed. Without it (the default) the last step is evaluated at finish() from its kept
  /// copy. Every state that is not evaluated is copied either way, so that a run that fails
  /// within a step writes its last good state at finish(), unless the solver hands that state over
  /// (takeLastGoodFromSolver()).
  void setFinalTime(double t) { schedule_.setFinalTime(t); }
  /// Evaluates (and checks the energies of) every step, as before issue 16: for a run expected to
  /// blow up (an unstable time step the scene allows), so that it stops at the first non-finite
  /// energy, not at the next written step.
  void setEvaluateEveryStep(bool every) { schedule_.setEvaluateEveryStep(every); }

  void prepareStop(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                   const Thyra::VectorBase<double>& xDotDot, double t) override;
  void takeLastGoodFromSolver() override { schedule_.setCopiesSkipped(false); }
  void evaluateLastGood(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                        const Thyra::VectorBase<double>& xDotDot, double t) override;
  void saveCheckpoint(Checkpoint& checkpoint) const override;
  void resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
              const Thyra::VectorBase<double>& xDotDot, double t) override;

  long long stepsObserved() const { return step_ + 1; }
  const ChainEnergies& lastEnergies() const { return last_.energies; }
  double externalWork() const { return balance_.externalWork(); }
  /// Largest |T + U - W_ext - (T + U - W_ext)_0| seen, relative to max(T + U) seen.
  double maxRelativeEnergyError() const { return balance_.maxRelativeError(); }

 private:
  void observeState(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override;
  void write(const ChainFields& f, double t);
  /// The balance at an evaluated state whose W_ext is \p externalWork (RunError if non-finite).
  void recordBalance(const ChainFields& f, double externalWork);
  /// Collective: evaluates the last observed state, not evaluated when observed, into last_ and
  /// the balance (its W_ext is already accumulated).
  void evaluateLast(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t);

  Teuchos::RCP<const PhysicsModule> model_;
  OutputSchedule schedule_;
  std::string directory_;
  ModuleOutput points_;
  OutputFile energy_;
  EnergyBalance balance_;
  /// The balance as it stood before prepareStop() recorded the stop's state (a step the schedule
  /// does not evaluate): what a checkpoint of that stop saves, so that the continued run's
  /// maxima are the uninterrupted run's.
  std::optional<EnergyBalance> resumeBalance_;
  ExternalWork work_;
  std::unique_ptr<CellFailureTable> failures_;  ///< null unless the cells can fail
  std::vector<std::unique_ptr<BodyTable>> bodies_;  ///< one per PointDescription::Body
  long long step_ = -1, lastWritten_ = -1;
  /// last_ = \p f, without its vectors if it is the last written state.
  void keepLast(ChainFields f);
  ChainFields last_;  ///< the fields of the last evaluated state (energies only once it is written)
};

}  // namespace grainbridge::io
