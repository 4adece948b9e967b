#include "grainbridge/dem/Striker.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/ParticleChain.hpp"

namespace grainbridge::dem {

namespace {
constexpr const char* kSublist = "Striker";
}  // namespace

void Striker::addValidParameters(Teuchos::ParameterList& de) {
  Teuchos::ParameterList& s = de.sublist(
      kSublist, false,
      "A rigid sphere striking the chain's last particle from +x (Hertz contact, compression only); "
      "present only if the scene has this sublist (docs/theory/dem-contact.md)");
  s.set("Radius", 1.0e-3, "R_s in m (> 0, finite)");
  s.set("Young's Modulus", 2.0e11, "E_s in Pa (> 0, finite); steel 2e11");
  s.set("Poisson's Ratio", 0.3, "nu_s, in (-1, 0.5)");
  s.set("Mass", 1.0e-3, "m_s in kg (> 0, finite)");
  s.set("Initial Velocity", 1.0,
        "v0 in m/s (> 0, finite): the speed toward the chain (the striker moves along -x); a Prescribed "
        "Velocity indenter keeps it");
  s.set("Initial Gap", 1.0e-6,
        "g0 in m (> 0, finite): surface gap between the striker and the last particle at t = 0 (a striker "
        "that starts overlapping the chain is refused)");
  Teuchos::setStringToIntegralParameter<int>(
      "Motion", "Free",
      "Free: a rigid body of mass m_s with initial velocity -v0; Prescribed Velocity: a constant-velocity "
      "indenter, q_s(t) = -v0 t (its work enters W_ext)",
      Teuchos::tuple<std::string>("Free", "Prescribed Velocity"), &s);
  s.set("Maximum Overlap", 0.0,
        "delta_b in m (finite, >= 0): the largest overlap the explicit critical step allows for; 0: the free "
        "striker's (15 m_s v0^2 / (16 E* sqrt(R*)))^(2/5) (all of its kinetic energy in the contact). "
        "Prescribed Velocity needs it > 0");
}

bool Striker::inScene(const Teuchos::ParameterList& de) { return de.isSublist(kSublist); }

const char* Striker::sublistName() { return kSublist; }

std::string Striker::motionName(Motion m) { return m == Motion::Free ? "Free" : "Prescribed Velocity"; }

Striker::Striker(const Teuchos::ParameterList& de, const ParticleChain& chain) {
  const Teuchos::ParameterList& s = de.sublist(kSublist);
  radius_ = getPositive(s, "Radius");
  E_ = getPositive(s, "Young's Modulus");
  nu_ = ParticleChain::readPoissonsRatio(s);
  mass_ = getPositive(s, "Mass");
  speed_ = getPositive(s, "Initial Velocity");
  gap_ = s.get<double>("Initial Gap");
  if (!(gap_ > 0.0) || !std::isfinite(gap_)) {
    std::ostringstream os;
    os << "parameter \"" << parameterPath(s, "Initial Gap") << "\" = " << gap_
       << " is out of range: allowed (0, inf): the striker may not start overlapping the chain's last particle";
    throw InputError(os.str());
  }
  motion_ = s.get<std::string>("Motion") == "Free" ? Motion::Free : Motion::PrescribedVelocity;
  const double maxOverlap = getNonNegative(s, "Maximum Overlap");
  if (motion_ == Motion::PrescribedVelocity && !(maxOverlap > 0.0))
    throw InputError("parameter \"" + parameterPath(s, "Maximum Overlap") + "\" = 0 is out of range for \"" +
                     parameterPath(s, "Motion") + "\" = Prescribed Velocity: allowed (0, inf), the largest overlap "
                     "the indenter reaches (the explicit critical step's contact stiffness is taken there)");

  target_ = chain.numParticles() - 1;
  const double Rp = chain.radius(target_), Ep = chain.youngsModulus(target_), nup = chain.poissonsRatio(target_);
  x0_ = chain.position(target_) + Rp + radius_ + gap_;
  targetMass_ = chain.mass(target_);
  Estar_ = HertzMindlinBond::effectiveModulus(E_, nu_, Ep, nup);
  Rstar_ = HertzMindlinBond::effectiveRadius(radius_, Rp);
  mstar_ = mass_ * targetMass_ / (mass_ + targetMass_);
  // Frictionless: the striker has no tangential motion, and mu = 0 caps any tangential force.
  contact_ = FrictionalContact(Estar_, HertzMindlinBond::effectiveShearModulus(E_, nu_, Ep, nup), Rstar_, 0.0);
  overlapBound_ = maxOverlap > 0.0 ? maxOverlap : hertzMaximumOverlap(mass_, Rstar_, Estar_, speed_);
}

double Striker::stiffnessBound() const { return 2.0 * Estar_ * std::sqrt(Rstar_ * overlapBound_); }

double Striker::squaredFrequencyBound() const {
  const double inverseMass = motion_ == Motion::Free ? 1.0 / mass_ + 1.0 / targetMass_ : 1.0 / targetMass_;
  return stiffnessBound() * inverseMass;
}

double Striker::hertzMaximumOverlap(double mstar, double Rstar, double Estar, double v0) {
  return std::pow(15.0 * mstar * v0 * v0 / (16.0 * Estar * std::sqrt(Rstar)), 0.4);
}

double Striker::hertzContactDuration(double mstar, double Rstar, double Estar, double v0) {
  // I = (2/5) B(2/5, 1/2) = (2/5) Gamma(2/5) Gamma(1/2) / Gamma(9/10) = 1.47161...
  const double I = 0.4 * std::tgamma(0.4) * std::sqrt(kPi) / std::tgamma(0.9);
  return 2.0 * I * hertzMaximumOverlap(mstar, Rstar, Estar, v0) / v0;
}

}  // namespace grainbridge::dem
