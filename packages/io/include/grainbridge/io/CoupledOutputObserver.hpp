#pragma once
/// \file CoupledOutputObserver.hpp
/// \brief Writes both point tables and the energy balance of a coupled run.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>


#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/io/BodyTable.hpp"
#include "grainbridge/io/CellFailureTable.hpp"
#include "grainbridge/io/ExternalWork.hpp"
#include "grainbridge/io/ModuleOutput.hpp"
#include "grainbridge/io/OutputFile.hpp"
#include "grainbridge/io/ScheduledOutput.hpp"

namespace grainbridge::io {

/// \brief Piro observer of a coupled model.
///
/// Every Output Interval steps (and at the end, see finish()) rank 0 appends
///  - to particles.csv and nodes.csv: every particle and node (ghost particles with role ghost,
///    nodes driven by the particles or held by a condition with role prescribed);
///  - to energy.csv: step,time,kinetic,potential,external_work,total (the coupled system: the
///    weighted energies of both modules, eqs. 28-29, plus the penalty energy), then the parts
///    kinetic_de,potential_de,kinetic_fe,potential_fe (weighted), overlap_de,overlap_fe (the
///    weighted potential of the bonds and elements whose weight lies strictly between 0 and 1)
///    and constraint (the penalty energy), then damping_work (the energy the handshake damping has
///    removed, FineScaleDamping; 0 without it) and interface_dissipation (a multi-time-step
///    stepper's), then, for a module whose cells dissipate (breakable DE bonds), one column per
///    dissipation variable (friction_work, break_energy: the weighted shares, WeightedCellKernel)
///    and failed_<cells> (failed_bonds) for one whose cells fail; total includes every dissipated
///    energy: total = T + U + W_damp + D_interface + D - W_ext;
///  - with a module whose cells fail, every step's newly failed cells to CellFailureTable
///    (bond_failures.csv);
///  - for every striking body of the particle module (PointDescription::bodies: the DE striker,
///    Coupling -> Continuum Side = Left), its record at the written steps to BodyTable
///    (striker.csv), as ChainOutputObserver writes it;
///  - with \p vtk, the same steps as VTK files (VtkPointSetWriter): particles.pvd, nodes.pvd and
///    vtk/particles_NNNNNN.vtu, vtk/nodes_NNNNNN.vtu.
/// The external work counts the loads and the reactions of the dofs held by Displacement
/// conditions; the forces between the models are internal. As in ChainOutputObserver, the fields
/// and energies are evaluated only at the steps OutputSchedule names (written, last, a held dof
/// moving), W_ext of each module accumulated at every step by ExternalWork from the modules'
/// displacements alone; with the handshake damping every step is evaluated (its work needs the
/// damping force at every step). A file that rank 0 cannot write throws
/// RunError naming it on every rank (onRankZero()), so the run stops on all ranks together.
class CoupledOutputObserver : public ScheduledOutput {
 public:
  CoupledOutputObserver(Teuchos::RCP<const coupling::CoupledModelEvaluator> model,
                        const std::string& directory, int interval, bool vtk = false);

  /// Evaluates every step (a run expected to blow up); always so with the handshake damping.
  void setEvaluateEveryStep(bool every) { schedule_.setEvaluateEveryStep(every || model_->handshakeDamping()); }

  /// energy.csv gets a last column window_energy, E_x: the sum of the jumps of T + U + D at the
  /// changes of model (enterModel()), which total subtracts. For a run whose DE window can move;
  /// before the first step.
  void setWindowMoves(bool moves) { windowMoves_ = moves; }
  /// A DE window that grows (coupling::AdaptiveWindow, docs/adaptivity.md) replaces the coupled
  /// model between two steps. Collective: evaluates the last observed state (\p x, \p xDot,
  /// \p xDotDot at \p t) on the model being replaced; returns its T + U + D.
  double leaveModel(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t);
  /// Collective, after leaveModel(): every output continues with \p to's points (the tables and
  /// VTK series of both modules, the failure and striker tables), \p to is evaluated at the
  /// moved state, W_ext carries on from the moved state, and the jump of T + U + D from the
  /// replaced model's is counted apart (EnergyBalance::exchange). Returns \p to's T + U + D.
  double enterModel(Teuchos::RCP<const coupling::CoupledModelEvaluator> to, const Thyra::VectorBase<double>& x,
                    const Thyra::VectorBase<double>& xDot, const Thyra::VectorBase<double>& xDotDot, double t);
  /// E_x so far.
  double windowEnergy() const { return balance_.exchanged(); }

