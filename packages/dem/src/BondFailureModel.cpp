#include "grainbridge/dem/BondFailureModel.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include <Teuchos_Array.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/HeterogeneousProperty.hpp"
#include "grainbridge/dem/ParticleChain.hpp"

namespace grainbridge::dem {

void BondFailureModel::addValidParameters(Teuchos::ParameterList& bond) {
  bond.set("Breakable", false,
           "Bonds break at their strength (Potyondy & Cundall 2004) and their particles then make a "
           "frictional Hertz-Mindlin contact; needs a law with a cross-section (Parallel Bond, Hertz-Mindlin)");
  bond.set("Tensile Strength", 1.0e7,
           "Breakable: sigma_c in Pa (finite, >= 0): largest tensile stress F_n/A + |M| R_bar/I on the bond's rim");
  bond.set("Shear Strength", 1.0e7, "Breakable: tau_c in Pa (finite, >= 0): largest shear stress |F_t|/A");
  bond.set("Friction Coefficient", 0.5,
           "Breakable: Coulomb coefficient mu (finite, >= 0) of the contact of a broken bond's particles");
  HeterogeneousProperty::addValidParameters(bond, "Tensile Strength", "tensile_strength");
  HeterogeneousProperty::addValidParameters(bond, "Shear Strength", "shear_strength");
  bond.set("Unbonded Pairs", Teuchos::Array<int>(),
           "Breakable: bonds (bond i joins particles i and i+1, 0 <= i <= N-2) that start broken: plain contacts");
}

bool BondFailureModel::breakable(const Teuchos::ParameterList& bond) { return bond.get<bool>("Breakable"); }

BondFailureModel::BondFailureModel(const Teuchos::ParameterList& bond, const std::vector<double>& radius,
                                   const std::vector<double>& E, const std::vector<double>& nu,
                                   const std::vector<std::shared_ptr<const BondLaw>>& laws, long long seed) {
  const size_t bonds = laws.size();
  const HeterogeneousProperty::Range strength{0.0, std::numeric_limits<double>::infinity(), true};
  const auto count = static_cast<long long>(bonds);
  sigmaC_ = HeterogeneousProperty::realize(bond, "Tensile Strength", getNonNegative(bond, "Tensile Strength"), count,
                                           static_cast<std::uint64_t>(seed), ParticleChain::kTensileStream, strength,
                                           "bond");
  tauC_ = HeterogeneousProperty::realize(bond, "Shear Strength", getNonNegative(bond, "Shear Strength"), count,
                                         static_cast<std::uint64_t>(seed), ParticleChain::kShearStream, strength, "bond");
  heterogeneous_ =
      HeterogeneousProperty::varies(bond, "Tensile Strength") || HeterogeneousProperty::varies(bond, "Shear Strength");
  const double mu = getNonNegative(bond, "Friction Coefficient");
  for (size_t i = 0; i < bonds; ++i) {
    const double Rbar = laws[i]->sectionRadius();
    if (!(Rbar > 0.0))
      throw InputError("parameter \"" + parameterPath(bond, "Breakable") + "\" = true needs a bond with a "
                       "cross-section: \"" + parameterPath(bond, "Law") + "\" = Parallel Bond or Hertz-Mindlin, not " +
                       laws[i]->name());
    sectionRadius_.push_back(Rbar);
    // The pair's E*, G*, R* (the particles' own radii and materials).
    contacts_.emplace_back(HertzMindlinBond::effectiveModulus(E[i], nu[i], E[i + 1], nu[i + 1]),
                           HertzMindlinBond::effectiveShearModulus(E[i], nu[i], E[i + 1], nu[i + 1]),
                           HertzMindlinBond::effectiveRadius(radius[i], radius[i + 1]), mu);
  }
  unbonded_.assign(bonds, 0);
  for (int b : bond.get<Teuchos::Array<int>>("Unbonded Pairs")) {
    if (b < 0 || static_cast<size_t>(b) >= bonds) {
      std::ostringstream os;
      os << "parameter \"" << parameterPath(bond, "Unbonded Pairs") << "\" holds bond " << b
         << ", out of range: allowed 0 .. " << static_cast<long long>(bonds) - 1;
      throw InputError(os.str());
    }
    unbonded_[static_cast<size_t>(b)] = 1;
  }
}

int BondFailureModel::failureMode(long long bond, const double g[3]) const {
  const double R = sectionRadius_[static_cast<size_t>(bond)];
  const double A = kPi * R * R, I = 0.25 * kPi * R * R * R * R;
  const double normal = g[0] / A, bending = std::abs(g[2]) * R / I;
  const double sigma = normal + bending, tau = std::abs(g[1]) / A;
  const double sigmaC = sigmaC_[static_cast<size_t>(bond)], tauC = tauC_[static_cast<size_t>(bond)];
  const bool tensile = sigma > sigmaC, shear = tau > tauC;
  if (!tensile && !shear) return kIntact;
  // Both exceeded: the larger ratio sigma / sigma_c vs tau / tau_c, compared without dividing.
  if (tensile && (!shear || sigma * tauC >= tau * sigmaC))
    return normal >= bending ? kBrokenInTension : kBrokenInBending;
  return kBrokenInShear;
}

std::string BondFailureModel::modeName(int state) {
  switch (state) {
    case kBrokenInTension: return "tension";
    case kBrokenInBending: return "bending";
    case kBrokenInShear: return "shear";
    case kUnbonded: return "unbonded";
    default: return "intact";
  }
}

}  // namespace grainbridge::dem
