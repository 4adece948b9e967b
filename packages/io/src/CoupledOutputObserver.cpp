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
    : model_(std::move(model)),
      interval_(std::max(1, interval)),
      directory_(directory),
      particles_(model_->particleModule(), directory, model_->particleRoles(), vtk),
      nodes_(model_->continuumModule(), directory, model_->nodeRoles(), vtk) {
  for (const PhysicsModule* m : {&model_->particleModule(), &model_->continuumModule()})
    if (m->hasHistory() && m->kernel().failureVariable() >= 0)
      failures_.push_back(std::make_unique<CellFailureTable>(*m, directory));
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

void CoupledOutputObserver::observeState(const Thyra::VectorBase<double>& x,
                                            const Thyra::VectorBase<double>& xDot,
                                            const Thyra::VectorBase<double>& xDotDot, double t) {
  const Step s = evaluate(x, xDot, xDotDot, t);
  // As in ChainOutputObserver: a refused state is not a step.
  balance_.update({s.particles.q, s.nodes.q}, environmentForces(s), s.kinetic + s.potential, [&] {
                    return largestWorkDof({{&model_->particleModule(), s.particles.q.get(), s.particles.internal.get()},
                                           {&model_->continuumModule(), s.nodes.q.get(), s.nodes.internal.get()}});
                  },
                  s.interfaceDissipation + s.cellDissipation, s.damping);
  ++step_;
  last_ = s;
  for (const auto& table : failures_) table->observe(step_, t);
  if (step_ % interval_ == 0) write(s, t);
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
  particles_.write(step_, t, *s.particles.q, *s.particles.internal);
  nodes_.write(step_, t, *s.nodes.q, *s.nodes.internal);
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
      row << '\n';
    }
    row << std::setprecision(17);
    const double W = balance_.externalWork(), D = balance_.dampingWork();
    row << step_ << ',' << t << ',' << s.kinetic << ',' << s.potential << ',' << W << ','
        << s.kinetic + s.potential + D + s.interfaceDissipation + s.cellDissipation - W << ','
        << s.particles.energies.kinetic << ',' << s.particles.energies.potential << ',' << s.nodes.energies.kinetic
        << ',' << s.nodes.energies.potential << ',' << overlapDE << ',' << overlapFE << ',' << s.constraint << ','
        << D << ',' << s.interfaceDissipation;
    for (const ChainFields* f : {&s.particles, &s.nodes})
      for (double d : f->energies.dissipated) row << ',' << d;
    for (const auto& [module, f] : {std::pair{&model_->particleModule(), &s.particles}, {&model_->continuumModule(), &s.nodes}})
      if (module->kernel().failureVariable() >= 0) row << ',' << f->energies.failedCells;
    row << '\n';
    energy_.write(row.str());
  });
}

void CoupledOutputObserver::saveCheckpoint(Checkpoint& checkpoint) const {
  checkpoint.setIntegers("output.steps", {step_, lastWritten_});
  balance_.save(checkpoint, "output.energy");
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
  step_ = steps[0];
  lastWritten_ = steps[1];
  last_ = s;
  setLastTime(t);
  for (const auto& table : failures_) table->resume(step_);
  particles_.resume(checkpoint, "output." + model_->particleModule().points().setName, lastWritten_);
  nodes_.resume(checkpoint, "output." + model_->continuumModule().points().setName, lastWritten_);
  const long long written = lastWritten_;
  onRankZero(*model_->particleModule().topology().comm(), [&] {
    energy_ = OutputFile::resume(directory_ + "/energy.csv", [written](long long k) { return k <= written; });
  });
}

void CoupledOutputObserver::finish(const std::string& stopMessage) {
  if (step_ >= 0 && lastWritten_ != step_) write(last_, lastTime());
  particles_.finish(stopMessage);
  nodes_.finish(stopMessage);
  for (const auto& table : failures_) table->finish();
  onRankZero(*model_->particleModule().topology().comm(), [&] { energy_.close(); });
}

}  // namespace grainbridge::io
