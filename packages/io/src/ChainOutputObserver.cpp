#include "grainbridge/io/ChainOutputObserver.hpp"

#include <cmath>
#include <iomanip>

#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::io {

ChainOutputObserver::ChainOutputObserver(Teuchos::RCP<const MechanicsModelEvaluator> model,
                                         const std::string& directory, PointTableLayout layout,
                                         int interval)
    : model_(std::move(model)),
      layout_(std::move(layout)),
      interval_(std::max(1, interval)),
      directory_(directory) {
  const ChainTopology& topo = model_->topology();
  Vector role(topo.ownedDofMap());
  {
    auto r = role.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < r.extent(0); ++i)
      r(i, 0) = model_->dofSplit().isPrescribed(static_cast<LO>(i)) ? 1.0 : 0.0;
  }
  auto rootRole = gather(role);
  if (topo.comm()->getRank() == 0) {
    auto r = rootRole->getLocalViewHost(Tpetra::Access::ReadOnly);
    rolePrescribed_.assign(topo.numPoints(), 0);
    for (long long p = 0; p < topo.numPoints(); ++p)
      for (int k = 0; k < kDofsPerPoint; ++k)
        if (r(p * kDofsPerPoint + k, 0) != 0.0) rolePrescribed_[p] = 1;
  }
}

void ChainOutputObserver::open() {
  if (points_.is_open()) return;
  points_.open(directory_ + "/" + layout_.fileName);
  energy_.open(directory_ + "/energy.csv");
  if (!points_ || !energy_) throw RunError("cannot write into output directory " + directory_);
  {
    points_ << "step,time,id,x0";
    for (const auto& c : layout_.displacementColumns) points_ << "," << c;
    for (const auto& c : layout_.forceColumns) points_ << "," << c;
    points_ << ",role\n";
    energy_ << "step,time,kinetic,potential,external_work,total\n";
    points_ << std::setprecision(17);
    energy_ << std::setprecision(17);
  }
}

RCP<Vector> ChainOutputObserver::gather(const Vector& v) const {
  const ChainTopology& topo = model_->topology();
  auto root = rcp(new Vector(topo.rootDofMap()));
  root->doImport(v, *topo.rootImporter(), Tpetra::INSERT);
  return root;
}

RCP<Vector> ChainOutputObserver::environmentForce(const ChainFields& f) const {
  auto F = rcp(new Vector(*f.external, Teuchos::Copy));
  auto Fv = F->getLocalViewHost(Tpetra::Access::ReadWrite);
  auto in = f.inertia->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto fi = f.internal->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < Fv.extent(0); ++i)
    if (model_->dofSplit().isPrescribed(static_cast<LO>(i))) Fv(i, 0) = in(i, 0) + fi(i, 0);
  return F;
}

void ChainOutputObserver::observeSolution(const Thyra::VectorBase<double>& x) {
  observeSolution(x, lastTime_);
}

void ChainOutputObserver::observeSolution(const Thyra::VectorBase<double>& x, double t) {
  auto zero = x.clone_v();
  Thyra::assign(zero.ptr(), 0.0);
  observeSolution(x, *zero, *zero, t);
}

void ChainOutputObserver::observeSolution(const Thyra::VectorBase<double>& x,
                                          const Thyra::VectorBase<double>& xDot, double t) {
  auto zero = x.clone_v();
  Thyra::assign(zero.ptr(), 0.0);
  observeSolution(x, xDot, *zero, t);
}

void ChainOutputObserver::observeSolution(const Thyra::VectorBase<double>& x,
                                          const Thyra::VectorBase<double>& xDot,
                                          const Thyra::VectorBase<double>& xDotDot, double t) {
  ChainFields f = model_->evaluateFields(x, &xDot, &xDotDot, t);
  auto F = environmentForce(f);
  ++step_;
  if (step_ > 0) {
    // W += 1/2 (F_n + F_{n+1}) . (q_{n+1} - q_n)
    Vector dq(*f.q, Teuchos::Copy), Fm(*F, Teuchos::Copy);
    dq.update(-1.0, *last_.q, 1.0);
    Fm.update(0.5, *lastEnvForce_, 0.5);
    externalWork_ += Fm.dot(dq);
  }
  const double mech = f.energies.kinetic + f.energies.potential;
  const double total = mech - externalWork_;
  if (step_ == 0) total0_ = total;
  maxMechanical_ = std::max(maxMechanical_, std::abs(mech));
  maxTotalError_ = std::max(maxTotalError_, std::abs(total - total0_));
  last_ = f;
  lastEnvForce_ = F;
  lastTime_ = t;
  if (step_ % interval_ == 0) write(f, t);
}

double ChainOutputObserver::maxRelativeEnergyError() const {
  return maxMechanical_ > 0.0 ? maxTotalError_ / maxMechanical_ : maxTotalError_;
}

void ChainOutputObserver::write(const ChainFields& f, double t) {
  lastWritten_ = step_;
  auto q = gather(*f.q);
  auto fi = gather(*f.internal);
  if (model_->topology().comm()->getRank() != 0) return;
  open();
  auto qv = q->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto fv = fi->getLocalViewHost(Tpetra::Access::ReadOnly);
  const CellKernel& kernel = model_->kernel();
  for (long long p = 0; p < model_->topology().numPoints(); ++p) {
    points_ << step_ << ',' << t << ',' << p << ',' << kernel.pointPosition(p);
    for (int k = 0; k < kDofsPerPoint; ++k) points_ << ',' << qv(p * kDofsPerPoint + k, 0);
    for (int k = 0; k < kDofsPerPoint; ++k) points_ << ',' << fv(p * kDofsPerPoint + k, 0);
    points_ << ',' << (rolePrescribed_[p] ? "prescribed" : "free") << '\n';
  }
  const double T = f.energies.kinetic, U = f.energies.potential;
  energy_ << step_ << ',' << t << ',' << T << ',' << U << ',' << externalWork_ << ','
          << T + U - externalWork_ << '\n';
}

void ChainOutputObserver::finish() {
  if (step_ >= 0 && lastWritten_ != step_) write(last_, lastTime_);
  if (points_.is_open()) points_.flush();
  if (energy_.is_open()) energy_.flush();
}

}  // namespace grainbridge::io
