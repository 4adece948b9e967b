#include "grainbridge/io/CoupledOutputObserver.hpp"

#include <iomanip>
#include <sstream>

#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/io/BlowUpLocation.hpp"

namespace grainbridge::io {
namespace {

RCP<const Thyra::VectorBase<double>> thyraOf(const RCP<Vector>& v) {
  return Thyra::createConstVector<double, LO, GO, Node>(v);
}

/// f_ext on every dof, the reaction M a + f_int on the dofs held by a condition.
template <class Held>
RCP<const Vector> environmentForce(const ChainFields& f, Held held) {
  auto F = rcp(new Vector(*f.external, Teuchos::Copy));
  auto Fv = F->getLocalViewHost(Tpetra::Access::ReadWrite);
  auto in = f.inertia->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto fi = f.internal->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < Fv.extent(0); ++i)
    if (held(static_cast<LO>(i))) Fv(i, 0) = in(i, 0) + fi(i, 0);
  return F;
}

}  // namespace

CoupledOutputObserver::CoupledOutputObserver(Teuchos::RCP<const coupling::CoupledModelEvaluator> model,
                                             const std::string& directory, int interval, bool vtk)
    : ScheduledOutput(interval),
      model_(std::move(model)),
      directory_(directory),
      particles_(model_->particleModule(), directory, model_->particleRoles(), vtk),
      nodes_(model_->continuumModule(), directory, model_->nodeRoles(), vtk),
      // The Displacement conditions do work too: they are the coupled model's, not the modules'.
      particleWork_(std::in_place, model_->particleModule(), model_->particleConditions()),
      nodeWork_(std::in_place, model_->continuumModule(), model_->nodeConditions()),
      qParticles_(model_->particleModule().dofSplit().freeMap()),
      qNodes_(model_->continuumModule().dofSplit().freeMap()) {
  // The handshake damping's work needs its force G(v) at every step (EnergyBalance::update()).
  if (model_->handshakeDamping()) schedule_.setEvaluateEveryStep(true);
  for (const PhysicsModule* m : {&model_->particleModule(), &model_->continuumModule()})
    if (m->hasHistory() && m->kernel().failureVariable() >= 0)
      failures_.push_back(std::make_unique<CellFailureTable>(*m, directory));
  const PhysicsModule& particles = model_->particleModule();
  for (const auto& body : particles.points().bodies) bodies_.push_back(std::make_unique<BodyTable>(particles, body, directory));
}

bool CoupledOutputObserver::cellsDissipate() const {
  return !model_->particleModule().kernel().dissipationVariables().empty() ||
         !model_->continuumModule().kernel().dissipationVariables().empty();
}

CoupledOutputObserver::Step CoupledOutputObserver::evaluate(const Thyra::VectorBase<double>& x,
                                                            const Thyra::VectorBase<double>& xDot,
                                                            const Thyra::VectorBase<double>& xDotDot, double t) const {
  coupling::CoupledModelEvaluator::ModuleState de, fe;
  model_->moduleStates(x, &xDot, &xDotDot, t, 1.0, de, fe);
  Step s;
  const auto fields = [&](const PhysicsModule& m, const coupling::CoupledModelEvaluator::ModuleState& z) {
    return m.evaluateFields(*thyraOf(z.q), thyraOf(z.v).get(), thyraOf(z.a).get(), t);
  };
  s.particles = fields(model_->particleModule(), de);
  s.nodes = fields(model_->continuumModule(), fe);
  s.freeParticles = de.q;
  s.freeNodes = fe.q;
  s.constraint = model_->constraintEnergy(x, t, 1.0);
  s.kinetic = s.particles.energies.kinetic + s.nodes.energies.kinetic;
  s.potential = s.particles.energies.potential + s.nodes.energies.potential + s.constraint;
  s.interfaceDissipation = model_->integratorDissipation();
  s.cellDissipation = s.particles.energies.totalDissipated() + s.nodes.energies.totalDissipated();
  // The handshake damping's force on the particles (FineScaleDamping), integrated like the loads.
  if (model_->handshakeDamping()) {
    auto g = rcp(new Vector(de.v->getMap()));
    model_->dampingPower(*de.v, g.get());
    s.damping = {g, Teuchos::null};
  }
  return s;
}

