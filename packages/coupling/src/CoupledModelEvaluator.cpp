#include "grainbridge/coupling/CoupledModelEvaluator.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/coupling/AdaptiveWindow.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ModelArguments.hpp"
#include "grainbridge/core/ModuleRegistry.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/UsedParameters.hpp"
#include "grainbridge/coupling/ContinuumCalibration.hpp"
#include "grainbridge/coupling/CoupledBlockModel.hpp"
#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"
#include "grainbridge/coupling/EnergyPartition.hpp"
#include "grainbridge/coupling/FineScaleDamping.hpp"
#include "grainbridge/coupling/OverlapRegions.hpp"
#include "grainbridge/coupling/ArlequinCoupling.hpp"
#include "grainbridge/coupling/SparseOperators.hpp"
#include "grainbridge/coupling/WeightedCellKernel.hpp"

namespace grainbridge::coupling {
namespace {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
using MEB = Thyra::ModelEvaluatorBase;

RCP<const Thyra::VectorSpaceBase<double>> spaceOf(const RCP<const Map>& map) {
  return Thyra::createVectorSpace<double, LO, GO, Node>(map);
}

RCP<const Vector> tpetraOf(const Thyra::VectorBase<double>& v) {
  return Extract::getConstTpetraVector(Teuchos::rcpFromRef(v));
}

BoundaryConditionSet forcesOf(const BoundaryConditionSet& all) {
  BoundaryConditionSet forces;
  for (const auto& c : all.conditions())
    if (c.kind == DofCondition::Kind::Force) forces.add(c);
  return forces;
}

/// Sums s * (every owned row of \p A) into the matching entries of \p target (fill active,
/// static graph holding A's pattern).
void sumRowsInto(const CrsMatrix& A, double s, CrsMatrix& target) {
  const Map& rows = *A.getRowMap();
  Teuchos::Array<GO> cols(A.getNodeMaxNumRowEntries());
  Teuchos::Array<double> vals(A.getNodeMaxNumRowEntries());
  for (size_t i = 0; i < rows.getNodeNumElements(); ++i) {
    const GO g = rows.getGlobalElement(static_cast<LO>(i));
    size_t n = 0;
    A.getGlobalRowCopy(g, cols(), vals(), n);
    if (n == 0) continue;
    for (size_t k = 0; k < n; ++k) vals[k] *= s;
    target.sumIntoGlobalValues(g, cols(0, n), vals(0, n));
  }
}

}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> CoupledModelEvaluator::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Coupling"));
  const auto& strategies = couplingStrategyRegistry();
  Teuchos::setStringToIntegralParameter<int>(
      "Strategy", strategies.names().front(), "How the particles and the continuum are coupled",
      Teuchos::Array<std::string>(strategies.names())(), valid.get());
  ContinuumCalibration::addValidParameter(*valid);
  ContinuumSide::addValidParameter(*valid);
  FineScaleDamping::addValidParameters(*valid);
  // Validated by AdaptiveWindow (WindowGrowthRule) when the driver builds the run: an empty list,
  // the default, asks for no adaptive window.
  valid->sublist(AdaptiveWindow::listName(), false,
                 "An adaptive DE window: grows toward the continuum where its criterion holds (docs/adaptivity.md)")
      .disableRecursiveValidation();
  for (const auto& name : strategies.names())
    valid->setParametersNotAlreadySet(*strategies.at(name, "Strategy").validParameters());
  return valid;
}

const std::string& CoupledModelEvaluator::particleModuleName() {
  static const std::string name = "Discrete Elements";
  return name;
}

const std::string& CoupledModelEvaluator::continuumModuleName() {
  static const std::string name = "Micropolar Continuum";
  return name;
}

CoupledModelEvaluator::Modules CoupledModelEvaluator::buildModules(Teuchos::ParameterList& deList,
                                                                   Teuchos::ParameterList& feList,
                                                                   Teuchos::ParameterList& coupling,
                                                                   const RCP<const Comm>& comm) {
  validateAndSetDefaults(coupling, *getValidParameters());
  const ModuleRegistry& modules = moduleRegistry();
  Modules m;
  m.particles = modules.create(particleModuleName(), particleModuleName(), deList, comm);
  // The continuum's constants as the scene gives them, scaled, or homogenized from the chain
  // (docs/theory/calibration.md).
  Teuchos::ParameterList calibrated = ContinuumCalibration::calibrate(
      coupling.get<std::string>(ContinuumCalibration::parameterName()), deList, feList);
  m.continuum = modules.create(continuumModuleName(), continuumModuleName(), calibrated, comm);
  markUsedAs(calibrated, feList);  // what the module read of the copy, it read of the scene
  return m;
}

CoupledModelEvaluator::CoupledModelEvaluator(Teuchos::ParameterList& deList,
                                             Teuchos::ParameterList& feList,
                                             Teuchos::ParameterList& coupling,
                                             const RCP<const Comm>& comm)
    : CoupledModelEvaluator(buildModules(deList, feList, coupling, comm), coupling) {}

