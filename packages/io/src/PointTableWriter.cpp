#include "grainbridge/io/PointTableWriter.hpp"

#include <iomanip>

#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::io {

RCP<Vector> gatherToRoot(const ChainTopology& topology, const Vector& v) {
  auto root = rcp(new Vector(topology.rootDofMap()));
  root->doImport(v, *topology.rootImporter(), Tpetra::INSERT);
  return root;
}

PointTableWriter::PointTableWriter(const ChainTopology& topology, const CellKernel& kernel,
                                   std::string directory, PointTableLayout layout,
                                   std::vector<std::string> roles)
    : topology_(topology),
      kernel_(kernel),
      directory_(std::move(directory)),
      layout_(std::move(layout)),
      roles_(std::move(roles)) {}

void PointTableWriter::write(long long step, double t, const Vector& displacement, const Vector& force) {
  auto q = gatherToRoot(topology_, displacement);
  auto f = gatherToRoot(topology_, force);
  if (topology_.comm()->getRank() != 0) return;
  if (!file_.is_open()) {
    file_.open(directory_ + "/" + layout_.fileName);
    if (!file_) throw RunError("cannot write into output directory " + directory_);
    file_ << "step,time,id,x0";
    for (const auto& c : layout_.displacementColumns) file_ << "," << c;
    for (const auto& c : layout_.forceColumns) file_ << "," << c;
    file_ << ",role\n" << std::setprecision(17);
  }
  auto qv = q->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto fv = f->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (long long p = 0; p < topology_.numPoints(); ++p) {
    file_ << step << ',' << t << ',' << p << ',' << kernel_.pointPosition(p);
    for (int k = 0; k < kDofsPerPoint; ++k) file_ << ',' << qv(p * kDofsPerPoint + k, 0);
    for (int k = 0; k < kDofsPerPoint; ++k) file_ << ',' << fv(p * kDofsPerPoint + k, 0);
    file_ << ',' << roles_[static_cast<size_t>(p)] << '\n';
  }
}

void PointTableWriter::flush() {
  if (file_.is_open()) file_.flush();
}

}  // namespace grainbridge::io
