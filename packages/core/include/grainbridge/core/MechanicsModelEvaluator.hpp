#pragma once
/// \file MechanicsModelEvaluator.hpp
/// \brief The Thyra::ModelEvaluator of a chain module: residual of the semi-discrete equations of
/// motion on the free dofs and their Jacobian.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Thyra_StateFuncModelEvaluatorBase.hpp>

#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/BranchingResidual.hpp"
#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/core/CellState.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/DofSplit.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/core/LumpedMass.hpp"
#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/PointDescription.hpp"
#include "grainbridge/core/TopologyChange.hpp"
#include "grainbridge/core/UnknownDescription.hpp"

namespace grainbridge {

/// \brief Model evaluator of one chain module (DE chain or micropolar FE).
///
/// Unknowns x are the free dofs Q (or D); prescribed dofs Q-hat come from the Displacement
/// conditions. With lambda the load factor (parameter 0, "Load Factor", nominal 1):
///
///   f(x'', x, t, lambda) = M_ff x'' + M_fp qhat''(t) + f_int,f(x, qhat(t)) - lambda f_ext,f(t),
///   qhat(t) = lambda g(t),
///
/// the free rows of seed eq. (2) / (20). W = W_x_dot_dot_coeff * M_ff + beta * K_ff with
/// K = d f_int / dq (alpha multiplies a damping matrix; the elastic modules have none).
/// Responses: g0 = [kinetic, potential] energy (kinetic needs x_dot), g1 = resultant reaction
/// [R_x, R_y, R_rotation] summed over the prescribed dofs.
/// Vectors and maps are Tpetra, distributed as the ChainTopology says.
///
/// *History.* If the kernel declares history variables (CellKernel::historySize() > 0), the model
/// holds a CellState for the cells this rank evaluates (owned cells and the cell straddling the
/// boundary with the previous rank). Every evaluation (evalModel with any outputs, and
/// evaluateFields) computes the trial history from the committed one and overwrites it;
/// commitState() and restoreState() (HistoryDependentModel) copy trial -> committed and
/// committed -> trial. Without history there is no CellState, the assembly loop is the stateless
/// one and commitState() / restoreState() do nothing. docs/architecture-state.md.
///
/// It is the PhysicsModule of every module assembled from a CellKernel: positions and masses
/// come from the kernel, the dof maps from the ChainTopology, the point names from the
/// PointDescription the module gives.
class MechanicsModelEvaluator : public PhysicsModule, public LumpedMass, public BranchingResidual {
 public:
  /// \param points what the outputs call the points and how they draw them; by default the
  /// kernel's point word in the plural, components x, y, rotation, vertices.
  MechanicsModelEvaluator(const RCP<const ChainTopology>& topology,
                          std::shared_ptr<const CellKernel> kernel,
                          const BoundaryConditionSet& conditions, std::string moduleName,
                          PointDescription points = {});