CoupledModelEvaluator::CoupledModelEvaluator(const Modules& modules, Teuchos::ParameterList& coupling) {
  validateAndSetDefaults(coupling, *getValidParameters());
  const PhysicsModule& de0 = *modules.particles;
  const PhysicsModule& fe0 = *modules.continuum;
  // The strategies place points on a line and carry kDofsPerPoint dofs per point.
  for (const PhysicsModule* m : {&de0, &fe0})
    if (m->spatialDimension() != 1 || m->dofsPerPoint() != kDofsPerPoint)
      throw InputError("Coupling: the coupling strategies join one-dimensional modules with " +
                       std::to_string(kDofsPerPoint) + " dofs per point; " + m->moduleName() + " has " +
                       std::to_string(m->spatialDimension()) + " coordinates and " +
                       std::to_string(m->dofsPerPoint()) + " dofs per point");
  const RCP<const Comm> comm = de0.topology().comm();

  CoupledGeometry g;
  const long long np = de0.numPoints(), nn = fe0.numPoints();
  std::vector<double> mass(static_cast<size_t>(de0.dofsPerPoint()));
  for (long long p = 0; p < np; ++p) {
    double x = 0.0;
    de0.referencePosition(p, &x);
    g.particleX.push_back(x);
    de0.pointMass(p, mass.data());
    g.particleMass.insert(g.particleMass.end(), mass.begin(), mass.end());
  }
  for (long long a = 0; a < nn; ++a) {
    double x = 0.0;
    fe0.referencePosition(a, &x);
    g.nodeX.push_back(x);
  }
  g.particleDofMap = de0.topology().ownedDofMap();
  g.nodeDofMap = fe0.topology().ownedDofMap();
  g.comm = comm;

  side_ = ContinuumSide::read(coupling);
  requireBodiesOnParticleSide(de0, g);
  const auto strategy = couplingStrategyRegistry().create(coupling.get<std::string>("Strategy"),
                                                          parameterPath(coupling, "Strategy"), coupling);
  strategyName_ = strategy->name();
  layout_ = strategy->layout(g);
  requireBodiesInParticleRegion(de0);

  // The modules with every dof free: the coupling decides what the unknowns are.
  de_.model = de0.withKernel(std::make_shared<WeightedCellKernel>(de0.kernelPointer(), layout_.weights.bonds,
                                                                  layout_.weights.particles),
                             forcesOf(de0.conditions()));
  fe_.model = fe0.withKernel(std::make_shared<WeightedCellKernel>(fe0.kernelPointer(), layout_.weights.elements,
                                                                  layout_.weights.nodes),
                             forcesOf(fe0.conditions()));

  // Who holds each dof; a condition on a dof the other model drives is an input error.
  auto classify = [&](Module& m, const PhysicsModule& original,
                      const std::vector<char>& driven, const char* drivenRole, const char* what) {
    const ChainTopology& topo = original.topology();
    m.conditions = original.conditions();
    m.held.assign(topo.ownedDofMap()->getNodeNumElements(), nullptr);
    m.roles.assign(static_cast<size_t>(topo.numPoints()), "free");
    for (const auto& c : original.conditions().conditions()) {
      if (driven[static_cast<size_t>(c.point)]) {
        std::ostringstream os;
        os << c.name << ": " << what << " " << c.point
           << " is driven by the coupling (" << drivenRole
           << " of Coupling -> Strategy \"" << strategyName_ << "\") and cannot carry a condition";
        throw InputError(os.str());
      }
      if (c.kind == DofCondition::Kind::Displacement) {
        m.roles[static_cast<size_t>(c.point)] = "prescribed";
        if (topo.ownsPoint(c.point)) m.held[topo.ownedDof(c.point, c.component)] = c.function;
      }
    }
    for (size_t p = 0; p < driven.size(); ++p)
      if (driven[p]) m.roles[p] = drivenRole;
    // A role of the module's own beyond free / prescribed (the DE striker's "striker") stays.
    const std::vector<std::string> own = original.pointRoles();
    for (size_t p = 0; p < own.size() && p < m.roles.size(); ++p)
      if (own[p] != "free" && own[p] != "prescribed") m.roles[p] = own[p];
  };
  classify(de_, de0, layout_.ghostParticle, "ghost", "particle");
  classify(fe_, fe0, layout_.drivenNode, "prescribed", "node");
  buildMaps(comm);
  buildOperators();
  // The handshake damping (Coupling -> Handshake Damping): k = the chain's axial bond stiffness,
  // half the largest axial stiffness diagonal (an interior particle has two bonds).
  damping_ = FineScaleDamping::create(coupling, strategyName_, g, layout_.dampingBand,
                                      FineScaleDamping::requested(coupling) ? 0.5 * stiffnessScales()[0] : 0.0);
  if (damping_) dampingJacobian_ = product(*de_.Bt, false, *product(*damping_->matrix(), false, *de_.B));
  buildJacobianGraph();

  pSpace_ = spaceOf(rcp(new Map(1, 0, comm, Tpetra::LocallyReplicated)));
  MEB::InArgs<double> nominal = createInArgs();
  setRestNominalValues(nominal, xSpace_, pSpace_);
  if (const auto rates = initialRates(de0, fe0); nonnull(rates)) nominal.set_x_dot(rates);
  nominal_ = nominal;
}

void CoupledModelEvaluator::requireBodiesOnParticleSide(const PhysicsModule& particles, const CoupledGeometry& g) const {
  for (const auto& body : particles.points().bodies) {
    // A body approaching along `direction` comes from the continuum's side when it moves toward
    // -s (s = sign x grows toward the continuum): there it would sit in the continuum.
    if (body.direction * side_.sign() > 0.0) continue;
    std::string name = body.name;
    if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    std::ostringstream os;
    os << particleModuleName() << "->" << name << ": the " << body.name << " strikes particle " << body.target
       << " (x = " << g.particleX[static_cast<size_t>(body.target)] << " m) along " << (body.direction > 0 ? "+x" : "-x")
       << ", from the continuum's side: with Coupling->" << ContinuumSide::parameterName() << " = " << side_.name()
       << " it would lie in the continuum (allowed: " << ContinuumSide::parameterName() << " = "
       << (side_.sign() > 0 ? "Left" : "Right") << ", the DE window at the struck end and the continuum beyond)";
    throw InputError(os.str());
  }
}

