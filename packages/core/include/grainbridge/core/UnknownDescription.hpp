#pragma once
/// \file UnknownDescription.hpp
/// \brief Names an entry of a model's unknown vector x in the words of the scene (module, dof,
/// point), so that a solver that finds a bad entry can say where it is.

#include <string>

#include <Teuchos_Comm.hpp>

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief Implemented by the model evaluators of grainbridge next to Thyra::ModelEvaluator.
///
/// A solver holds only a Thyra::ModelEvaluator; it asks for this interface with a dynamic_cast
/// and falls back to the bare index of x when the model does not provide it.
class UnknownDescription {
 public:
  virtual ~UnknownDescription() = default;
  /// The entry of x with global id \p xGid, which this rank owns, e.g. "DE chain: dof y of
  /// particle 17".
  virtual std::string describeOwnedUnknown(GO xGid) const = 0;
};

/// The description of entry \p xGid of x on every rank: the rank that owns it (\p ownedHere)
/// describes it with \p model and sends the text to the others. "free dof <xGid>" if \p model is
/// null. Collective over \p comm.
std::string describeUnknown(const Teuchos::Comm<int>& comm, const UnknownDescription* model, GO xGid,
                            bool ownedHere);

}  // namespace grainbridge
