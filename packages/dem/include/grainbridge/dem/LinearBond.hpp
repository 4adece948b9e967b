#pragma once
/// \file LinearBond.hpp
/// \brief Linear springs for the normal, tangential and rotational relative motion.

#include "grainbridge/dem/BondLaw.hpp"

namespace grainbridge::dem {

/// \brief U = 1/2 k_n dn^2 + 1/2 k_t dt^2 + 1/2 k_b dw^2, constant stiffnesses from the scene.
///
/// For verification (closed-form discrete solutions) and for comparison with other DE codes.
/// \p sectionRadius is the radius of the bond's cross-section when the springs stand for one
/// (the parallel bond's cement cylinder), else 0.
class LinearBond final : public BondLaw {
 public:
  LinearBond(double kn, double kt, double kb, double sectionRadius = 0.0)
      : k_{kn, kt, kb}, sectionRadius_(sectionRadius) {}
  bool evaluate(double dn, double dt, double dw, Response& r) const override;
  bool evaluateGradient(double dn, double dt, double dw, double g[3]) const override {
    g[0] = k_[0] * dn;
    g[1] = k_[1] * dt;
    g[2] = k_[2] * dw;
    return true;
  }
  void referenceStiffness(double k[3]) const override {
    for (int i = 0; i < 3; ++i) k[i] = k_[i];
  }
  std::string name() const override { return "Linear"; }
  /// The bond loop compiled for LinearBond (its springs inlined).
  void sweep(BondSweep& sweep) const override;
  double sectionRadius() const override { return sectionRadius_; }
  bool sameConstants(const BondLaw& other) const override {
    const auto* o = dynamic_cast<const LinearBond*>(&other);
    return o && o->k_[0] == k_[0] && o->k_[1] == k_[1] && o->k_[2] == k_[2] &&
           o->sectionRadius_ == sectionRadius_;
  }

 private:
  double k_[3];
  double sectionRadius_;
};

}  // namespace grainbridge::dem