void CoupledModelEvaluator::requireBodiesInParticleRegion(const PhysicsModule& particles) const {
  // Does a driven node read the x dof of point p (a projection particle of B-hat)? Collective.
  auto drivesANode = [&](long long p) {
    int local = 0, global = 0;
    if (nonnull(layout_.nodeOperator))
      local = layout_.nodeOperator->getColMap()->isNodeGlobalElement(static_cast<GO>(p) * kDofsPerPoint) ? 1 : 0;
    Teuchos::reduceAll<int, int>(*particles.topology().comm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
    return global != 0;
  };
  for (const auto& body : particles.points().bodies)
    for (long long p : {body.point, body.target}) {
      const size_t i = static_cast<size_t>(p);
      const bool ghost = layout_.ghostParticle[i] != 0;
      const bool weighted = layout_.weights.particles[i] != 1.0;
      if (!ghost && !weighted && !drivesANode(p)) continue;
      std::ostringstream os;
      os << particleModuleName() << ": the " << body.name << " (point " << body.point << ") strikes particle "
         << body.target << ", and point " << p << " lies in the overlap of Coupling->Strategy \"" << strategyName_
         << "\" (" << (ghost ? "a ghost of the continuum" : weighted ? "its energy shared with the continuum"
                                                                     : "it drives the continuum's nodes")
         << "): both must lie in the pure particle region, where the contact is the DE module's alone "
            "(allowed: move the overlap away from the struck end)";
      throw InputError(os.str());
    }
}

RCP<Thyra::VectorBase<double>> CoupledModelEvaluator::initialRates(const PhysicsModule& particles,
                                                                   const PhysicsModule& continuum) const {
  // Each module's nominal x' (on its free dofs) spread onto all of its dofs (0 where held).
  int moving = 0;
  auto allRates = [&](const PhysicsModule& m, const Module& w) {
    Vector all(w.model->dofSplit().freeMap());  // every dof free: the module's all-dof layout
    const auto xd = m.getNominalValues().get_x_dot();
    if (nonnull(xd)) {
      const auto f = tpetraOf(*xd)->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto a = all.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto& toAll = m.dofSplit().freeToAll();
      for (size_t i = 0; i < toAll.size(); ++i) {
        a(toAll[i], 0) = f(i, 0);
        if (f(i, 0) != 0.0) moving = 1;
      }
    }
    return all;
  };
  const Vector q = allRates(particles, de_), d = allRates(continuum, fe_);
  int anyMoving = 0;
  Teuchos::reduceAll<int, int>(*xMap_->getComm(), Teuchos::REDUCE_MAX, moving, Teuchos::outArg(anyMoving));
  if (!anyMoving) return Teuchos::null;
  auto x = Thyra::createMember(xSpace_);
  restrictToUnknowns(q, d, *x);
  return x;
}

bool CoupledModelEvaluator::lastEvaluationBranched() const {
  return de_.model->lastEvaluationBranched() || fe_.model->lastEvaluationBranched();
}

void CoupledModelEvaluator::residualJump(Thyra::VectorBase<double>& jump) const {
  // Each module's answer is the same on every rank, so every rank takes part in the same B^T.
  const RCP<Vector> J = Extract::getTpetraVector(Teuchos::rcpFromRef(jump));
  J->putScalar(0.0);
  for (const auto* m : {&de_, &fe_}) {
    if (!m->model->lastEvaluationBranched()) continue;
    Vector r(m->model->dofSplit().freeMap()), Btr(xMap_);
    m->model->residualJump(*Thyra::createVector<double, LO, GO, Node>(Teuchos::rcpFromRef(r)));
    m->B->apply(r, Btr, Teuchos::TRANS);
    J->update(1.0, Btr, 1.0);
  }
}

double CoupledModelEvaluator::stiffeningSquaredFrequency() const {
  return de_.model->kernel().stiffeningSquaredFrequency() + fe_.model->kernel().stiffeningSquaredFrequency();
}

void CoupledModelEvaluator::buildMaps(const RCP<const Comm>& comm) {
  auto isUnknown = [](const Module& m, const std::vector<char>& driven, LO lid) {
    const GO g = m.model->dofSplit().allMap()->getGlobalElement(lid);
    return !m.held[static_cast<size_t>(lid)] && !driven[static_cast<size_t>(g / kDofsPerPoint)];
  };
  for (LO i = 0; i < static_cast<LO>(de_.held.size()); ++i)
    if (isUnknown(de_, layout_.ghostParticle, i)) ++localQ_;
  for (LO i = 0; i < static_cast<LO>(fe_.held.size()); ++i)
    if (isUnknown(fe_, layout_.drivenNode, i)) ++localD_;
  const bool lagrange = layout_.enforcement == CouplingLayout::Enforcement::LagrangeMultipliers &&
                        nonnull(layout_.constraintParticles);
  if (lagrange) localL_ = static_cast<LO>(layout_.constraintParticles->getRowMap()->getNodeNumElements());

  // Block offsets: [Q of all ranks | D of all ranks | Lambda of all ranks], contiguous per rank.
  long long local[3] = {localQ_, localD_, localL_}, before[3], total[3];
  Teuchos::scan<int, long long>(*comm, Teuchos::REDUCE_SUM, 3, local, before);
  Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_SUM, 3, local, total);
  nQ_ = total[0];
  nD_ = total[1];
  nL_ = total[2];
  if (nQ_ == 0) throw InputError("the coupled scene has no free particle dof: nothing left of the DE region");
  if (nD_ == 0) throw InputError("the coupled scene has no free node dof: nothing left of the continuum");
  std::vector<GO> gids;
  GO next = before[0] - local[0];
  std::vector<GO> deCoupled(de_.held.size(), -1), feCoupled(fe_.held.size(), -1);
  for (LO i = 0; i < static_cast<LO>(de_.held.size()); ++i)
    if (isUnknown(de_, layout_.ghostParticle, i)) gids.push_back(deCoupled[i] = next++);
  next = nQ_ + before[1] - local[1];
  for (LO i = 0; i < static_cast<LO>(fe_.held.size()); ++i)
    if (isUnknown(fe_, layout_.drivenNode, i)) gids.push_back(feCoupled[i] = next++);
  next = nQ_ + nD_ + before[2] - local[2];
  for (LO i = 0; i < localL_; ++i) gids.push_back(next++);
  xMap_ = rcp(new Map(static_cast<Tpetra::global_size_t>(nQ_ + nD_ + nL_),
                      Teuchos::ArrayView<const GO>(gids.data(), gids.size()), 0, comm));
  xSpace_ = spaceOf(xMap_);

  // Identity parts of B (the free dofs are unknowns themselves).
  for (size_t i = 0; i < deCoupled.size(); ++i)
    if (deCoupled[i] >= 0) deIdentity_.emplace_back(de_.model->dofSplit().freeMap()->getGlobalElement(static_cast<LO>(i)), deCoupled[i]);
  for (size_t i = 0; i < feCoupled.size(); ++i)
    if (feCoupled[i] >= 0) feIdentity_.emplace_back(fe_.model->dofSplit().freeMap()->getGlobalElement(static_cast<LO>(i)), feCoupled[i]);
}

