#include "grainbridge/dem/ParticleChain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_Array.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/dem/BondFailureModel.hpp"
#include "grainbridge/dem/BondLawRegistry.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/HeterogeneousProperty.hpp"
#include "grainbridge/dem/LinearBond.hpp"
#include "grainbridge/dem/Striker.hpp"

namespace grainbridge::dem {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> ParticleChain::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Discrete Elements"));
  valid->set("Number of Particles", 11, "Particles in the chain (>= 1)");
  valid->set("Radius", 1.0e-3, "Radius of every particle in m (> 0), unless Radii is given");
  valid->set("Radii", Teuchos::Array<double>(), "Per-particle radii in m (> 0); overrides Radius");
  valid->set("Density", 2650.0, "Mass density rho in kg/m^3 (> 0); quartz 2650");
  valid->set("Young's Modulus", 2.9e10, "E in Pa (> 0); quartz 2.9e10 as in the seed");
  valid->set("Poisson's Ratio", 0.25, "nu, in (-1, 0.5)");
  valid->set("Origin", 0.0, "x of the centre of particle 0, in m");
  valid->set("Seed", 0,
             "Seed (>= 0) of every random \"... Distribution\" of the chain: particle/bond i of a property gets the "
             "same value on any number of ranks");
  HeterogeneousProperty::addValidParameters(*valid, "Radius", "radius");
  HeterogeneousProperty::addValidParameters(*valid, "Young's Modulus", "youngs_modulus");
  HeterogeneousProperty::addValidParameters(*valid, "Poisson's Ratio", "poissons_ratio");
  Teuchos::ParameterList& bond = valid->sublist("Bond", false, "The contact law of every bond");
  // The laws of the registry, each with its own entries.
  const auto& laws = bondLawRegistry();
  std::string lawDoc;
  for (const auto& name : laws.names())
    lawDoc += (lawDoc.empty() ? "" : "; ") + name + ": " + laws.at(name, "Law").description;
  Teuchos::setStringToIntegralParameter<int>("Law", laws.names().front(), lawDoc,
                                             Teuchos::Array<std::string>(laws.names())(), &bond);
  bond.set("Initial Overlap", 1.0e-6,
           "Glued overlap delta0 in m: Hertz-Mindlin needs 0 < delta0 <= min radius / 2; Linear 0 <= delta0 <= min radius / 2");
  for (const auto& name : laws.names()) bond.setParameters(*laws.at(name, "Law").validParameters());
  BondFailureModel::addValidParameters(bond);
  Striker::addValidParameters(*valid);
  valid->sublist("Boundary Conditions", false,
                 "One sublist per condition: Type, Particles, Components, Function");
  valid->sublist("Boundary Conditions").disableRecursiveValidation();
  return valid;
}

double ParticleChain::readPoissonsRatio(const Teuchos::ParameterList& list) {
  const double nu = list.get<double>("Poisson's Ratio");
  if (!(nu > -1.0 && nu < 0.5))
    throw InputError("parameter \"" + parameterPath(list, "Poisson's Ratio") + "\" = " + std::to_string(nu) +
                     " is out of range: allowed (-1, 0.5)");
  return nu;
}

ParticleChain::ParticleChain(Teuchos::ParameterList& de) {
  using Range = HeterogeneousProperty::Range;
  const int n = getIntInRange(de, "Number of Particles", 1, std::numeric_limits<int>::max());
  seed_ = getIntInRange(de, "Seed", 0, std::numeric_limits<int>::max());
  const auto radii = de.get<Teuchos::Array<double>>("Radii");
  if (!radii.empty()) {
    if (HeterogeneousProperty::varies(de, "Radius"))
      throw InputError("\"" + parameterPath(de, "Radii") + "\" and \"" +
                       parameterPath(de, HeterogeneousProperty::sublistName("Radius")) +
                       "\" both give the radii: give one of them");
    if (static_cast<int>(radii.size()) != n) {
      std::ostringstream os;
      os << "\"" << parameterPath(de, "Radii") << "\" has " << radii.size()
         << " entries; \"Number of Particles\" is " << n;
      throw InputError(os.str());
    }
    for (double r : radii) requireInRange(de, "Radii", r, 0.0, kInf);
    radius_.assign(radii.begin(), radii.end());
  } else {
    radius_ = HeterogeneousProperty::realize(de, "Radius", getPositive(de, "Radius"), n, seed_, kRadiusStream,
                                             Range{0.0, kInf}, "particle");
  }
  density_ = getPositive(de, "Density");
  const double E = getPositive(de, "Young's Modulus");
  const double nu = readPoissonsRatio(de);
  youngsModulus_ = HeterogeneousProperty::realize(de, "Young's Modulus", E, n, seed_, kModulusStream,
                                                  Range{0.0, kInf}, "particle");
  poissonsRatio_ = HeterogeneousProperty::realize(de, "Poisson's Ratio", nu, n, seed_, kPoissonStream,
                                                  Range{-1.0, 0.5, false, true}, "particle");
  heterogeneous_ = HeterogeneousProperty::varies(de, "Radius") || HeterogeneousProperty::varies(de, "Young's Modulus") ||
                   HeterogeneousProperty::varies(de, "Poisson's Ratio");

  Teuchos::ParameterList& bl = de.sublist("Bond");
  const auto& law = bondLawRegistry().at(bl.get<std::string>("Law"), parameterPath(bl, "Law"));
  const double rmin = *std::min_element(radius_.begin(), radius_.end());
  const double delta0 = getNonNegative(bl, "Initial Overlap");

  mass_.resize(n);
  x0_.resize(n);
  for (int i = 0; i < n; ++i) mass_[i] = density_ * 4.0 / 3.0 * kPi * std::pow(radius_[i], 3);
  x0_[0] = de.get<double>("Origin");
  for (int i = 0; i + 1 < n; ++i) x0_[i + 1] = x0_[i] + radius_[i] + radius_[i + 1] - delta0;

  // Consecutive bonds whose laws have the same constants share one law object (a uniform chain
  // has one), which keeps memory per particle small and the bond loop in cache.
  std::shared_ptr<const BondLaw> shared;
  const auto& Es = youngsModulus_;
  const auto& nus = poissonsRatio_;
  for (int i = 0; i + 1 < n; ++i) {
    // Lever arms to the plane of the circle in which the spheres intersect (radical plane).
    const double d = x0_[i + 1] - x0_[i], Ra = radius_[i], Rb = radius_[i + 1];
    leverA_.push_back((d * d + Ra * Ra - Rb * Rb) / (2.0 * d));
    leverB_.push_back(d - leverA_.back());
    // A bond's law depends on its two particles' radii and materials only.
    if (!shared || Ra != radius_[i - 1] || Rb != radius_[i] || Es[i] != Es[i - 1] || Es[i + 1] != Es[i] ||
        nus[i] != nus[i - 1] || nus[i + 1] != nus[i]) {
      auto made = law.create(bl, BondGeometry{Ra, Rb, Es[i], nus[i], delta0, rmin, Es[i + 1], nus[i + 1]});
      if (!shared || !made->sameConstants(*shared)) shared = std::move(made);
    }
    bonds_.push_back(shared);
  }
  if (BondFailureModel::breakable(bl))
    failure_ = std::make_shared<const BondFailureModel>(bl, radius_, youngsModulus_, poissonsRatio_, bonds_, seed_);
}

}  // namespace grainbridge::dem
