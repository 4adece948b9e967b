#pragma once
/// \file HertzMindlinBond.hpp
/// \brief Glued Hertz-Mindlin contact of two elastic spheres (Mindlin 1949), as in the seed.

#include "grainbridge/dem/BondLaw.hpp"

namespace grainbridge::dem {

/// \brief Hyperelastic glued Hertz-Mindlin bond.
///
/// With the overlap delta = delta0 - dn and the contact radius a = sqrt(R* delta):
///   normal force   F_n(delta) = 4/3 E* sqrt(R*) delta^(3/2),  k_n = dF_n/ddelta = 2 E* a,
///   tangential     k_t(delta) = 8 G* a                         (Mindlin, no slip),
///   bending        k_b(delta) = k_n a^2 / 4 = E* a^3 / 2        (bonded disc, I = pi a^4/4).
/// The glue holds the spheres at the initial overlap delta0 and carries the Hertz preload
/// F_n(delta0), so the reference state is in equilibrium. The stored energy is
///   U = V(delta) - V(delta0) + F_n(delta0) dn + 1/2 k_t(delta) dt^2 + 1/2 k_b(delta) dw^2,
///   V(delta) = 8/15 E* sqrt(R*) delta^(5/2),
/// and forces and stiffness are its exact derivatives (docs/theory/dem-bonds.md), evaluated in a
/// form free of cancellation against the preload. A bond whose overlap reaches delta <= 0 has
/// separated: the run stops (a breakable bond, Bond -> Breakable, breaks before that).
class HertzMindlinBond final : public BondLaw {
 public:
  /// \param Estar effective modulus E*, \param Gstar effective shear modulus G*,
  /// \param Rstar effective radius R*, \param delta0 initial (glued) overlap.
  HertzMindlinBond(double Estar, double Gstar, double Rstar, double delta0);

  /// E* = [(1-nu_a^2)/E_a + (1-nu_b^2)/E_b]^-1
  static double effectiveModulus(double Ea, double nua, double Eb, double nub);
  /// G* = [2(2-nu_a)(1+nu_a)/E_a + 2(2-nu_b)(1+nu_b)/E_b]^-1
  static double effectiveShearModulus(double Ea, double nua, double Eb, double nub);
  /// R* = R_a R_b / (R_a + R_b)
  static double effectiveRadius(double Ra, double Rb) { return Ra * Rb / (Ra + Rb); }

  bool evaluate(double dn, double dt, double dw, Response& r) const override;
  /// The gradient of evaluate() (the same numbers) without its energy and Hessian.
  bool evaluateGradient(double dn, double dt, double dw, double gradient[3]) const override;
  /// The bond loop compiled for HertzMindlinBond (evaluateGradient() inlined).
  void sweep(BondSweep& sweep) const override;
  void referenceStiffness(double k[3]) const override;
  std::string name() const override { return "Hertz-Mindlin"; }
  bool sameConstants(const BondLaw& other) const override {
    const auto* o = dynamic_cast<const HertzMindlinBond*>(&other);
    return o && o->Estar_ == Estar_ && o->Gstar_ == Gstar_ && o->Rstar_ == Rstar_ && o->delta0_ == delta0_;
  }
  double initialOverlap() const { return delta0_; }
  /// The glued contact disc a0 = sqrt(R* delta0).
  double sectionRadius() const override;
  /// F_n(delta) = 4/3 E* sqrt(R*) delta^(3/2)
  double normalForce(double delta) const;

 private:
  /// What the gradient needs at overlap delta = delta0 - dn: s = sqrt(delta), dn / (s + s0),
  /// dU_n/d(dn), k_t, k_b and their derivatives in delta (the tangential and bending terms').
  struct GradientTerms {
    double delta, s, ratio, dUn, kt, kt1, kb, kb1;
  };
  /// false if the bond has separated (delta <= 0).
  bool gradientTerms(double dn, GradientTerms& t) const;
  static void gradientOf(const GradientTerms& t, double dt, double dw, double gradient[3]);

  double Estar_, Gstar_, Rstar_, delta0_, sqrtR_;
  double s0_, C_, R32_;  ///< sqrt(delta0), E* sqrt(R*), R*^(3/2)
};

}  // namespace grainbridge::dem