void CoupledModelEvaluator::buildOperators() {
  const RCP<const Map>& deRows = de_.model->dofSplit().freeMap();
  const RCP<const Map>& feRows = fe_.model->dofSplit().freeMap();
  MatrixBuilder bQ0, bD, bQ;
  for (const auto& [row, col] : deIdentity_) bQ0.add(row, col, 1.0);
  for (const auto& [row, col] : feIdentity_) bD.add(row, col, 1.0);
  const RCP<CrsMatrix> BQ0 = bQ0.build(deRows, xMap_, deRows);
  // B_D = I_D + P B_Q0 (driven nodes follow the particles, which are free or held).
  if (nonnull(layout_.nodeOperator)) bD.addRows(*product(*layout_.nodeOperator, false, *BQ0));
  fe_.B = bD.build(feRows, xMap_, feRows);
  // B_Q = B_Q0 + N B_D (ghosts follow the continuum, eqs. 25-27, through driven nodes too).
  de_.B = BQ0;
  if (nonnull(layout_.ghostOperator)) {
    bQ.addRows(*BQ0);
    bQ.addRows(*product(*layout_.ghostOperator, false, *fe_.B));
    de_.B = bQ.build(deRows, xMap_, deRows);
  }
  // B is constant: its transposes for the Jacobian B^T W B are formed once.
  de_.Bt = transposeOf(*de_.B);
  fe_.Bt = transposeOf(*fe_.B);
  if (is_null(layout_.constraintParticles) || layout_.enforcement == CouplingLayout::Enforcement::None)
    return;
  // C B on x: rows the constraints, columns the primal unknowns.
  lambdaMap_ = layout_.constraintParticles->getRowMap();
  MatrixBuilder cb;
  cb.addRows(*product(*layout_.constraintParticles, false, *de_.B));
  cb.addRows(*product(*layout_.constraintNodes, false, *fe_.B));
  CB_ = cb.build(lambdaMap_, xMap_, lambdaMap_);
  // Row scales S: the constraint on component k of a node weighs like the largest DE stiffness
  // of that component (the rotations' bending stiffness can be 1e10 below the normal one; one
  // common scale would wreck the conditioning). Penalty: S times the factor.
  const std::array<double, kDofsPerPoint> componentScale = stiffnessScales();
  constraintScale_ = rcp(new Vector(lambdaMap_));
  {
    auto sv = constraintScale_->getLocalViewHost(Tpetra::Access::OverwriteAll);
    const double factor = layout_.enforcement == CouplingLayout::Enforcement::Penalty ? layout_.penaltyFactor : 1.0;
    for (size_t i = 0; i < sv.extent(0); ++i)
      sv(i, 0) = factor * componentScale[lambdaMap_->getGlobalElement(static_cast<LO>(i)) % kDofsPerPoint];
  }
  auto SCB = rcp(new CrsMatrix(*CB_, Teuchos::Copy));
  SCB->leftScale(*constraintScale_);
  if (layout_.enforcement == CouplingLayout::Enforcement::Penalty) {
    constraintJacobian_ = product(*CB_, true, *SCB);  // (C B)^T S (C B) (times beta at evaluation)
    return;
  }
  // KKT off-diagonal blocks [0, C^T; C, 0] on x, multipliers numbered after Q and D.
  MatrixBuilder K;
  const RCP<CrsMatrix> CBt = transposeOf(*SCB);  // (S C B)^T: rows x (primal), cols constraint ids
  auto lambdaGid = [&](GO constraintGid) {
    return xMap_->getGlobalElement(localQ_ + localD_ + lambdaMap_->getLocalElement(constraintGid));
  };
  {
    // Columns of C^T are constraint ids; translate them to the multipliers' ids in x. The
    // multiplier of a constraint lives on the rank of the constraint row: gather their ids.
    Vector ids(lambdaMap_);
    {
      auto v = ids.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t i = 0; i < lambdaMap_->getNodeNumElements(); ++i)
        v(i, 0) = static_cast<double>(lambdaGid(lambdaMap_->getGlobalElement(static_cast<LO>(i))));
    }
    const RCP<const Map> colMap = CBt->getColMap();
    Vector colIds(colMap);
    Tpetra::Import<LO, GO, Node> importer(lambdaMap_, colMap);
    colIds.doImport(ids, importer, Tpetra::INSERT);
    auto cv = colIds.getLocalViewHost(Tpetra::Access::ReadOnly);
    const Map& rows = *CBt->getRowMap();
    for (size_t i = 0; i < rows.getNodeNumElements(); ++i) {
      const GO row = rows.getGlobalElement(static_cast<LO>(i));
      typename CrsMatrix::local_inds_host_view_type cols;
      typename CrsMatrix::values_host_view_type vals;
      CBt->getLocalRowView(static_cast<LO>(i), cols, vals);
      for (size_t k = 0; k < cols.extent(0); ++k) {
        const GO col = static_cast<GO>(cv(cols(k), 0));
        const double v = vals(k);
        K.add(row, col, v);
      }
    }
    for (size_t i = 0; i < lambdaMap_->getNodeNumElements(); ++i) {
      const GO row = lambdaGid(lambdaMap_->getGlobalElement(static_cast<LO>(i)));
      typename CrsMatrix::local_inds_host_view_type cols;
      typename CrsMatrix::values_host_view_type vals;
      SCB->getLocalRowView(static_cast<LO>(i), cols, vals);
      for (size_t k = 0; k < cols.extent(0); ++k) {
        const GO col = SCB->getColMap()->getGlobalElement(cols(k));
        const double v = vals(k);
        K.add(row, col, v);
      }
    }
  }
  constraintJacobian_ = K.build(xMap_, xMap_, xMap_);
}

