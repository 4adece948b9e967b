#include "grainbridge/coupling/WindowGrowthRule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/RefinementCriterionRegistry.hpp"

namespace grainbridge::coupling {

Teuchos::RCP<const Teuchos::ParameterList> WindowGrowthRule::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Refinement"));
  const auto& registry = refinementCriterionRegistry();
  std::string doc;
  for (const auto& name : registry.names()) doc += (doc.empty() ? "" : "; ") + name + ": " + registry.at(name, "Criterion").description;
  Teuchos::setStringToIntegralParameter<int>("Criterion", registry.names().front(), doc,
                                             Teuchos::Array<std::string>(registry.names())(), valid.get());
  for (const auto& name : registry.names()) valid->setParameters(*registry.at(name, "Criterion").validParameters());
  valid->set("Buffer Elements", 2, "Whole elements (>= 1) kept between the criterion's front and the continuum");
  valid->set("Check Interval", 1,
             "Steps (>= 1) between two checks of the criterion during a run (the front must not cross the "
             "buffer in that many steps)");
  return valid;
}

WindowGrowthRule::WindowGrowthRule(Teuchos::ParameterList& list, const CoupledModelEvaluator& model) {
  validateAndSetDefaults(list, *getValidParameters());
  const std::string name = list.get<std::string>("Criterion");
  // An entry of another criterion would be ignored: refused, as a strategy's foreign sublist is.
  const auto& registry = refinementCriterionRegistry();
  const auto own = registry.at(name, parameterPath(list, "Criterion")).validParameters();
  for (const auto& other : registry.names()) {
    if (other == name) continue;
    const auto theirs = registry.at(other, "Criterion").validParameters();
    for (auto it = theirs->begin(); it != theirs->end(); ++it) {
      const std::string& entry = theirs->name(it);
      if (!own->isParameter(entry) && list.isParameter(entry) && !list.getEntry(entry).isDefault())
        throw InputError(parameterPath(list, entry) + " belongs to Criterion = \"" + other + "\", not to \"" + name +
                         "\": remove it or choose that criterion");
    }
  }
  criterion_ = refinementCriterionRegistry().create(name, parameterPath(list, "Criterion"), list);
  buffer_ = getIntInRange(list, "Buffer Elements", 1, std::numeric_limits<int>::max());
  checkInterval_ = getIntInRange(list, "Check Interval", 1, std::numeric_limits<int>::max());
  criterion_->requireApplicable(model);
}

double WindowGrowthRule::front(const CoupledModelEvaluator& model, const Thyra::VectorBase<double>& x,
                               const Thyra::VectorBase<double>& xDot, double t) const {
  CoupledModelEvaluator::ModuleState particles, nodes;
  model.moduleStates(x, &xDot, nullptr, t, 1.0, particles, nodes);
  return criterion_->front(model, particles, nodes, t);
}

int WindowGrowthRule::elementsToGrow(const CoupledModelEvaluator& model, const Thyra::VectorBase<double>& x,
                                     const Thyra::VectorBase<double>& xDot, double t) const {
  return elementsFor(model, front(model, x, xDot, t));
}

int WindowGrowthRule::elementsFor(const CoupledModelEvaluator& model, double f) const {
  if (!(f > -std::numeric_limits<double>::infinity())) return 0;
  // Where the continuum begins: the node of smallest s, and its element's length (every rank
  // knows every node's reference position).
  const PhysicsModule& fe = model.continuumModule();
  const ContinuumSide& side = model.continuumSide();
  long long first = 0;
  double s0 = std::numeric_limits<double>::infinity();
  for (long long a = 0; a < fe.numPoints(); ++a) {
    double xa[3] = {0, 0, 0};
    fe.referencePosition(a, xa);
    if (side.s(xa[0]) < s0) {
      s0 = side.s(xa[0]);
      first = a;
    }
  }
  double x0[3] = {0, 0, 0}, x1[3] = {0, 0, 0};
  fe.referencePosition(first, x0);
  fe.referencePosition(first == 0 ? 1 : first - 1, x1);
  const double h = std::abs(x1[0] - x0[0]);
  // ceil, with a tolerance of round-off in the positions: a front exactly B elements away needs
  // no growth.
  const double elements = (f + buffer_ * h - s0) / h;
  return elements <= 1e-9 ? 0 : static_cast<int>(std::ceil(elements - 1e-9));
}

}  // namespace grainbridge::coupling
