#include "grainbridge/io/ModuleOutput.hpp"

#include <stdexcept>

#include <Teuchos_CommHelpers.hpp>

#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/io/VtkPointSetWriter.hpp"

namespace grainbridge::io {

namespace {

/// Every point's values of \p v on rank 0 (empty on the others): on one rank \p v's own entries,
/// else a gathered vector's, which the returned ArrayRCP keeps alive; no copy into a
/// std::vector (at 1e6 points the copies of a written step's q and f were 48 MB).
Teuchos::ArrayRCP<const double> rootValues(const ChainTopology& topology, const Vector& v) {
  if (topology.comm()->getSize() == 1) return v.getData(0);
  auto root = gatherToRoot(topology, v);
  if (topology.comm()->getRank() != 0) return {};
  return root->getData(0);
}

}  // namespace

RCP<Vector> gatherToRoot(const ChainTopology& topology, const Vector& v) {
  auto root = rcp(new Vector(topology.rootDofMap()));
  root->doImport(v, *topology.rootImporter(), Tpetra::INSERT);
  return root;
}

PointTableLayout ModuleOutput::tableLayout(const PointDescription& points) {
  PointTableLayout table;
  constexpr size_t n = sizeof(table.displacementColumns) / sizeof(table.displacementColumns[0]);
  if (points.displacementNames.size() != n || points.forceNames.size() != n)
    throw std::logic_error("io: the point table has " + std::to_string(n) + " displacement and force columns; " +
                           points.setName + " name " + std::to_string(points.displacementNames.size()) + " and " +
                           std::to_string(points.forceNames.size()));
  table.fileName = points.setName + ".csv";
  for (size_t k = 0; k < n; ++k) {
    table.displacementColumns[k] = points.displacementNames[k];
    table.forceColumns[k] = points.forceNames[k];
  }
  return table;
}

ModuleOutput::ModuleOutput(const PhysicsModule& module, const std::string& directory,
                           std::vector<std::string> roles, bool vtk)
    : topology_(&module.topology()) {
  PointSet points = PointSet::of(module, std::move(roles));
  cellsCanFail_ = points.cellsCanFail();
  writers_.push_back(std::make_unique<PointTableWriter>(directory, tableLayout(module.points()), points));
  if (vtk) writers_.push_back(std::make_unique<VtkPointSetWriter>(directory, std::move(points)));
}

void ModuleOutput::changeModule(const PhysicsModule& module, std::vector<std::string> roles) {
  topology_ = &module.topology();
  PointSet points = PointSet::of(module, std::move(roles));
  cellsCanFail_ = points.cellsCanFail();
  for (const auto& w : writers_) w->setPoints(points);
}

std::vector<int> ModuleOutput::rootCellFailures(const std::vector<CellFailure>& owned) const {
  if (!cellsCanFail_) return {};
  // One code per cell summed onto rank 0: each cell is owned by one rank, and a written step
  // writes every point anyway.
  const auto cells = static_cast<size_t>(topology_->numCells());
  std::vector<int> local(cells, 0);
  for (const CellFailure& failure : owned) local[static_cast<size_t>(failure.cell)] = failure.mode;
  if (topology_->comm()->getSize() == 1) return local;
  std::vector<int> root(cells, 0);
  Teuchos::reduce<int, int>(local.data(), root.data(), static_cast<int>(cells), Teuchos::REDUCE_SUM, 0,
                            *topology_->comm());
  if (topology_->comm()->getRank() != 0) return {};
  return root;
}

void ModuleOutput::write(long long step, double t, const ChainFields& fields) {
  const auto q = rootValues(*topology_, *fields.q);
  const auto f = rootValues(*topology_, *fields.internal);
  const std::vector<int> failures = rootCellFailures(fields.failures);
  onRankZero(*topology_->comm(), [&] {
    for (const auto& w : writers_) w->write(step, t, q(), f(), failures);
  });
}

void ModuleOutput::save(Checkpoint& checkpoint, const std::string& name) const {
  if (topology_->comm()->getRank() != 0) return;
  for (size_t k = 0; k < writers_.size(); ++k) writers_[k]->save(checkpoint, name + "." + std::to_string(k));
}

void ModuleOutput::resume(const Checkpoint& checkpoint, const std::string& name, long long lastWritten) {
  onRankZero(*topology_->comm(), [&] {
    for (size_t k = 0; k < writers_.size(); ++k) writers_[k]->resume(checkpoint, name + "." + std::to_string(k), lastWritten);
  });
}

void ModuleOutput::finish(const std::string& stopMessage) {
  onRankZero(*topology_->comm(), [&] {
    for (const auto& w : writers_) w->finish(stopMessage);
  });
}

}  // namespace grainbridge::io
