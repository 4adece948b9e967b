#include "grainbridge/dem/LinearBond.hpp"

#include <memory>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/BondLawRegistry.hpp"
#include "grainbridge/dem/BondSweep.hpp"

namespace grainbridge::dem {

bool LinearBond::evaluate(double dn, double dt, double dw, Response& r) const {
  const double d[3] = {dn, dt, dw};
  r.energy = 0.0;
  for (int i = 0; i < 3; ++i) {
    r.energy += 0.5 * k_[i] * d[i] * d[i];
    r.gradient[i] = k_[i] * d[i];
    for (int j = 0; j < 3; ++j) r.hessian[3 * i + j] = i == j ? k_[i] : 0.0;
  }
  return true;
}

[[gnu::flatten]] void LinearBond::sweep(BondSweep& sweep) const { sweep.run(*this); }  // the law inlined in the loop

void registerLinearBond(BondLawRegistry& registry) {
  registry.add(
      "Linear", "constant springs k_n, k_t, k_b",
      [] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Bond"));
        valid->set("Normal Stiffness", 1.0e7, "Linear: k_n in N/m (> 0)");
        valid->set("Tangential Stiffness", 1.0e7, "Linear: k_t in N/m (> 0)");
        valid->set("Bending Stiffness", 1.0, "Linear: k_b in N m/rad (> 0)");
        return Teuchos::RCP<const Teuchos::ParameterList>(valid);
      },
      [](const Teuchos::ParameterList& bond, const BondGeometry& g) -> std::shared_ptr<const BondLaw> {
        // Springs need no overlap: 0 <= delta0 <= min radius / 2.
        requireInRange(bond, "Initial Overlap", g.initialOverlap, 0.0, 0.5 * g.minimumRadius, true);
        return std::make_shared<LinearBond>(getPositive(bond, "Normal Stiffness"),
                                            getPositive(bond, "Tangential Stiffness"),
                                            getPositive(bond, "Bending Stiffness"));
      });
}

}  // namespace grainbridge::dem