std::array<double, kDofsPerPoint> CoupledModelEvaluator::stiffnessScales() const {
  // Per component, the largest diagonal entry of the (weighted) DE stiffness at the reference state.
  auto W = de_.model->create_W_op();
  auto in = de_.model->createInArgs();
  auto x = Thyra::createMember(de_.model->get_x_space());
  Thyra::assign(x.ptr(), 0.0);
  in.set_x(x);
  in.set_beta(1.0);
  in.set_W_x_dot_dot_coeff(0.0);
  auto out = de_.model->createOutArgs();
  out.set_W_op(W);
  de_.model->evalModel(in, out);
  auto K = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(W), true);
  Vector diag(K->getRowMap());
  K->getLocalDiagCopy(diag);
  std::array<double, kDofsPerPoint> local{}, global{};
  auto dv = diag.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < dv.extent(0); ++i) {
    const int k = static_cast<int>(K->getRowMap()->getGlobalElement(static_cast<LO>(i)) % kDofsPerPoint);
    local[k] = std::max(local[k], std::abs(dv(i, 0)));
  }
  Teuchos::reduceAll<int, double>(*K->getRowMap()->getComm(), Teuchos::REDUCE_MAX, kDofsPerPoint,
                                  local.data(), global.data());
  for (double& g : global) g = std::max(g, 1e-300);
  return global;
}

namespace {

/// The module's W = c_a M + beta K on all of its dofs at state q.
RCP<CrsMatrix> moduleJacobian(const MechanicsModelEvaluator& m, const Vector& q, double t,
                              double beta, double massCoeff,
                              const RCP<const Thyra::VectorBase<double>>& p) {
  auto W = m.create_W_op();
  auto in = m.createInArgs();
  in.set_x(Thyra::createConstVector<double, LO, GO, Node>(Teuchos::rcpFromRef(q)));
  in.set_t(t);
  in.set_beta(beta);
  in.set_W_x_dot_dot_coeff(massCoeff);
  if (nonnull(p)) in.set_p(0, p);
  auto out = m.createOutArgs();
  out.set_W_op(W);
  m.evalModel(in, out);
  return Teuchos::rcp_const_cast<CrsMatrix>(
      Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(W), true));
}

/// A copy of \p A with the same graph and |a_ij| (or 1) as values: products of such copies keep
/// every structural entry (signed values could cancel to an exact zero and be lost).
RCP<CrsMatrix> patternOf(const CrsMatrix& A, bool ones) {
  auto P = rcp(new CrsMatrix(A.getCrsGraph()));
  P->resumeFill();
  auto dst = P->getLocalMatrixHost().values;
  auto src = A.getLocalMatrixHost().values;
  for (size_t k = 0; k < dst.extent(0); ++k) dst(k) = ones ? 1.0 : std::abs(src(k)) + 1.0;
  P->fillComplete(A.getDomainMap(), A.getRangeMap());
  return P;
}

}  // namespace

void CoupledModelEvaluator::buildJacobianGraph() {
  Vector q(de_.model->dofSplit().freeMap()), d(fe_.model->dofSplit().freeMap());
  const auto WQ = patternOf(*moduleJacobian(*de_.model, q, 0.0, 1.0, 1.0, Teuchos::null), true);
  const auto WD = patternOf(*moduleJacobian(*fe_.model, d, 0.0, 1.0, 1.0, Teuchos::null), true);
  const auto BQ = patternOf(*de_.B, false), BD = patternOf(*fe_.B, false);
  MatrixBuilder pattern;
  pattern.addRows(*product(*BQ, true, *product(*WQ, false, *BQ)));
  pattern.addRows(*product(*BD, true, *product(*WD, false, *BD)));
  if (nonnull(constraintJacobian_)) pattern.addRows(*constraintJacobian_);
  if (nonnull(dampingJacobian_)) pattern.addRows(*patternOf(*dampingJacobian_, false));
  // Every row keeps its diagonal (zero for multipliers), so preconditioners find a slot.
  for (size_t i = 0; i < xMap_->getNodeNumElements(); ++i) {
    const GO g = xMap_->getGlobalElement(static_cast<LO>(i));
    pattern.add(g, g, 0.0);
  }
  const RCP<CrsMatrix> W = pattern.build(xMap_, xMap_, xMap_);
  graph_ = W->getCrsGraph();
}