std::vector<RCP<const Vector>> CoupledOutputObserver::environmentForces(const Step& s) const {
  return {environmentForce(s.particles, [&](LO i) { return model_->particleDofHeld(i); }),
          environmentForce(s.nodes, [&](LO i) { return model_->nodeDofHeld(i); })};
}

bool CoupledOutputObserver::heldDofMoves(double t0, double t1) const {
  return particleWork_->prescribedMotion(t0, t1) || nodeWork_->prescribedMotion(t0, t1);
}

void CoupledOutputObserver::observeState(const Thyra::VectorBase<double>& x,
                                            const Thyra::VectorBase<double>& xDot,
                                            const Thyra::VectorBase<double>& xDotDot, double t) {
  if (!schedule_.mustEvaluate(step_ + 1, t, lastTime(), [&](double t0, double t1) { return heldDofMoves(t0, t1); })) {
    // A step nobody writes: W_ext of each module from its loads and held values alone, at the
    // modules' displacements (no field evaluation), and the state kept (OutputSchedule).
    model_->moduleDisplacements(x, t, qParticles_, qNodes_);
    particleWork_->trial(qParticles_, t, nullptr);
    nodeWork_->trial(qNodes_, t, nullptr);
    particleWork_->accept();
    nodeWork_->accept();
    ++step_;
    schedule_.skipped(x, xDot, xDotDot, t);
    for (const auto& table : failures_) table->observe(step_, t);
    return;
  }
  const Step s = evaluate(x, xDot, xDotDot, t);
  // As in ChainOutputObserver: a refused state is not a step.
  if (model_->handshakeDamping()) {
    // Every step is evaluated: W_ext and W_damp by EnergyBalance's trapezoid over the full vectors.
    balance_.update({s.particles.q, s.nodes.q}, environmentForces(s), s.kinetic + s.potential, where(s),
                    s.interfaceDissipation + s.cellDissipation, s.damping);
  } else {
    const double work = particleWork_->total(particleWork_->trial(*s.freeParticles, t, &s.particles)) +
                        nodeWork_->total(nodeWork_->trial(*s.freeNodes, t, &s.nodes));
    recordBalance(s, work);
    particleWork_->accept();
    nodeWork_->accept();
  }
  ++step_;
  last_ = s;
  schedule_.evaluated();
  for (const auto& table : failures_) table->observe(step_, t);
  if (schedule_.writes(step_)) write(s, t);
}

std::function<std::string()> CoupledOutputObserver::where(const Step& s) const {
  return [this, &s] {
    return largestWorkDof({{&model_->particleModule(), s.particles.q.get(), s.particles.internal.get()},
                           {&model_->continuumModule(), s.nodes.q.get(), s.nodes.internal.get()}});
  };
}

void CoupledOutputObserver::recordBalance(const Step& s, double externalWork) {
  balance_.record(externalWork, s.kinetic + s.potential, where(s), s.interfaceDissipation + s.cellDissipation);
}

void CoupledOutputObserver::evaluateLast(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                         const Thyra::VectorBase<double>& xDotDot, double t) {
  const Step s = evaluate(x, xDot, xDotDot, t);
  recordBalance(s, particleWork_->total(particleWork_->localSum()) + nodeWork_->total(nodeWork_->localSum()));
  last_ = s;
  schedule_.evaluated();
}

double CoupledOutputObserver::overlapEnergy(const PhysicsModule& module, const std::vector<double>& cellWeights,
                                            const Vector& q) {
  // The coupled model's modules carry the energy partition in their kernel: its cell energy is
  // the weighted one.
  const CellKernel& kernel = module.kernel();
  const ChainTopology& topo = module.topology();
  auto root = gatherToRoot(topo, q);
  double energy = 0.0;
  if (topo.comm()->getRank() == 0) {
    auto qv = root->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (long long c = 0; c < topo.numCells(); ++c) {
      const double w = cellWeights[static_cast<size_t>(c)];
      if (!(w > 0.0 && w < 1.0)) continue;
      double e = 0.0;
      kernel.evaluateCell(c, &qv(c * module.dofsPerPoint(), 0), &e, nullptr, nullptr);
      energy += e;
    }
  }
  return energy;  // meaningful on rank 0, which writes it
}

