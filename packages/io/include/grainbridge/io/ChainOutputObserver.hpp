#pragma once
/// \file ChainOutputObserver.hpp
/// \brief Writes the point table and the energy balance of a chain module while a solver runs.

#include <memory>
#include <string>
#include <vector>


#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/io/BodyTable.hpp"
#include "grainbridge/io/CellFailureTable.hpp"
#include "grainbridge/io/ExternalWork.hpp"
#include "grainbridge/io/ModuleOutput.hpp"
#include "grainbridge/io/OutputFile.hpp"
#include "grainbridge/io/ScheduledOutput.hpp"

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
class ChainOutputObserver : public ScheduledOutput {
 public:
  /// The tables and files are named after the module's points (PhysicsModule::points()).
  ChainOutputObserver(Teuchos::RCP<const PhysicsModule> model, const std::string& directory,
                      int interval, bool vtk = false);

  /// Evaluates (and checks the energies of) every step, as before issue 16: for a run expected to
  /// blow up (an unstable time step the scene allows), so that it stops at the first non-finite
  /// energy, not at the next written step.
  void setEvaluateEveryStep(bool every) { schedule_.setEvaluateEveryStep(every); }

  void saveCheckpoint(Checkpoint& checkpoint) const override;
  void resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
              const Thyra::VectorBase<double>& xDotDot, double t) override;

  const ChainEnergies& lastEnergies() const { return last_.energies; }

 private:
  void observeState(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override;
  void write(const ChainFields& f, double t);
  /// The balance at an evaluated state whose W_ext is \p externalWork (RunError if non-finite).
  void recordBalance(const ChainFields& f, double externalWork);
  void evaluateLast(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override;
  void writeLast() override { write(last_, lastTime()); }
  void finishFiles(const std::string& stopMessage) override;

  Teuchos::RCP<const PhysicsModule> model_;
  std::string directory_;
  ModuleOutput points_;
  OutputFile energy_;
  ExternalWork work_;
  std::unique_ptr<CellFailureTable> failures_;  ///< null unless the cells can fail
  std::vector<std::unique_ptr<BodyTable>> bodies_;  ///< one per PointDescription::Body
  /// The fields of (x, x', x'') at \p t, evaluated into next_ (its vectors reused).
  ChainFields& evaluateNext(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                            const Thyra::VectorBase<double>& xDotDot, double t);
  /// next_ becomes last_; the vectors of a written state are kept for the next evaluation only.
  void keepLast();
  ChainFields last_;  ///< the fields of the last evaluated state (energies only once it is written)
  /// The fields being evaluated, and between evaluations the vectors they will reuse: last_ is
  /// untouched until a state is accepted, so a refused state leaves the last good one as it was.
  ChainFields next_;
};

}  // namespace grainbridge::io