  /// \name Thyra::ModelEvaluator
  //@{
  RCP<const Thyra::VectorSpaceBase<double>> get_x_space() const override { return xSpace_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_f_space() const override { return xSpace_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_p_space(int l) const override;
  RCP<const Teuchos::Array<std::string>> get_p_names(int l) const override;
  RCP<const Thyra::VectorSpaceBase<double>> get_g_space(int j) const override;
  Teuchos::ArrayView<const std::string> get_g_names(int j) const override;
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override { return nominal_; }
  Thyra::ModelEvaluatorBase::InArgs<double> createInArgs() const override;
  /// A matrix on the graph of W: every free dof couples to the free dofs of the points it
  /// shares a cell with. The graph is built by the first call (collective, as every
  /// create_W_op is), so that a run that never forms W (explicit, lumped mass) holds none.
  RCP<Thyra::LinearOpBase<double>> create_W_op() const override;
  void reportFinalPoint(const Thyra::ModelEvaluatorBase::InArgs<double>&, bool) override {}
  //@}

  /// Sets the nominal state (the initial guess of a static solve, the initial condition of a
  /// transient one). Null vectors leave the entry as it is.
  void setNominalState(const RCP<const Thyra::VectorBase<double>>& x,
                       const RCP<const Thyra::VectorBase<double>>& xDot);

  /// \brief The model of the same chain (topology, kernel, module name) with other boundary
  /// conditions: a new free / prescribed split, so new maps, W graph, vectors and mass rows
  /// (a role change of points during a run, docs/architecture-state.md "Changing the layout
  /// during a run"). The cells do not change, so the history (committed and trial) is copied
  /// as it is. The nominal state is the rest state; StateTransfer maps a state onto the new
  /// free dofs.
  RCP<MechanicsModelEvaluator> withConditions(const BoundaryConditionSet& newConditions) const;
  /// \brief The model of a changed chain: points added or removed as \p change says (global
  /// ids old -> new), the cells following them, on the same communicator and the contiguous
  /// partition of the new point count (ChainTopology), so points and cells may move between
  /// ranks. \p kernel is the physics of the new layout (positions, masses and cell laws by new
  /// id; for a chain grown at its end, the kernel of the longer chain), \p conditions its
  /// boundary conditions (TopologyChange::mapConditions moves the old ones) and \p points its
  /// description (default: the kernel's). Maps, W graph, work vectors and masses are built for
  /// the new layout; the history of the kept cells (committed and trial) is moved by global
  /// cell id (TopologyTransfer::history: a Tpetra Import), new cells start from the kernel's
  /// initial history, removed cells' history is dropped. The nominal state is the rest state;
  /// TopologyTransfer::transfer maps x, x', x'' onto the new free dofs.
  /// docs/architecture-state.md "Changing the layout during a run".
  RCP<MechanicsModelEvaluator> withTopology(const TopologyChange& change,
                                            std::shared_ptr<const CellKernel> kernel,
                                            const BoundaryConditionSet& conditions,
                                            PointDescription points = {}) const;
  /// Collective: the committed and trial history of \p from's cells that \p change keeps, moved
  /// by cell id onto this model's cells (TopologyTransfer::history()); new cells keep their
  /// initial history. Nothing for a model without history. withTopology() does this; a model of
  /// the new layout built otherwise (a coupled model rebuilt from its scene lists) calls it.
  void takeHistory(const MechanicsModelEvaluator& from, const TopologyChange& change);
  /// PhysicsModule::withKernel: a new model (rest nominal state, initial history of \p kernel).
  RCP<MechanicsModelEvaluator> withKernel(std::shared_ptr<const CellKernel> kernel,
                                          const BoundaryConditionSet& conditions) const override;

  /// all = [free; lambda g^(derivative)(t)] on the owned all-dof map: the free dofs from
  /// \p free (zero if null), the prescribed ones from their Displacement conditions
  /// (derivative 0, 1, 2: value, rate, acceleration). Local, no communication.
  void allDofValues(const Thyra::VectorBase<double>* free, double t, double lambda, int derivative,
                    Vector& all) const;

  /// Fields and energies of the state (x, x', x'') at time t, for observers. Null x' or x''
  /// count as zero for the free dofs. With history, the energies also hold the dissipated
  /// energies and the failed cells of the trial history this evaluation computed. If a stepper
  /// asked for residualJump() at the state of time t (the state just stepped to), the fields
  /// carry that jump (ChainFields::internalJump).
  void evaluateFieldsInto(ChainFields& fields, const Thyra::VectorBase<double>& x,
                          const Thyra::VectorBase<double>* xDot, const Thyra::VectorBase<double>* xDotDot, double t,
                          double loadFactor = 1.0) const override;

  /// \name PhysicsModule
  //@{
  const ChainTopology& topology() const override { return *topology_; }
  const RCP<const ChainTopology>& topologyPointer() const { return topology_; }
  const DofSplit& dofSplit() const override { return *split_; }
  const std::shared_ptr<const CellKernel>& kernelPointer() const override { return kernel_; }
  /// The module's boundary conditions (Displacement and Force).
  const BoundaryConditionSet& conditions() const override { return conditions_; }
  const std::string& moduleName() const override { return moduleName_; }
  const PointDescription& points() const override { return points_; }
  /// kDofsPerPoint, the layout of ChainTopology.
  int dofsPerPoint() const override { return kDofsPerPoint; }
  long long numPoints() const override { return topology_->numPoints(); }
  /// The kernel's pointPosition() (a chain is one-dimensional: spatialDimension() is 1).
  void referencePosition(long long point, double* x) const override;
  /// The kernel's lumped pointMass() plus, per component, the point's row sums over the same
  /// component's columns of the consistent masses of its cells (the row-sum lumping).
  void pointMass(long long point, double* m) const override;
  std::vector<std::string> pointRoles() const override;
  /// "<module>: dof <component> of <particle|node> <index>" for the owned free dof \p xGid.
  std::string describeOwnedUnknown(GO xGid) const override;
  /// The same words for the owned all-dof \p allDofGid.
  std::string describeDof(GO allDofGid) const override;
  //@}

  /// \name LumpedMass
  //@{
  /// True unless the kernel has a consistent cell mass (CellKernel::hasCellMass()).
  bool hasLumpedMass() const override { return !kernel_->hasCellMass(); }
  /// The kernel's pointMass() of every owned free dof.
  void lumpedMass(Thyra::VectorBase<double>& m) const override;
  //@}

  /// \name BranchingResidual
  //@{
  /// Did a cell of any rank change branch (its failure variable) in the last evaluation?
  bool lastEvaluationBranched() const override { return branchedAnywhere_; }
  /// The free rows of f^- - f^+ of the cells this rank evaluated that changed branch, at the
  /// state of the last evaluation (the overlap work vector): CellKernel::committedBranchGradient
  /// less the trial response, on this rank's owned points. Local, no communication.
  void residualJump(Thyra::VectorBase<double>& jump) const override;
  //@}

  /// \name History variables (HistoryDependentModel)
  //@{
  /// The trial history of the last evaluation becomes the committed one (no-op without history).
  void commitState() override;
  /// The trial history is reset to the committed one (no-op without history).
  void restoreState() override;
  /// The committed history by cell id: records NAME.cells.ids / .values, and NAME.variables
  /// (the variables' names, one per line, so a checkpoint of another law is refused).
  void saveHistory(Checkpoint& checkpoint, const std::string& name) const override;
  void loadHistory(const Checkpoint& checkpoint, const std::string& name) override;
  /// Does the kernel carry history variables?
  using PhysicsModule::hasHistory;
  /// The history of the cells this rank evaluates; null for a stateless kernel.
  const CellState* cellState() const override { return state_.get(); }
  /// Bytes of history stored on this rank (0 for a stateless kernel).
  std::size_t historyBytes() const { return state_ ? state_->bytes() : 0; }
  //@}

 private:
  Thyra::ModelEvaluatorBase::OutArgs<double> createOutArgsImpl() const override;
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& inArgs,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& outArgs) const override;

  /// all = [free; lambda g^(derivative)(t)] on the owned all-dof map; returns the local index of
  /// the first non-finite entry of \p free (FirstNonFinite::kNone if none), found in the copy.
  LO assembleAllDofs(const Vector* free, double t, double lambda, int derivative, Vector& all) const;
  /// f_int on owned dofs (and the energy of owned cells); optionally adds beta*K + coeff*M
  /// into the free-dof matrix W. Returns this rank's cell failure (a RunError's text, empty if
  /// none); the caller agrees on it over the ranks (throwIfAnyFailed), so that an evaluation
  /// makes one reduction for all its checks. With \p skipCells (this rank's state is not finite)
  /// no cell is evaluated, but the collective parts (import, energy sum) still take place.
  std::string assembleInternal(const Vector& qAll, Vector* fint, double* energy, CrsMatrix* W,
                               double beta, double massCoeff, bool skipCells = false) const;
  /// The residual-only assembly: CellKernel::internalForces over this rank's cells. The state is
  /// read from work_.overlapOwned (\p qAll is copied there unless it is that vector).
  std::string sweepInternalForces(const Vector& qAll, Vector& fint, bool skipCells) const;
  /// assembleInternal with (kHistory) or without the cell history: the test of whether the kernel
  /// has history is made once per assembly, not once per cell.
  template <bool kHistory>
  std::string assembleCells(const Vector& qAll, Vector* fint, double* energy, CrsMatrix* W, double beta,
                            double massCoeff, bool skipCells) const;
  /// Sums the dissipation variables and counts the failed cells of the trial history over the
  /// owned cells of all ranks, and lists the owned failed cells (nothing without history).
  void addHistoryTotals(ChainFields& fields) const;
  /// graph_, built on the first call. Collective.
  const RCP<const CrsGraph>& jacobianGraph() const;
  /// inertia = M a on owned dofs.
  void applyMass(const Vector& aAll, Vector& inertia) const;
  void assembleExternal(double t, double lambda, Vector& fext) const;
  /// What can stop an evaluation, in order of precedence (a non-finite state first: the cell
  /// failures and residual it causes are consequences).
  enum class Failure : int { Displacement = 0, Cell = 1, Residual = 2 };
  /// "<module>: non-finite <what> at dof <component> of <point> <index> (t = <t>)" for the owned
  /// free dof of local index \p freeLid.
  std::string nonFiniteMessage(const char* what, LO freeLid, double t) const;
  /// "<module> at t = <t>: <cellMessage>", or empty for an empty \p cellMessage.
  std::string cellFailure(const std::string& cellMessage, double t) const;
  /// Stops the run (RunError on every rank) if any rank failed: the failure of \p kind highest in
  /// precedence, of the lowest rank among those (its first bad dof is the chain's first). One
  /// integer reduction when nothing failed.
  /// The same reduction also agrees on whether any rank's evaluation changed a cell's branch
  /// (branched_ not empty), which lastEvaluationBranched() then tells.
  void throwIfAnyFailed(const std::string& localFailure, Failure kind) const;
  /// r += M x'' - f_ext (x'' of \p in, null: zero; seed eq. 2 / 20) and, with \p f, f = the free
  /// rows of r; returns the local index of f's first non-finite entry (FirstNonFinite::kNone).
  LO finishResidual(const Thyra::ModelEvaluatorBase::InArgs<double>& in, double t, double lambda, Vector& r,
                    Thyra::VectorBase<double>* f) const;
  /// g1 = the reactions, summed over the prescribed dofs of all ranks, from the all-dof residual.
  void writeReactions(const Vector& r, Thyra::VectorBase<double>& g1) const;
  /// All-dof global id of a locally owned free dof.
  GO allDofOfFree(GO freeGid) const;
  /// r += M a with a = [x''; lambda g''(t)].
  void addInertia(const Vector* xdd, double t, double lambda, Vector& r) const;

  RCP<const ChainTopology> topology_;
  std::shared_ptr<const CellKernel> kernel_;
  BoundaryConditionSet conditions_;
  std::string moduleName_;
  PointDescription points_;
  RCP<const DofSplit> split_;
  RCP<const Thyra::VectorSpaceBase<double>> xSpace_, pSpace_, g0Space_, g1Space_;
  /// The graph of W, built by the first create_W_op() (jacobianGraph()).
  mutable RCP<const CrsGraph> graph_;
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
  /// Per owned all-dof: the Displacement condition prescribing it (null if free).
  std::vector<const DofCondition*> prescribedBy_;
  /// (owned all-dof lid, condition) of every Force condition on an owned dof.
  std::vector<std::pair<LO, const DofCondition*>> loads_;
  std::vector<double> pointMass_;  ///< lumped mass of owned points, kDofsPerPoint each
  bool hasPrescribedDofs_ = false;  ///< does this rank own a prescribed dof?
  /// Work vectors reused by every evaluation (no allocation per call).
  struct Work {
    RCP<Vector> q, force;  ///< owned all-dof map
    RCP<Vector> overlap;   ///< overlap all-dof map
    /// The owned dofs of overlap, in its storage (a view): the residual-only evaluation writes the
    /// state there and imports only the ghosts (ChainTopology::ghostImporter).
    RCP<Vector> overlapOwned;
    RCP<Vector> ghosts;               ///< ChainTopology::ghostDofMap
    std::vector<LO> ghostToOverlap;   ///< overlap local index of each ghost dof
  };
  Work work_;
  std::vector<std::string> g0Names_, g1Names_;
  /// History of the locally evaluated cells, null if the kernel has none. Evaluations are const
  /// (Thyra's evalModel) but write the trial state, the result of the last evaluation like the
  /// work vectors above; the committed state changes only in commitState().
  std::unique_ptr<CellState> state_;
  /// The cells this rank evaluated that changed branch in the last evaluation (BranchingResidual),
  /// and whether any rank had one.
  mutable std::vector<long long> branched_;
  mutable bool branchedAnywhere_ = false;
  mutable RCP<Vector> jump_;  ///< f^- - f^+ on the owned all-dof map, allocated at the first jump
  /// The time of the last evalModel, and of the state jump_ belongs to (NaN: none): the fields
  /// of that state carry the jump (ChainFields::internalJump).
  mutable double lastEvaluationTime_ = std::numeric_limits<double>::quiet_NaN();
  mutable double jumpTime_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace grainbridge
