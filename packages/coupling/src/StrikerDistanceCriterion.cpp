/// \file StrikerDistanceCriterion.cpp
/// \brief Refinement criterion "Striker Distance": grains are needed within a distance of a
/// striking body.

#include <limits>

#include <Teuchos_CommHelpers.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/RefinementCriterionRegistry.hpp"

namespace grainbridge::coupling {

namespace {

/// \brief Every point within Distance of a striking body's centre, toward the continuum: the
/// front is s(X_b + u_b) + Distance for the body's reference position X_b and axial displacement
/// u_b (PointDescription::bodies of the particle module), the largest over the bodies. A body
/// approaches from the particles' side (CoupledModelEvaluator refuses the other), so the front
/// moves toward the continuum as the body pushes into the chain.
class StrikerDistanceCriterion final : public RefinementCriterion {
 public:
  explicit StrikerDistanceCriterion(const Teuchos::ParameterList& list)
      : distance_(getGivenPositive(list, "Distance")), path_(parameterPath(list, "Criterion")) {}

  void requireApplicable(const CoupledModelEvaluator& model) const override {
    if (model.particleModule().points().bodies.empty())
      throw InputError(path_ + " = \"Striker Distance\" needs a striking body (Discrete Elements -> Striker); "
                       "the scene has none: use \"Axial Strain\"");
  }

  double front(const CoupledModelEvaluator& model, const CoupledModelEvaluator::ModuleState& particles,
               const CoupledModelEvaluator::ModuleState&, double) const override {
    const PhysicsModule& module = model.particleModule();
    const auto& map = *particles.q->getMap();
    auto q = particles.q->getLocalViewHost(Tpetra::Access::ReadOnly);
    double local = -std::numeric_limits<double>::infinity();
    for (const auto& body : module.points().bodies) {
      const LO lid = map.getLocalElement(static_cast<GO>(body.point * module.dofsPerPoint()));
      if (lid == Teuchos::OrdinalTraits<LO>::invalid()) continue;  // another rank owns the body
      double x[3] = {0, 0, 0};
      module.referencePosition(body.point, x);
      local = std::max(local, model.continuumSide().s(x[0] + q(lid, 0)) + distance_);
    }
    double global = local;
    Teuchos::reduceAll<int, double>(*module.topology().comm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
    return global;
  }

 private:
  double distance_;
  std::string path_;
};

}  // namespace

void registerStrikerDistanceCriterion(RefinementCriterionRegistry& registry) {
  addSingleEntryCriterion<StrikerDistanceCriterion>(
      registry, "Striker Distance", "every point within Distance of a striking body's centre", "Distance", 1.0e-3,
      "Striker Distance: in m (> 0, required), from the body's centre toward the continuum");
}

}  // namespace grainbridge::coupling