  void saveCheckpoint(Checkpoint& checkpoint) const override;
  void resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
              const Thyra::VectorBase<double>& xDotDot, double t) override;

  double kineticEnergy() const { return last_.kinetic; }
  double potentialEnergy() const { return last_.potential; }
  double dampingWork() const { return balance_.dampingWork(); }
  /// Energy dissipated by the modules' cells (friction, breaks) at the last step, and whether any
  /// module's cells dissipate at all.
  double cellDissipation() const { return last_.cellDissipation; }
  bool cellsDissipate() const;
  /// The energies of each module at the last step (their failedCells count broken DE bonds).
  const ChainEnergies& particleEnergies() const { return last_.particles.energies; }
  const ChainEnergies& nodeEnergies() const { return last_.nodes.energies; }

 private:
  void observeState(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override;
  struct Step {
    ChainFields particles, nodes;
    double kinetic = 0, potential = 0, constraint = 0;
    /// Energy the time integrator removed (a multi-time-step stepper's interface dissipation).
    double interfaceDissipation = 0;
    /// Energy the modules' cells dissipated (ChainEnergies::totalDissipated() of both).
    double cellDissipation = 0;
    std::vector<RCP<const Vector>> damping;  ///< handshake damping force per module (empty: none)
    RCP<const Vector> freeParticles, freeNodes;  ///< the modules' displacements on their free-dof maps
  };
  /// T + U + D of \p s (kinetic, potential, the cells' dissipation).
  static double mechanicalAndDissipated(const Step& s) { return s.kinetic + s.potential + s.cellDissipation; }
  /// Does a held dof of either module move between \p t0 and \p t1?
  bool heldDofMoves(double t0, double t1) const;
  /// Where the largest work of \p s is (for the message of a non-finite balance).
  std::function<std::string()> where(const Step& s) const;
  /// The balance at an evaluated state whose W_ext is \p externalWork (RunError if non-finite).
  void recordBalance(const Step& s, double externalWork);
  void evaluateLast(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override;
  void writeLast() override { write(last_, lastTime()); }
  void finishFiles(const std::string& stopMessage) override;
  /// The fields and energies of both modules at a state.
  Step evaluate(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                const Thyra::VectorBase<double>& xDotDot, double t) const;
  /// The environment force of each module (loads, and reactions of held dofs).
  std::vector<RCP<const Vector>> environmentForces(const Step& s) const;
  void write(const Step& s, double t);
  /// The names of the energy.csv columns after interface_dissipation (cells that dissipate or fail).
  std::vector<std::string> cellColumns() const;
  /// Weighted potential of the cells of a module whose weight (\p cellWeights, the layout's)
  /// is strictly between 0 and 1.
  static double overlapEnergy(const PhysicsModule& module, const std::vector<double>& cellWeights,
                              const Vector& q);

  Teuchos::RCP<const coupling::CoupledModelEvaluator> model_;
  std::string directory_;
  ModuleOutput particles_, nodes_;
  OutputFile energy_;
  /// W_ext of each module (not with the handshake damping); optional: a change of model builds
  /// them anew.
  std::optional<ExternalWork> particleWork_, nodeWork_;
  Vector qParticles_, qNodes_;            ///< the modules' displacements at a step not evaluated
  Step last_;
  double departing_ = 0.0;  ///< T + U + D of the model leaveModel() evaluated
  bool windowMoves_ = false;
  std::vector<std::unique_ptr<CellFailureTable>> failures_;  ///< one per module whose cells can fail
  std::vector<std::unique_ptr<BodyTable>> bodies_;          ///< one per striking body of the particles
};

}  // namespace grainbridge::io
