#include "grainbridge/io/ModuleOutput.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/io/VtkPointSetWriter.hpp"

namespace grainbridge::io {

namespace {

/// The values of a vector gathered on rank 0 (empty elsewhere).
std::vector<double> rootValues(const ChainTopology& topology, const Vector& v) {
  auto root = gatherToRoot(topology, v);
  if (topology.comm()->getRank() != 0) return {};
  auto data = root->getData(0);
  return std::vector<double>(data.begin(), data.end());
}

/// "particles.csv" -> "particles".
std::string baseName(const std::string& fileName) {
  const auto dot = fileName.rfind('.');
  return dot == std::string::npos ? fileName : fileName.substr(0, dot);
}

}  // namespace

RCP<Vector> gatherToRoot(const ChainTopology& topology, const Vector& v) {
  auto root = rcp(new Vector(topology.rootDofMap()));
  root->doImport(v, *topology.rootImporter(), Tpetra::INSERT);
  return root;
}

ModuleOutput::ModuleOutput(const MechanicsModelEvaluator& module, const std::string& directory,
                           std::vector<std::string> roles, const PointTableLayout& table, bool vtk)
    : topology_(module.topology()) {
  PointSet points = PointSet::of(module, baseName(table.fileName), std::move(roles));
  writers_.push_back(std::make_unique<PointTableWriter>(directory, table, points));
  if (vtk) writers_.push_back(std::make_unique<VtkPointSetWriter>(directory, std::move(points)));
}

void ModuleOutput::write(long long step, double t, const Vector& displacement, const Vector& force) {
  const auto q = rootValues(topology_, displacement);
  const auto f = rootValues(topology_, force);
  onRankZero(*topology_.comm(), [&] {
    for (const auto& w : writers_) w->write(step, t, q, f);
  });
}

void ModuleOutput::finish(const std::string& stopMessage) {
  onRankZero(*topology_.comm(), [&] {
    for (const auto& w : writers_) w->finish(stopMessage);
  });
}

}  // namespace grainbridge::io
