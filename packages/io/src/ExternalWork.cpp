#include "grainbridge/io/ExternalWork.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"

namespace grainbridge::io {

ExternalWork::ExternalWork(const PhysicsModule& module) : ExternalWork(module, module.conditions()) {}

ExternalWork::ExternalWork(const PhysicsModule& module, const BoundaryConditionSet& conditions) : module_(module) {
  const ChainTopology& topo = module.topology();
  const DofSplit& split = module.dofSplit();
  std::vector<Dof> byLid;
  const auto entry = [&](LO lid) -> Dof& {
    for (auto& d : byLid)
      if (d.allLid == lid) return d;
    byLid.push_back(Dof{lid, split.isPrescribed(lid) ? LO(-1) : split.splitLid(lid), nullptr, {}});
    return byLid.back();
  };
  // The loads in the order of the conditions, as the model's f_ext adds them up.
  for (const auto& c : conditions.conditions()) {
    if (c.kind == DofCondition::Kind::Displacement) allHeld_.push_back(&c);
    if (!topo.ownsPoint(c.point)) continue;
    Dof& d = entry(topo.ownedDof(c.point, c.component));
    if (c.kind == DofCondition::Kind::Displacement)
      d.held = &c;
    else
      d.loads.push_back(&c);
  }
  std::sort(byLid.begin(), byLid.end(), [](const Dof& a, const Dof& b) { return a.allLid < b.allLid; });
  dofs_ = std::move(byLid);
  q_.resize(dofs_.size());
  F_.resize(dofs_.size());
  closing_.resize(dofs_.size());
}

bool ExternalWork::prescribedMotion(double t0, double t1) const {
  for (const auto* c : allHeld_)
    if (c->function->value(t0) != c->function->value(t1)) return true;
  return false;
}

void ExternalWork::sample(const Vector& x, double t, const ChainFields* fields, std::vector<double>& q,
                          std::vector<double>& F, std::vector<double>& closing) const {
  auto xv = x.getLocalViewHost(Tpetra::Access::ReadOnly);
  const bool jump = fields && nonnull(fields->internalJump);  // a cell broke at this state
  for (size_t k = 0; k < dofs_.size(); ++k) {
    const Dof& d = dofs_[k];
    if (d.held) {
      // The model's prescribed values and environment force: lambda g(t) and M a + f_int.
      q[k] = 1.0 * d.held->function->value(t);
      if (fields) {
        auto in = fields->inertia->getLocalViewHost(Tpetra::Access::ReadOnly);
        auto fi = fields->internal->getLocalViewHost(Tpetra::Access::ReadOnly);
        F[k] = in(d.allLid, 0) + fi(d.allLid, 0);
      } else {
        F[k] = std::numeric_limits<double>::quiet_NaN();  // unknown
      }
    } else {
      q[k] = xv(d.freeLid, 0);
      double f = 0.0;  // as MechanicsModelEvaluator::assembleExternal: 0, then += lambda g(t)
      for (const auto* c : d.loads) f += 1.0 * c->function->value(t);
      F[k] = f;
    }
    // The interval that ends here ends on the left limit of a held dof's reaction.
    closing[k] = jump && d.held
                     ? F[k] + fields->internalJump->getLocalViewHost(Tpetra::Access::ReadOnly)(d.allLid, 0)
                     : F[k];
  }
}

double ExternalWork::interval(const std::vector<double>& q, const std::vector<double>& closing) const {
  // The terms of EnergyBalance's dot product 1/2 (F_{n+1} + F_n) . (q_{n+1} - q_n), computed
  // the same way (0.5 F_{n+1} + 0.5 F_n, then q_{n+1} - q_n), in dof order.
  double w = 0.0;
  for (size_t k = 0; k < dofs_.size(); ++k) {
    const double dq = q[k] - lastQ_[k];
    if (dofs_[k].held && dq == 0.0) continue;  // a held dof at rest: no work, reaction not needed
    double Fn = closing[k], Fl = lastF_[k];
    if (std::isnan(Fn) && !std::isnan(Fl)) Fn = Fl;  // one end unknown: the known one for both
    if (std::isnan(Fl) && !std::isnan(Fn)) Fl = Fn;
    w += (0.5 * Fn + 0.5 * Fl) * dq;
  }
  return w;
}

double ExternalWork::trial(const Vector& x, double t, const ChainFields* fields) const {
  sample(x, t, fields, q_, F_, closing_);
  return first_ ? local_ : local_ + interval(q_, closing_);
}

void ExternalWork::accept() {
  if (!first_) local_ += interval(q_, closing_);
  first_ = false;
  lastQ_ = q_;
  lastF_ = F_;
}

double ExternalWork::total(double local) const {
  double sum = 0.0;
  Teuchos::reduceAll<int, double>(*module_.topology().comm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(sum));
  return sum;
}

void ExternalWork::save(Checkpoint& checkpoint, const std::string& name) const {
  const auto& comm = *module_.topology().comm();
  std::vector<double> all(static_cast<size_t>(comm.getSize()), 0.0);
  Teuchos::gatherAll<int, double>(comm, 1, &local_, comm.getSize(), all.data());
  checkpoint.setReals(name, all);
}

void ExternalWork::resume(const Checkpoint& checkpoint, const std::string& name, const Vector& x, double t,
                          const ChainFields& fields, double olderTotal) {
  const auto& comm = *module_.topology().comm();
  const int rank = comm.getRank();
  double local = 0.0;
  if (!checkpoint.has(name)) {
    local = rank == 0 ? olderTotal : 0.0;
  } else {
    const auto& all = checkpoint.reals(name);
    if (static_cast<int>(all.size()) == comm.getSize()) {
      local = all[static_cast<size_t>(rank)];
    } else {
      double sum = 0.0;
      for (double w : all) sum += w;
      local = rank == 0 ? sum : 0.0;
    }
  }
  continueFrom(local, x, t, fields);
}

void ExternalWork::continueFrom(double local, const Vector& x, double t, const ChainFields& fields) {
  local_ = local;
  first_ = true;
  trial(x, t, &fields);
  accept();
}

}  // namespace grainbridge::io