RCP<Thyra::LinearOpBase<double>> CoupledModelEvaluator::create_W_op() const {
  auto W = rcp(new CrsMatrix(graph_));
  W->setAllToScalar(0.0);
  W->fillComplete();
  return Thyra::createLinearOp<double, LO, GO, Node>(
      Teuchos::rcp_implicit_cast<Tpetra::Operator<double, LO, GO, Node>>(W), xSpace_, xSpace_);
}

RCP<const Thyra::VectorSpaceBase<double>> CoupledModelEvaluator::get_p_space(int l) const {
  TEUCHOS_TEST_FOR_EXCEPTION(l != 0, std::out_of_range, "parameter index must be 0");
  return pSpace_;
}

RCP<const Teuchos::Array<std::string>> CoupledModelEvaluator::get_p_names(int l) const {
  TEUCHOS_TEST_FOR_EXCEPTION(l != 0, std::out_of_range, "parameter index must be 0");
  return rcp(new Teuchos::Array<std::string>(1, "Load Factor"));
}

MEB::InArgs<double> CoupledModelEvaluator::createInArgs() const {
  return secondOrderInArgs("Coupled (" + strategyName_ + ")");
}

MEB::OutArgs<double> CoupledModelEvaluator::createOutArgsImpl() const {
  return secondOrderOutArgs("Coupled (" + strategyName_ + ")", 0);
}

std::string CoupledModelEvaluator::describeOwnedUnknown(GO xGid) const {
  for (const auto& [freeDof, x] : deIdentity_)
    if (x == xGid) return de_.model->describeOwnedUnknown(freeDof);
  for (const auto& [freeDof, x] : feIdentity_)
    if (x == xGid) return fe_.model->describeOwnedUnknown(freeDof);
  return strategyName_ + ": Lagrange multiplier " + std::to_string(xGid - nQ_ - nD_);
}

std::vector<std::vector<LO>> CoupledModelEvaluator::blocks() const {
  std::vector<std::vector<LO>> b(nL_ > 0 ? 3 : 2);
  for (LO i = 0; i < localQ_; ++i) b[0].push_back(i);
  for (LO i = 0; i < localD_; ++i) b[1].push_back(localQ_ + i);
  for (LO i = 0; i < localL_; ++i) b[2].push_back(localQ_ + localD_ + i);
  return b;
}

std::string CoupledModelEvaluator::constraintUnknowns() const {
  return "the Lagrange multipliers of Coupling Strategy \"" + strategyName_ + "\" (Enforcement = Lagrange Multipliers)";
}

std::vector<BlockStructuredModel::Block> CoupledModelEvaluator::blockPartition() {
  if (nL_ > 0)
    throw InputError(constraintUnknowns() +
                     " have a zero diagonal block (a saddle point): a "
                     "block iteration cannot solve them; use Enforcement = Penalty or Piro->Solution = Monolithic");
  return partition(false);
}

std::vector<BlockStructuredModel::Block> CoupledModelEvaluator::blocksWithMultipliers() { return partition(true); }

std::vector<BlockStructuredModel::Block> CoupledModelEvaluator::partition(bool multipliers) {
  // needs[m][b]: B_m has a column in block b (x ids: [Q | D]).
  std::array<std::array<int, 2>, 2> local{}, needs{};
  for (int m = 0; m < 2; ++m) {
    const CrsMatrix& B = *(m == 0 ? de_ : fe_).B;
    const auto Bl = B.getLocalMatrixHost();
    for (size_t k = 0; k < Bl.values.extent(0); ++k)
      if (Bl.values(k) != 0.0) local[m][B.getColMap()->getGlobalElement(Bl.graph.entries(k)) < nQ_ ? 0 : 1] = 1;
  }
  Teuchos::reduceAll<int, int>(*xMap_->getComm(), Teuchos::REDUCE_MAX, 4, &local[0][0], &needs[0][0]);
  const auto self = Teuchos::rcpFromRef(*this);
  const auto indices = blocks();
  std::vector<Block> out;
  for (int b = 0; b < 2; ++b) {
    const std::array<bool, 2> modules{needs[0][b] != 0, needs[1][b] != 0};
    std::string evaluates = modules[0] ? de_.model->moduleName() : "";
    if (modules[1]) evaluates += (evaluates.empty() ? "" : " + ") + fe_.model->moduleName();
    if (nonnull(CB_)) evaluates += " and the constraint";
    out.push_back({indices[static_cast<size_t>(b)], rcp(new CoupledBlockModel(self, modules)), evaluates});
  }
  if (multipliers && nL_ > 0)
    out.push_back({indices[2], rcp(new CoupledBlockModel(self, {false, false})), "the constraint"});
  return out;
}