std::vector<std::string> CoupledOutputObserver::cellColumns() const {
  const PhysicsModule* modules[] = {&model_->particleModule(), &model_->continuumModule()};
  const char* suffixes[] = {"_de", "_fe"};
  std::vector<std::string> names[2];
  for (int m = 0; m < 2; ++m) {
    const CellKernel& k = modules[m]->kernel();
    const auto all = k.historyNames();
    for (int i : k.dissipationVariables()) names[m].push_back(all[static_cast<size_t>(i)]);
  }
  // The kernels' own names (those of a single module's energy.csv), unless both modules use one.
  bool clash = false;
  for (const auto& a : names[0])
    for (const auto& b : names[1]) clash = clash || a == b;
  std::vector<std::string> columns;
  for (int m = 0; m < 2; ++m)
    for (const auto& n : names[m]) columns.push_back(clash ? n + suffixes[m] : n);
  for (const PhysicsModule* m : modules)
    if (m->kernel().failureVariable() >= 0) columns.push_back("failed_" + m->kernel().cellWord() + 's');
  return columns;
}

void CoupledOutputObserver::write(const Step& s, double t) {
  lastWritten_ = step_;
  particles_.write(step_, t, s.particles);
  nodes_.write(step_, t, s.nodes);
  for (const auto& body : bodies_) body->write(step_, t, *s.particles.q, *s.particles.v, *s.particles.internal);
  // Only written steps need the overlap parts (a gather each; collective, so before the rank test).
  const double overlapDE = overlapEnergy(model_->particleModule(), model_->layout().weights.bonds, *s.particles.q);
  const double overlapFE = overlapEnergy(model_->continuumModule(), model_->layout().weights.elements, *s.nodes.q);
  onRankZero(*model_->particleModule().topology().comm(), [&] {
    std::ostringstream row;
    if (!energy_.isOpen()) {
      energy_ = OutputFile(directory_ + "/energy.csv");
      row << "step,time,kinetic,potential,external_work,total,kinetic_de,potential_de,"
             "kinetic_fe,potential_fe,overlap_de,overlap_fe,constraint,damping_work,interface_dissipation";
      for (const std::string& name : cellColumns()) row << ',' << name;
      if (windowMoves_) row << ",window_energy";
      row << '\n';
    }
    row << std::setprecision(17);
    const double W = balance_.externalWork(), D = balance_.dampingWork(), X = balance_.exchanged();
    row << step_ << ',' << t << ',' << s.kinetic << ',' << s.potential << ',' << W << ','
        << s.kinetic + s.potential + D + s.interfaceDissipation + s.cellDissipation - W - X << ','
        << s.particles.energies.kinetic << ',' << s.particles.energies.potential << ',' << s.nodes.energies.kinetic
        << ',' << s.nodes.energies.potential << ',' << overlapDE << ',' << overlapFE << ',' << s.constraint << ','
        << D << ',' << s.interfaceDissipation;
    for (const ChainFields* f : {&s.particles, &s.nodes})
      for (double d : f->energies.dissipated) row << ',' << d;
    for (const auto& [module, f] : {std::pair{&model_->particleModule(), &s.particles}, {&model_->continuumModule(), &s.nodes}})
      if (module->kernel().failureVariable() >= 0) row << ',' << f->energies.failedCells;
    if (windowMoves_) row << ',' << X;
    row << '\n';
    energy_.write(row.str());
  });
}

double CoupledOutputObserver::leaveModel(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                         const Thyra::VectorBase<double>& xDotDot, double t) {
  departing_ = mechanicalAndDissipated(evaluate(x, xDot, xDotDot, t));
  return departing_;
}

