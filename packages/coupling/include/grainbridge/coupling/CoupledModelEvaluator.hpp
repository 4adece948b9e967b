#pragma once
/// \file CoupledModelEvaluator.hpp
/// \brief The DE chain and the micropolar continuum coupled over an overlap, as one
/// Thyra::ModelEvaluator (seed eqs. 23-29).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <Thyra_StateFuncModelEvaluatorBase.hpp>

#include "grainbridge/core/BlockStructuredModel.hpp"
#include "grainbridge/core/BranchingResidual.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/core/IntegratorEnergyAccount.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/SaddlePointModel.hpp"
#include "grainbridge/core/StiffeningModel.hpp"
#include "grainbridge/core/TopologyChange.hpp"
#include "grainbridge/coupling/ContinuumSide.hpp"
#include "grainbridge/coupling/CouplingStrategy.hpp"
#include "grainbridge/coupling/FineScaleDamping.hpp"

namespace grainbridge::coupling {

/// \brief Monolithic model of the coupled system.
///
/// Unknowns x = [Q; D; Lambda]: the free particle dofs, the free node dofs and (Arlequin with
/// Lagrange multipliers) the multipliers, on one Tpetra map whose blocks are contiguous on each
/// rank (blocks()). Every dof of both modules is an affine function of x,
///
///   q = B_Q x + b_Q(t),   d = B_D x + b_D(t),
///
/// with B made of identities (free dofs), the bridging-scale projection (driven nodes, d-hat =
/// P q), the ghost interpolation (ghost particles, q-hat = N d, eqs. 25-27, composed with P where
/// a ghost sees a driven node) and zeros (dofs of Displacement conditions, whose values
/// lambda g(t) make up b). The coupled energy is the weighted sum of the module energies
/// (eqs. 28-29, WeightedCellKernel), so Lagrange's equations give
///
///   f(x'', x) = B_Q^T r_Q(q'', q) + B_D^T r_D(d'', d) [+ C^T S (C z + c) | + C^T S Lambda],
///   r = M a + f_int - lambda f_ext   (each module's weighted residual on all of its dofs),
///   W = B_Q^T (c_a M_Q + beta K_Q) B_Q + B_D^T (c_a M_D + beta K_D) B_D [+ beta C^T S C | KKT],
///
/// With Coupling -> Handshake Damping (FineScaleDamping) the particle residual gains the
/// fine-scale damping force K_d q' (q' = B_Q x' + b_Q') and W gains alpha B_Q^T K_d B_Q.
///
/// exact and symmetric (docs/theory/coupling.md).
///
/// Coupling -> Continuum Side (ContinuumSide) orients the layout: Right (the seed's Fig. 4) or Left
/// (its mirror image). A striking body among the particle module's points (PointDescription::
/// bodies: the DE striker, point N, approaching along -x) is coupled as a point of B^DE: it and the
/// point it strikes must be free points of weight 1 that drive no node, so that their contact and
/// its critical-step bound (stiffeningSquaredFrequency()) are those of the DE module alone; a
/// body that approaches from the continuum's side (the striker with Continuum Side = Right) is
/// refused. The modules' initial velocities (the striker's -v0) are the nominal x'.
///
/// The coupled model is handed the two modules
/// (PhysicsModule, built by moduleRegistry()) and works with each through PhysicsModule::withKernel():
/// the same module with every dof free and its kernel weighted by the strategy.
class CoupledModelEvaluator : public Thyra::StateFuncModelEvaluatorBase<double>,
                              public UnknownDescription,
                              public HistoryDependentModel,
                              public BlockStructuredModel,
                              public SaddlePointModel,
                              public IntegratorEnergyAccount,
                              public StiffeningModel,
                              public BranchingResidual {
 public:
  /// The two modules a coupling joins: the particles (whose ghosts the continuum drives) and the
  /// continuum.
  struct Modules {
    RCP<const PhysicsModule> particles, continuum;
  };
  /// The scene sublists (moduleRegistry() names) of the two modules: "Discrete Elements" and
  /// "Micropolar Continuum".
  static const std::string& particleModuleName();
  static const std::string& continuumModuleName();
  /// Validates \p coupling and builds both modules with moduleRegistry(): the particles from
  /// \p deList, the continuum from \p feList with its material calibrated against the chain
  /// (Coupling -> Continuum Calibration, ContinuumCalibration::calibrate()).
  static Modules buildModules(Teuchos::ParameterList& deList, Teuchos::ParameterList& feList,
                              Teuchos::ParameterList& coupling, const RCP<const Comm>& comm);

  /// Couples \p modules as \p coupling (the scene's Coupling list, validated here) says; the
  /// modules are distributed over the same communicator.
  CoupledModelEvaluator(const Modules& modules, Teuchos::ParameterList& coupling);
  /// The same with the modules of buildModules().
  CoupledModelEvaluator(Teuchos::ParameterList& deList, Teuchos::ParameterList& feList,
                        Teuchos::ParameterList& coupling, const RCP<const Comm>& comm);
  /// The valid parameters of the Coupling list.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  /// \name Thyra::ModelEvaluator
  //@{
  RCP<const Thyra::VectorSpaceBase<double>> get_x_space() const override { return xSpace_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_f_space() const override { return xSpace_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_p_space(int l) const override;
  RCP<const Teuchos::Array<std::string>> get_p_names(int l) const override;
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override { return nominal_; }
  Thyra::ModelEvaluatorBase::InArgs<double> createInArgs() const override;
  RCP<Thyra::LinearOpBase<double>> create_W_op() const override;
  void reportFinalPoint(const Thyra::ModelEvaluatorBase::InArgs<double>&, bool) override {}
  //@}

  /// One module's state on its free-dof map (the unknowns of the module's own model):
  /// displacement, velocity, acceleration.
  struct ModuleState {
    RCP<Vector> q, v, a;
  };
  /// The states of both modules for the coupled state (x, x', x'') at t (null: zero).
  void moduleStates(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>* xDot,
                    const Thyra::VectorBase<double>* xDotDot, double t, double loadFactor,
                    ModuleState& particles, ModuleState& nodes) const;
  /// The displacements alone (load factor 1) into \p q and \p d, on the modules' free-dof maps:
  /// what moduleStates() gives as particles.q and nodes.q, without allocating.
  void moduleDisplacements(const Thyra::VectorBase<double>& x, double t, Vector& q, Vector& d) const;

  /// x of the module states \p q (particles) and \p d (nodes), on the modules' all-dof maps:
  /// the values of the free dofs, multipliers 0 (the inverse of moduleStates() on states that
  /// satisfy the coupling).
  void restrictToUnknowns(const Vector& q, const Vector& d, Thyra::VectorBase<double>& x) const;

  /// Energy stored in the penalty constraint, 1/2 s |C z + c|^2 (0 for other enforcements).
  double constraintEnergy(const Thyra::VectorBase<double>& x, double t, double loadFactor) const;

  /// The weighted modules (every dof free): their evaluateFields() gives the point fields.
  const MechanicsModelEvaluator& particleModule() const { return *de_.model; }
  const MechanicsModelEvaluator& continuumModule() const { return *fe_.model; }
  /// Per point: "free", "prescribed" (a Displacement condition or, for nodes, driven by the
  /// particles) or "ghost" (particles driven by the continuum).
  const std::vector<std::string>& particleRoles() const { return de_.roles; }
  const std::vector<std::string>& nodeRoles() const { return fe_.roles; }
  /// The scene's conditions of each module, Displacement and Force (the weighted modules carry
  /// the Force ones only): what does work on the coupled system (io::ExternalWork).
  const BoundaryConditionSet& particleConditions() const { return de_.conditions; }
  const BoundaryConditionSet& nodeConditions() const { return fe_.conditions; }
  /// Is owned all-dof \p lid of the module held by a Displacement condition (reactions)?
  bool particleDofHeld(LO lid) const { return de_.held[static_cast<size_t>(lid)] != nullptr; }
  bool nodeDofHeld(LO lid) const { return fe_.held[static_cast<size_t>(lid)] != nullptr; }

  /// Local indices of x in each block: 0 particles Q, 1 nodes D (and 2 multipliers, if any).
  std::vector<std::vector<LO>> blocks() const;
  /// The blocks Q and D of blocks(), each with a CoupledBlockModel that evaluates only the
  /// modules its rows depend on: module m is needed by block b iff B_m has a column in b (the
  /// particles' rows see the continuum through driven nodes, P in B_D; the nodes' rows see the
  /// particles through ghosts, N in B_Q); the constraint terms are always evaluated. InputError
  /// with Lagrange multipliers (their diagonal block is zero). Refers to this model.
  std::vector<Block> blockPartition() override;
  /// blockPartition() that keeps the multipliers (Arlequin, Lagrange Multipliers) as block 2,
  /// whose model evaluates the constraint only: Q then evaluates the DE module and D the FE
  /// module (the multi-time-step stepper, docs/theory/coupling.md section 10).
  std::vector<Block> blocksWithMultipliers() override;
  /// IntegratorEnergyAccount: the interface dissipation a multi-time-step stepper reports.
  void setIntegratorDissipation(double energy) override { integratorDissipation_ = energy; }
  double integratorDissipation() const override { return integratorDissipation_; }
  /// StiffeningModel: the modules' bounds (the DE striker's contact), which hold because its
  /// points are free, of weight 1 and drive nothing (checked when the model is built).
  double stiffeningSquaredFrequency() const override;

  /// \name BranchingResidual: the modules' jumps, B^T (f^- - f^+) of each (q = B x + b)
  //@{
  bool lastEvaluationBranched() const override;
  void residualJump(Thyra::VectorBase<double>& jump) const override;
  //@}
  /// The orientation of the layout (Coupling -> Continuum Side).
  const ContinuumSide& continuumSide() const { return side_; }
  /// evalModel with only the modules marked in \p modules ({particles, continuum}) evaluated:
  /// f and W then hold B_m^T r_m and B_m^T W_m B_m of those modules (and the constraint terms).
  void evaluateModules(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                       const Thyra::ModelEvaluatorBase::OutArgs<double>& out, std::array<bool, 2> modules) const;
  const std::string& strategyName() const { return strategyName_; }
  long long numFreeParticleDofs() const { return nQ_; }
  long long numFreeNodeDofs() const { return nD_; }
  long long numMultipliers() const { return nL_; }
  /// The Lagrange multipliers (SaddlePointModel).
  GO numberOfConstraintUnknowns() const override { return nL_; }
  std::string constraintUnknowns() const override;
  const CouplingLayout& layout() const { return layout_; }
  /// The handshake damping (null without one).
  const FineScaleDamping* handshakeDamping() const { return damping_.get(); }
  /// The power v^T K_d v the handshake damping dissipates at particle velocities \p v (DE
  /// all-dof map; 0 without damping); \p force, if given, receives g = K_d v.
  double dampingPower(const Vector& v, Vector* force = nullptr) const;
  /// The module dof (or the multiplier) that the owned unknown \p xGid is.
  std::string describeOwnedUnknown(GO xGid) const override;

  /// Commits / restores the history of both modules (HistoryDependentModel).
  void commitState() override;
  void restoreState() override;
  /// Collective: the committed and trial histories of \p from's modules moved onto this model's
  /// (MechanicsModelEvaluator::takeHistory), the particles' cells by the point map \p particles,
  /// the nodes' by \p nodes: the model of another window continues \p from's run
  /// (WindowRefinement).
  void takeHistory(const CoupledModelEvaluator& from, const TopologyChange& particles, const TopologyChange& nodes);
  /// Both modules' histories, as NAME.particles and NAME.continuum.
  void saveHistory(Checkpoint& checkpoint, const std::string& name) const override;
  void loadHistory(const Checkpoint& checkpoint, const std::string& name) override;

 private:
  Thyra::ModelEvaluatorBase::OutArgs<double> createOutArgsImpl() const override;
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& inArgs,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& outArgs) const override;

  struct Module {
    RCP<MechanicsModelEvaluator> model;  ///< weighted, every dof free
    /// Per owned all-dof: the function g(t) of its Displacement condition (null if none).
    std::vector<std::shared_ptr<const TimeFunction>> held;
    std::vector<std::string> roles;                 ///< per point (all points)
    RCP<CrsMatrix> B;                               ///< module dofs <- x
    RCP<CrsMatrix> Bt;                              ///< B^T, formed once
    BoundaryConditionSet conditions;                ///< the module's own (all kinds)
  };
  /// b^(k)(t) of both modules: the prescribed values (k = 0), rates (1), accelerations (2).
  void prescribedValues(double t, double lambda, int derivative, Vector& bQ, Vector& bD) const;
  /// gap = C_DE q + C_FE d on the constraint map (Arlequin).
  void constraintGap(const Vector& q, const Vector& d, Vector& gap) const;
  /// z = B x + b for both modules (x null: zero).
  void affineStates(const Vector* x, double t, double lambda, int derivative, Vector& q,
                    Vector& d) const;
  void buildMaps(const RCP<const Comm>& comm);
  void buildOperators();
  void buildJacobianGraph();
  /// InputError unless every striking body of \p particles approaches from the particles' side
  /// (before the layout: on the other side it would lie in the continuum).
  void requireBodiesOnParticleSide(const PhysicsModule& particles, const CoupledGeometry& g) const;
  /// InputError unless every striking body and the point it strikes are free, of weight 1 and
  /// read by no driven node (after the layout).
  void requireBodiesInParticleRegion(const PhysicsModule& particles) const;
  /// The modules' nominal velocities as x' of the unknowns (null if all are zero).
  RCP<Thyra::VectorBase<double>> initialRates(const PhysicsModule& particles, const PhysicsModule& continuum) const;
  /// Per component (x, y, rotation): the largest diagonal entry of the DE stiffness.
  std::array<double, kDofsPerPoint> stiffnessScales() const;

  Module de_, fe_;
  /// (module dof, x id) of the free dofs, from buildMaps() to buildOperators().
  std::vector<std::pair<GO, GO>> deIdentity_, feIdentity_;
  CouplingLayout layout_;
  std::string strategyName_;
  ContinuumSide side_;
  long long nQ_ = 0, nD_ = 0, nL_ = 0;
  LO localQ_ = 0, localD_ = 0, localL_ = 0;
  RCP<const Map> xMap_, lambdaMap_;
  RCP<const Thyra::VectorSpaceBase<double>> xSpace_, pSpace_;
  RCP<CrsMatrix> CB_;          ///< C B on x (rows: constraints); null without constraints
  RCP<CrsMatrix> constraintJacobian_;  ///< (C B)^T S (C B) (penalty) or the KKT blocks [0, (S C B)^T; S C B, 0]
  RCP<Vector> constraintScale_;  ///< S per constraint row: penalty stiffness or multiplier scaling
  RCP<const CrsGraph> graph_;
  std::shared_ptr<const FineScaleDamping> damping_;  ///< the handshake damping (null: none)
  RCP<CrsMatrix> dampingJacobian_;                    ///< B_Q^T K_d B_Q (times alpha in W)
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
  double integratorDissipation_ = 0.0;
  /// The blocks Q, D (and, if \p multipliers, the multiplier block) with their models.
  std::vector<Block> partition(bool multipliers);
};

}  // namespace grainbridge::coupling