void CoupledModelEvaluator::prescribedValues(double t, double lambda, int derivative, Vector& bQ,
                                             Vector& bD) const {
  auto fill = [&](const Module& m, Vector& b) {
    auto v = b.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < m.held.size(); ++i) {
      const TimeFunction* g = m.held[i].get();
      v(i, 0) = !g ? 0.0
                   : lambda * (derivative == 0 ? g->value(t)
                               : derivative == 1 ? g->rate(t) : g->acceleration(t));
    }
  };
  fill(de_, bQ);
  fill(fe_, bD);
  // Held particles reach driven nodes, held nodes reach ghosts: b_D += P b_Q, b_Q += N b_D.
  if (nonnull(layout_.nodeOperator)) applyAdd(*layout_.nodeOperator, bQ, bD);
  if (nonnull(layout_.ghostOperator)) applyAdd(*layout_.ghostOperator, bD, bQ);
}

void CoupledModelEvaluator::affineStates(const Vector* x, double t, double lambda, int derivative,
                                         Vector& q, Vector& d) const {
  Vector bQ(q.getMap()), bD(d.getMap());
  prescribedValues(t, lambda, derivative, bQ, bD);
  if (x) {
    de_.B->apply(*x, q);
    fe_.B->apply(*x, d);
    q.update(1.0, bQ, 1.0);
    d.update(1.0, bD, 1.0);
  } else {
    q = bQ;  // deep copy
    d = bD;
  }
}

void CoupledModelEvaluator::moduleStates(const Thyra::VectorBase<double>& x,
                                         const Thyra::VectorBase<double>* xDot,
                                         const Thyra::VectorBase<double>* xDotDot, double t,
                                         double lambda, ModuleState& particles,
                                         ModuleState& nodes) const {
  for (auto* s : {&particles, &nodes}) {
    const RCP<const Map>& map = (s == &particles ? de_ : fe_).model->dofSplit().freeMap();
    s->q = rcp(new Vector(map));
    s->v = rcp(new Vector(map));
    s->a = rcp(new Vector(map));
  }
  affineStates(tpetraOf(x).get(), t, lambda, 0, *particles.q, *nodes.q);
  affineStates(xDot ? tpetraOf(*xDot).get() : nullptr, t, lambda, 1, *particles.v, *nodes.v);
  affineStates(xDotDot ? tpetraOf(*xDotDot).get() : nullptr, t, lambda, 2, *particles.a, *nodes.a);
}

void CoupledModelEvaluator::moduleDisplacements(const Thyra::VectorBase<double>& x, double t, Vector& q,
                                                Vector& d) const {
  affineStates(tpetraOf(x).get(), t, 1.0, 0, q, d);
}

void CoupledModelEvaluator::restrictToUnknowns(const Vector& q, const Vector& d,
                                               Thyra::VectorBase<double>& x) const {
  const RCP<Vector> xt = Extract::getTpetraVector(Teuchos::rcpFromRef(x));
  auto xv = xt->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t i = 0; i < xv.extent(0); ++i) xv(i, 0) = 0.0;
  for (const auto* part : {&deIdentity_, &feIdentity_}) {
    const Vector& z = part == &deIdentity_ ? q : d;
    auto zv = z.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (const auto& [moduleGid, xGid] : *part)
      xv(xMap_->getLocalElement(xGid), 0) = zv(z.getMap()->getLocalElement(moduleGid), 0);
  }
}

double CoupledModelEvaluator::constraintEnergy(const Thyra::VectorBase<double>& x, double t,
                                              double lambda) const {
  if (is_null(CB_) || layout_.enforcement != CouplingLayout::Enforcement::Penalty) return 0.0;
  Vector q(de_.model->dofSplit().freeMap()), d(fe_.model->dofSplit().freeMap());
  affineStates(tpetraOf(x).get(), t, lambda, 0, q, d);
  Vector gap(lambdaMap_), scaled(lambdaMap_);
  constraintGap(q, d, gap);
  scaled.elementWiseMultiply(1.0, *constraintScale_, gap, 0.0);
  return 0.5 * gap.dot(scaled);
}

void CoupledModelEvaluator::constraintGap(const Vector& q, const Vector& d, Vector& gap) const {
  Vector cD(lambdaMap_);
  layout_.constraintParticles->apply(q, gap);
  layout_.constraintNodes->apply(d, cD);
  gap.update(1.0, cD, 1.0);
}

void CoupledModelEvaluator::evalModelImpl(const MEB::InArgs<double>& in,
                                          const MEB::OutArgs<double>& out) const {
  evaluateModules(in, out, {true, true});
}