double CoupledOutputObserver::enterModel(Teuchos::RCP<const coupling::CoupledModelEvaluator> to,
                                         const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                         const Thyra::VectorBase<double>& xDotDot, double t) {
  // W_ext of each replaced module so far (collective), carried on by the new one from rank 0.
  const double particleWork = particleWork_->total(particleWork_->localSum());
  const double nodeWork = nodeWork_->total(nodeWork_->localSum());
  particleWork_.reset();  // they refer to the replaced model's conditions
  nodeWork_.reset();
  model_ = std::move(to);
  const PhysicsModule& particles = model_->particleModule();
  const PhysicsModule& nodes = model_->continuumModule();
  particles_.changeModule(particles, model_->particleRoles());
  nodes_.changeModule(nodes, model_->nodeRoles());
  size_t table = 0;  // the same modules' cells fail as before (the same laws)
  for (const PhysicsModule* m : {&particles, &nodes})
    if (m->hasHistory() && m->kernel().failureVariable() >= 0) failures_.at(table++)->changeModule(*m);
  for (size_t b = 0; b < bodies_.size(); ++b) bodies_[b]->changeModule(particles, particles.points().bodies.at(b));
  qParticles_ = Vector(particles.dofSplit().freeMap());
  qNodes_ = Vector(nodes.dofSplit().freeMap());
  const Step s = evaluate(x, xDot, xDotDot, t);
  const bool root = particles.topology().comm()->getRank() == 0;
  particleWork_.emplace(particles, model_->particleConditions());
  nodeWork_.emplace(nodes, model_->nodeConditions());
  particleWork_->continueFrom(root ? particleWork : 0.0, *s.freeParticles, t, s.particles);
  nodeWork_->continueFrom(root ? nodeWork : 0.0, *s.freeNodes, t, s.nodes);
  const double arriving = mechanicalAndDissipated(s);
  balance_.exchange(arriving - departing_, {s.particles.q, s.nodes.q}, environmentForces(s), s.damping);
  last_ = s;
  schedule_.evaluated();
  return arriving;
}

void CoupledOutputObserver::saveCheckpoint(Checkpoint& checkpoint) const {
  checkpoint.setIntegers("output.steps", {step_, lastWritten_});
  balanceToSave().save(checkpoint, "output.energy");
  particleWork_->save(checkpoint, "output.energy.external_work.particles");
  nodeWork_->save(checkpoint, "output.energy.external_work.nodes");
  particles_.save(checkpoint, "output." + model_->particleModule().points().setName);
  nodes_.save(checkpoint, "output." + model_->continuumModule().points().setName);
}

void CoupledOutputObserver::resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x,
                                   const Thyra::VectorBase<double>& xDot, const Thyra::VectorBase<double>& xDotDot,
                                   double t) {
  const auto& steps = checkpoint.integers("output.steps");
  if (steps.size() != 2) throw InputError("checkpoint " + checkpoint.source() + ": record output.steps is not 2 integers");
  Step s = evaluate(x, xDot, xDotDot, t);
  balance_.resume(checkpoint, "output.energy", {s.particles.q, s.nodes.q}, environmentForces(s), s.damping);
  // W_ext per module and rank (a checkpoint without these records, written before they existed,
  // gives the particles' part the whole W_ext it saved).
  particleWork_->resume(checkpoint, "output.energy.external_work.particles", *s.freeParticles, t, s.particles,
                       balance_.externalWork());
  nodeWork_->resume(checkpoint, "output.energy.external_work.nodes", *s.freeNodes, t, s.nodes, 0.0);
  step_ = steps[0];
  lastWritten_ = steps[1];
  last_ = s;
  schedule_.evaluated();
  setLastTime(t);
  for (const auto& table : failures_) table->resume(step_);
  particles_.resume(checkpoint, "output." + model_->particleModule().points().setName, lastWritten_);
  nodes_.resume(checkpoint, "output." + model_->continuumModule().points().setName, lastWritten_);
  for (const auto& body : bodies_) body->resume(lastWritten_);
  const long long written = lastWritten_;
  onRankZero(*model_->particleModule().topology().comm(), [&] {
    energy_ = OutputFile::resume(directory_ + "/energy.csv", [written](long long k) { return k <= written; });
  });
}

void CoupledOutputObserver::finishFiles(const std::string& stopMessage) {
  particles_.finish(stopMessage);
  nodes_.finish(stopMessage);
  for (const auto& table : failures_) table->finish();
  for (const auto& body : bodies_) body->finish();
  onRankZero(*model_->particleModule().topology().comm(), [&] { energy_.close(); });
}

}  // namespace grainbridge::io
