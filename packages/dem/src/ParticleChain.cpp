#include "grainbridge/dem/ParticleChain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_Array.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/LinearBond.hpp"

namespace grainbridge::dem {
namespace {
constexpr double kPi = 3.14159265358979323846;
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
  Teuchos::ParameterList& bond = valid->sublist("Bond", false, "The contact law of every bond");
  Teuchos::setStringToIntegralParameter<int>(
      "Law", "Hertz-Mindlin", "Hertz-Mindlin (glued, nonlinear) or Linear (constant springs)",
      Teuchos::tuple<std::string>("Hertz-Mindlin", "Linear"), &bond);
  bond.set("Initial Overlap", 1.0e-6,
           "Glued overlap delta0 in m: Hertz-Mindlin needs 0 < delta0 <= min radius / 2; Linear 0 <= delta0 <= min radius / 2");
  bond.set("Normal Stiffness", 1.0e7, "Linear: k_n in N/m (> 0)");
  bond.set("Tangential Stiffness", 1.0e7, "Linear: k_t in N/m (> 0)");
  bond.set("Bending Stiffness", 1.0, "Linear: k_b in N m/rad (> 0)");
  valid->sublist("Boundary Conditions", false,
                 "One sublist per condition: Type, Particles, Components, Function");
  valid->sublist("Boundary Conditions").disableRecursiveValidation();
  return valid;
}

ParticleChain::ParticleChain(Teuchos::ParameterList& de) {
  const int n = getIntInRange(de, "Number of Particles", 1, std::numeric_limits<int>::max());
  const auto radii = de.get<Teuchos::Array<double>>("Radii");
  if (!radii.empty()) {
    if (static_cast<int>(radii.size()) != n) {
      std::ostringstream os;
      os << "\"" << parameterPath(de, "Radii") << "\" has " << radii.size()
         << " entries; \"Number of Particles\" is " << n;
      throw InputError(os.str());
    }
    for (double r : radii) requireInRange(de, "Radii", r, 0.0, kInf);
    radius_.assign(radii.begin(), radii.end());
  } else {
    radius_.assign(n, getPositive(de, "Radius"));
  }
  density_ = getPositive(de, "Density");
  const double E = getPositive(de, "Young's Modulus");
  const double nu = de.get<double>("Poisson's Ratio");
  if (!(nu > -1.0 && nu < 0.5))
    throw InputError("parameter \"" + parameterPath(de, "Poisson's Ratio") + "\" = " +
                     std::to_string(nu) + " is out of range: allowed (-1, 0.5)");

  Teuchos::ParameterList& bl = de.sublist("Bond");
  const std::string law = bl.get<std::string>("Law");
  const double rmin = *std::min_element(radius_.begin(), radius_.end());
  const double delta0 = getNonNegative(bl, "Initial Overlap");
  if (law == "Hertz-Mindlin") {
    requireInRange(bl, "Initial Overlap", delta0, 0.0, 0.5 * rmin);
  } else {
    requireInRange(bl, "Initial Overlap", delta0, 0.0, 0.5 * rmin, true);
  }

  mass_.resize(n);
  x0_.resize(n);
  for (int i = 0; i < n; ++i) mass_[i] = density_ * 4.0 / 3.0 * kPi * std::pow(radius_[i], 3);
  x0_[0] = de.get<double>("Origin");
  for (int i = 0; i + 1 < n; ++i) x0_[i + 1] = x0_[i] + radius_[i] + radius_[i + 1] - delta0;

  // Bonds with the same law and parameters share one law object (a uniform chain has one), which
  // keeps memory per particle small and the bond loop in cache.
  std::shared_ptr<const BondLaw> shared;
  double sharedRstar = -1.0;
  for (int i = 0; i + 1 < n; ++i) {
    // Lever arms to the plane of the circle in which the spheres intersect (radical plane).
    const double d = x0_[i + 1] - x0_[i], Ra = radius_[i], Rb = radius_[i + 1];
    leverA_.push_back((d * d + Ra * Ra - Rb * Rb) / (2.0 * d));
    leverB_.push_back(d - leverA_.back());
    const double Rstar = HertzMindlinBond::effectiveRadius(Ra, Rb);
    if (!shared || (law != "Linear" && Rstar != sharedRstar)) {
      if (law == "Linear")
        shared = std::make_shared<LinearBond>(getPositive(bl, "Normal Stiffness"),
                                              getPositive(bl, "Tangential Stiffness"),
                                              getPositive(bl, "Bending Stiffness"));
      else
        shared = std::make_shared<HertzMindlinBond>(
            HertzMindlinBond::effectiveModulus(E, nu, E, nu),
            HertzMindlinBond::effectiveShearModulus(E, nu, E, nu), Rstar, delta0);
      sharedRstar = Rstar;
    }
    bonds_.push_back(shared);
  }
}


}  // namespace grainbridge::dem
