#include "grainbridge/core/TopologyChange.hpp"

#include <numeric>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge {

TopologyChange::TopologyChange(long long newNumPoints, std::vector<long long> oldToNew)
    : oldToNew_(std::move(oldToNew)) {
  if (newNumPoints < 1)
    throw InputError("topology change: the new layout has " + std::to_string(newNumPoints) +
                     " points; it needs at least 1");
  newToOld_.assign(static_cast<size_t>(newNumPoints), -1);
  for (size_t p = 0; p < oldToNew_.size(); ++p) {
    const long long q = oldToNew_[p];
    if (q == -1) continue;
    if (q < -1 || q >= newNumPoints)
      throw InputError("topology change: old point " + std::to_string(p) + " maps onto point " +
                       std::to_string(q) + ", which does not exist in the new layout (allowed: -1 for " +
                       "removed, or 0 to " + std::to_string(newNumPoints - 1) + ")");
    long long& back = newToOld_[static_cast<size_t>(q)];
    if (back >= 0)
      throw InputError("topology change: old points " + std::to_string(back) + " and " + std::to_string(p) +
                       " both map onto new point " + std::to_string(q) + " (the map must be one-to-one)");
    back = static_cast<long long>(p);
    ++numKept_;
  }
}

TopologyChange TopologyChange::appended(long long oldNumPoints, long long k) {
  if (oldNumPoints < 1 || k < 0)
    throw InputError("topology change: cannot grow a chain of " + std::to_string(oldNumPoints) + " points by " +
                     std::to_string(k) + " (allowed: at least 1 point, k >= 0)");
  std::vector<long long> map(static_cast<size_t>(oldNumPoints));
  std::iota(map.begin(), map.end(), 0LL);
  return TopologyChange(oldNumPoints + k, std::move(map));
}

TopologyChange TopologyChange::removedFromEnd(long long oldNumPoints, long long k) {
  if (k < 0 || k >= oldNumPoints)
    throw InputError("topology change: cannot remove " + std::to_string(k) + " of the " +
                     std::to_string(oldNumPoints) + " points of a chain (allowed: 0 to " +
                     std::to_string(oldNumPoints - 1) + ")");
  std::vector<long long> map(static_cast<size_t>(oldNumPoints), -1);
  std::iota(map.begin(), map.end() - k, 0LL);
  return TopologyChange(oldNumPoints - k, std::move(map));
}

long long TopologyChange::oldCell(long long c) const {
  const long long a = oldPoint(c), b = oldPoint(c + 1);
  return a >= 0 && b == a + 1 ? a : -1;
}

long long TopologyChange::newCell(long long c) const {
  const long long a = newPoint(c), b = newPoint(c + 1);
  return a >= 0 && b == a + 1 ? a : -1;
}

BoundaryConditionSet TopologyChange::mapConditions(const BoundaryConditionSet& conditions) const {
  BoundaryConditionSet mapped;
  for (DofCondition c : conditions.conditions()) {
    if (c.point < 0 || c.point >= oldNumPoints())
      throw InputError("topology change: condition '" + c.name + "' acts on point " + std::to_string(c.point) +
                       ", which the old layout (" + std::to_string(oldNumPoints()) + " points) does not have");
    const long long q = newPoint(c.point);
    if (q < 0)
      throw InputError("topology change: condition '" + c.name + "' acts on point " + std::to_string(c.point) +
                       ", which is removed; drop or move the condition first");
    c.point = q;
    mapped.add(c);
  }
  mapped.checkConsistency(newNumPoints());
  return mapped;
}

void TopologyChange::checkSizes(long long oldNumPoints, long long newNumPoints, const std::string& what) const {
  if (oldNumPoints != this->oldNumPoints() || newNumPoints != this->newNumPoints())
    throw InputError("topology change: " + what + " have " + std::to_string(oldNumPoints) + " and " +
                     std::to_string(newNumPoints) + " points, but the id map is one of " +
                     std::to_string(this->oldNumPoints()) + " old points onto " +
                     std::to_string(this->newNumPoints()) + " new ones");
}

}  // namespace grainbridge
