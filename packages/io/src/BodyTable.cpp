#include "grainbridge/io/BodyTable.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/RankZero.hpp"

namespace grainbridge::io {

BodyTable::BodyTable(const PhysicsModule& model, PointDescription::Body body, const std::string& directory)
    : model_(&model), body_(std::move(body)), path_(directory + "/" + fileName(body_)) {}

void BodyTable::write(long long step, double t, const Vector& q, const Vector& v, const Vector& fint) {
  const ChainTopology& topo = model_->topology();
  // [q_x(body), v_x(body), f_int,x(body), q_x(target)] from their owners.
  double local[4] = {0, 0, 0, 0}, all[4] = {0, 0, 0, 0};
  if (topo.ownsPoint(body_.point)) {
    const LO lid = topo.ownedDof(body_.point, 0);
    local[0] = q.getLocalViewHost(Tpetra::Access::ReadOnly)(lid, 0);
    local[1] = v.getLocalViewHost(Tpetra::Access::ReadOnly)(lid, 0);
    local[2] = fint.getLocalViewHost(Tpetra::Access::ReadOnly)(lid, 0);
  }
  if (topo.ownsPoint(body_.target))
    local[3] = q.getLocalViewHost(Tpetra::Access::ReadOnly)(topo.ownedDof(body_.target, 0), 0);
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, 4, local, all);
  const double d = body_.direction;
  onRankZero(*topo.comm(), [&] {
    std::ostringstream row;
    if (!file_.isOpen()) {
      file_ = OutputFile(path_);  // checked writes, links not followed (issue 17)
      row << kHeader << '\n';
    }
    // The contact pushes the body back (along -direction) with -f_int: F = direction * f_int.
    // (+ 0.0 writes a zero as 0, not -0.)
    row << std::setprecision(17) << step << ',' << t << ',' << d * all[0] + 0.0 << ',' << d * all[1] + 0.0 << ','
        << d * all[2] + 0.0 << ',' << d * (all[0] - all[3]) - body_.gap << '\n';
    file_.write(row.str());
  });
}

void BodyTable::resume(long long written) {
  onRankZero(*model_->topology().comm(),
             [&] { file_ = OutputFile::resume(path_, [written](long long s) { return s <= written; }); });
}

void BodyTable::changeModule(const PhysicsModule& model, PointDescription::Body body) {
  if (body.name != body_.name) throw std::logic_error("BodyTable: body " + body_.name + " cannot become " + body.name);
  model_ = &model;
  body_ = std::move(body);
}

void BodyTable::finish() {
  onRankZero(*model_->topology().comm(), [&] { file_.close(); });
}

}  // namespace grainbridge::io
