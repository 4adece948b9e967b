#include "grainbridge/coupling/EnergyPartition.hpp"

#include <cmath>

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"

namespace grainbridge::coupling {

EnergyPartition::EnergyPartition(Ramp ramp, double x0, double x1, double constant)
    : ramp_(ramp), x0_(x0), x1_(x1), constant_(constant) {
  // x1 < x0 is the mirror image (Coupling -> Continuum Side = Left): the ramp runs toward -x.
  if (!(x1 != x0) || !std::isfinite(x1 - x0)) throw InputError("the energy partition needs an overlap of positive length");
  if (!(constant >= 0.0 && constant <= 1.0))
    throw InputError("the constant particle weight must lie in [0, 1]");
}

Teuchos::RCP<const Teuchos::ParameterList> EnergyPartition::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Energy Partition"));
  Teuchos::setStringToIntegralParameter<int>(
      "Ramp", "Cubic", "Shape of w_DE across the overlap",
      Teuchos::tuple<std::string>("Constant", "Linear", "Cubic"), valid.get());
  valid->set("Value", 0.5, "Constant: the particle weight w_DE inside the overlap, in [0, 1]");
  return valid;
}

EnergyPartition EnergyPartition::create(Teuchos::ParameterList& list, double x0, double x1) {
  validateAndSetDefaults(list, *getValidParameters());
  const std::string r = list.get<std::string>("Ramp");
  const double value = list.get<double>("Value");
  requireInRange(list, "Value", value, 0.0, 1.0, true);
  const Ramp ramp = r == "Constant" ? Ramp::Constant : r == "Linear" ? Ramp::Linear : Ramp::Cubic;
  return EnergyPartition(ramp, x0, x1, value);
}

bool EnergyPartition::beforeOverlap(double x) const { return x1_ > x0_ ? x <= x0_ : x >= x0_; }

bool EnergyPartition::outside(double x) const {
  return beforeOverlap(x) || (x1_ > x0_ ? x >= x1_ : x <= x1_);
}

double EnergyPartition::particleWeight(double x) const {
  if (outside(x)) return beforeOverlap(x) ? 1.0 : 0.0;
  const double s = (x - x0_) / (x1_ - x0_);
  switch (ramp_) {
    case Ramp::Constant: return constant_;
    case Ramp::Linear: return 1.0 - s;
    case Ramp::Cubic: return 1.0 - s * s * (3.0 - 2.0 * s);
  }
  return 0.0;
}

double EnergyPartition::particleWeightSlope(double x) const {
  // d w / dx = (d w / ds) / L with the signed length L = x1 - x0.
  if (outside(x) || ramp_ == Ramp::Constant) return 0.0;
  const double L = x1_ - x0_, s = (x - x0_) / L;
  return ramp_ == Ramp::Linear ? -1.0 / L : -6.0 * s * (1.0 - s) / L;
}

}  // namespace grainbridge::coupling
