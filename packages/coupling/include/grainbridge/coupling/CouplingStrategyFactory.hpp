#pragma once
/// \file CouplingStrategyFactory.hpp
/// \brief Coupling -> Strategy by name.

#include <memory>
#include <string>
#include <vector>

#include "grainbridge/coupling/CouplingStrategy.hpp"

namespace grainbridge::coupling {

/// \brief Creates the strategy a scene names. A new strategy is one class, one entry in
/// names() / create(), and (if it reads a sublist of its own) that sublist's valid parameters in
/// CoupledModelEvaluator::getValidParameters(); the other strategies are untouched.
class CouplingStrategyFactory {
 public:
  static std::vector<std::string> names();
  /// \param coupling the scene's (validated) Coupling list; reads its "Strategy".
  static std::unique_ptr<CouplingStrategy> create(Teuchos::ParameterList& coupling);
};

}  // namespace grainbridge::coupling
