#include "grainbridge/io/BlowUpLocation.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Vector.hpp>

namespace grainbridge::io {

std::string largestWorkDof(const std::vector<ModuleWork>& modules) {
  if (modules.empty()) return "";
  const auto& comm = *modules.front().module->topology().comm();
  // Local largest work and its (module, dof), then the largest over the ranks; ties go to the
  // first module and the lowest dof, so every rank names the same one.
  double largest = -1.0;
  long long where = std::numeric_limits<long long>::max();
  constexpr long long kModuleStride = 1LL << 52;
  for (size_t m = 0; m < modules.size(); ++m) {
    auto q = modules[m].q->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto f = modules[m].internal->getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto& map = *modules[m].q->getMap();
    for (size_t i = 0; i < q.extent(0); ++i) {
      double w = std::abs(f(i, 0) * q(i, 0));
      if (!std::isfinite(w)) w = std::numeric_limits<double>::infinity();
      const long long key = static_cast<long long>(m) * kModuleStride + map.getGlobalElement(static_cast<LO>(i));
      if (w > largest || (w == largest && key < where)) {
        largest = w;
        where = key;
      }
    }
  }
  double globalLargest = 0.0;
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_MAX, largest, Teuchos::outArg(globalLargest));
  long long globalWhere = 0;
  Teuchos::reduceAll<int, long long>(comm, Teuchos::REDUCE_MIN,
                                     largest == globalLargest ? where : std::numeric_limits<long long>::max(),
                                     Teuchos::outArg(globalWhere));
  if (globalWhere == std::numeric_limits<long long>::max()) return "";
  std::ostringstream os;
  os << modules[static_cast<size_t>(globalWhere / kModuleStride)].module->describeDof(globalWhere % kModuleStride)
     << " (|f_int q| = " << globalLargest << " J)";
  return os.str();
}

}  // namespace grainbridge::io