void CoupledModelEvaluator::evaluateModules(const MEB::InArgs<double>& in, const MEB::OutArgs<double>& out,
                                            std::array<bool, 2> modules) const {
  const double t = in.get_t();
  const RCP<const Thyra::VectorBase<double>> p = in.get_p(0);
  const double lambda = nonnull(p) ? Thyra::get_ele(*p, 0) : 1.0;
  const RCP<Thyra::VectorBase<double>> fOut = out.get_f();
  const RCP<Thyra::LinearOpBase<double>> WOut = out.get_W_op();
  TEUCHOS_TEST_FOR_EXCEPTION(is_null(in.get_x()), std::invalid_argument, "coupled model: evalModel needs x");
  const RCP<const Vector> x = tpetraOf(*in.get_x());
  const RCP<const Vector> xdd = nonnull(in.get_x_dot_dot()) ? tpetraOf(*in.get_x_dot_dot()) : Teuchos::null;
  const RCP<const Vector> xd = nonnull(in.get_x_dot()) ? tpetraOf(*in.get_x_dot()) : Teuchos::null;

  Vector q(de_.model->dofSplit().freeMap()), d(fe_.model->dofSplit().freeMap());
  affineStates(x.get(), t, lambda, 0, q, d);

  // Multipliers (if any) as a vector on the constraint map.
  RCP<Vector> multipliers;
  if (nL_ > 0) {
    multipliers = rcp(new Vector(lambdaMap_));
    auto m = multipliers->getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto xv = x->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i = 0; i < localL_; ++i) m(i, 0) = xv(localQ_ + localD_ + i, 0);
  }
  // Constraint residual C z + c (the affine part is inside z already).
  RCP<Vector> gap;
  if (nonnull(CB_)) {
    gap = rcp(new Vector(lambdaMap_));
    constraintGap(q, d, *gap);
  }

  if (nonnull(fOut)) {
    Vector qdd(q.getMap()), ddd(d.getMap());
    affineStates(xdd.get(), t, lambda, 2, qdd, ddd);
    const RCP<Vector> f = Extract::getTpetraVector(fOut);
    f->putScalar(0.0);
    for (const auto* m : {&de_, &fe_}) {
      if (!modules[m == &de_ ? 0 : 1]) continue;
      const Vector& z = m == &de_ ? q : d;
      const Vector& zdd = m == &de_ ? qdd : ddd;
      Vector r(z.getMap());
      auto min = m->model->createInArgs();
      min.set_x(Thyra::createConstVector<double, LO, GO, Node>(Teuchos::rcpFromRef(z)));
      min.set_x_dot_dot(Thyra::createConstVector<double, LO, GO, Node>(Teuchos::rcpFromRef(zdd)));
      min.set_t(t);
      if (nonnull(p)) min.set_p(0, p);
      auto mout = m->model->createOutArgs();
      mout.set_f(Thyra::createVector<double, LO, GO, Node>(Teuchos::rcpFromRef(r)));
      m->model->evalModel(min, mout);
      if (m == &de_ && damping_ && nonnull(xd)) {
        // The handshake damping g = K_d q' on the particle dofs (FineScaleDamping), q' = B_Q x' + b_Q'.
        Vector qd(q.getMap()), dd(d.getMap()), g(q.getMap());
        affineStates(xd.get(), t, lambda, 1, qd, dd);
        damping_->force(qd, g);
        r.update(1.0, g, 1.0);
      }
      Vector Btr(xMap_);
      m->B->apply(r, Btr, Teuchos::TRANS);  // chain rule through q = B x + b
      f->update(1.0, Btr, 1.0);
    }
    if (nonnull(CB_)) {
      Vector Ctl(xMap_);
      const bool penalty = layout_.enforcement == CouplingLayout::Enforcement::Penalty;
      Vector scaled(lambdaMap_);  // S gap (penalty force) or S lambda
      scaled.elementWiseMultiply(1.0, *constraintScale_, penalty ? *gap : *multipliers, 0.0);
      CB_->apply(scaled, Ctl, Teuchos::TRANS);
      f->update(1.0, Ctl, 1.0);
      if (!penalty) {
        auto fv = f->getLocalViewHost(Tpetra::Access::ReadWrite);
        auto gv = gap->getLocalViewHost(Tpetra::Access::ReadOnly);
        auto sv = constraintScale_->getLocalViewHost(Tpetra::Access::ReadOnly);
        for (LO i = 0; i < localL_; ++i) fv(localQ_ + localD_ + i, 0) = sv(i, 0) * gv(i, 0);
      }
    }
  }

  if (nonnull(WOut)) {
    auto W = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(WOut), true);
    const double beta = in.get_beta(), coeff = in.get_W_x_dot_dot_coeff();
    W->resumeFill();
    W->setAllToScalar(0.0);
    if (modules[0])
      sumRowsInto(*product(*de_.Bt, false, *product(*moduleJacobian(*de_.model, q, t, beta, coeff, p), false, *de_.B)),
                  1.0, *W);
    if (modules[1])
      sumRowsInto(*product(*fe_.Bt, false, *product(*moduleJacobian(*fe_.model, d, t, beta, coeff, p), false, *fe_.B)),
                  1.0, *W);
    if (nonnull(constraintJacobian_)) sumRowsInto(*constraintJacobian_, beta, *W);
    // alpha df/dx' of the handshake damping: B_Q^T K_d B_Q.
    if (modules[0] && nonnull(dampingJacobian_) && in.get_alpha() != 0.0)
      sumRowsInto(*dampingJacobian_, in.get_alpha(), *W);
    W->fillComplete();
  }
}

double CoupledModelEvaluator::dampingPower(const Vector& v, Vector* force) const {
  if (!damping_) return 0.0;
  Vector local(v.getMap());
  Vector& g = force ? *force : local;
  damping_->force(v, g);
  return v.dot(g);
}

void CoupledModelEvaluator::commitState() {
  de_.model->commitState();
  fe_.model->commitState();
}

void CoupledModelEvaluator::takeHistory(const CoupledModelEvaluator& from, const TopologyChange& particles,
                                        const TopologyChange& nodes) {
  de_.model->takeHistory(*from.de_.model, particles);
  fe_.model->takeHistory(*from.fe_.model, nodes);
}

void CoupledModelEvaluator::restoreState() {
  de_.model->restoreState();
  fe_.model->restoreState();
}

void CoupledModelEvaluator::saveHistory(Checkpoint& checkpoint, const std::string& name) const {
  de_.model->saveHistory(checkpoint, name + ".particles");
  fe_.model->saveHistory(checkpoint, name + ".continuum");
}

void CoupledModelEvaluator::loadHistory(const Checkpoint& checkpoint, const std::string& name) {
  de_.model->loadHistory(checkpoint, name + ".particles");
  fe_.model->loadHistory(checkpoint, name + ".continuum");
}

}  // namespace grainbridge::coupling
