#include "grainbridge/core/UnknownDescription.hpp"

#include <Teuchos_CommHelpers.hpp>

namespace grainbridge {

std::string describeUnknown(const Teuchos::Comm<int>& comm, const UnknownDescription* model, GO xGid,
                            bool ownedHere) {
  const std::string fallback = "free dof " + std::to_string(xGid);
  if (model == nullptr) return fallback;
  // The owner with the lowest rank sends its text (its length first).
  int owner = 0;
  Teuchos::reduceAll<int, int>(comm, Teuchos::REDUCE_MIN, ownedHere ? comm.getRank() : comm.getSize(),
                               Teuchos::outArg(owner));
  if (owner == comm.getSize()) return fallback;
  std::string text = comm.getRank() == owner ? model->describeOwnedUnknown(xGid) + " (" + fallback + ")" : "";
  int length = static_cast<int>(text.size());
  Teuchos::broadcast<int, int>(comm, owner, Teuchos::outArg(length));
  text.resize(static_cast<size_t>(length));
  if (length > 0) Teuchos::broadcast<int, char>(comm, owner, length, text.data());
  return text;
}

}  // namespace grainbridge
