#pragma once
/// \file BondLaw.hpp
/// \brief The elastic law of a glued contact between two neighbouring particles.

#include <string>

namespace grainbridge::dem {

class BondSweep;

/// \brief Stored energy of one bond as a function of its relative displacements.
///
/// The relative kinematics of particles alpha (left) and beta (right) are
///   dn = q_x^beta - q_x^alpha                           (normal opening),
///   dt = q_y^beta - q_y^alpha - l_alpha omega^alpha - l_beta omega^beta  (tangential slip at the
///        contact point, l the lever arms to the contact plane),
///   dw = omega^beta - omega^alpha                       (relative rotation).
/// A law gives U(dn, dt, dw), its gradient and Hessian; BondKinematics maps them to particle
/// forces and stiffness (seed eqs. 1-4: f_int = dU/dQ).
class BondLaw {
 public:
  struct Response {
    double energy = 0.0;
    double gradient[3] = {0, 0, 0};  ///< dU/d(dn, dt, dw): normal force, shear force, moment
    double hessian[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  ///< row-major
  };

  virtual ~BondLaw() = default;
  /// Evaluates the law; returns false if the state is inadmissible (a separated Hertz contact).
  virtual bool evaluate(double dn, double dt, double dw, Response& r) const = 0;
  /// Only the gradient dU/d(dn, dt, dw) (explicit dynamics needs no energy or Hessian);
  /// returns false for an inadmissible state. The default evaluates everything.
  virtual bool evaluateGradient(double dn, double dt, double dw, double gradient[3]) const {
    Response r;
    if (!evaluate(dn, dt, dw, r)) return false;
    for (int i = 0; i < 3; ++i) gradient[i] = r.gradient[i];
    return true;
  }
  /// Small-displacement stiffnesses (k_n, k_t, k_b) at the reference state.
  virtual void referenceStiffness(double k[3]) const = 0;
  /// Radius of the bond's cross-section (the cement of a parallel bond, the glued contact disc of
  /// a Hertz bond), on which a breakable bond's strength acts (BondFailureModel); 0 if the law
  /// has none.
  virtual double sectionRadius() const { return 0.0; }
  /// Is \p other the same law with the same constants (so that bonds may share one object)?
  virtual bool sameConstants(const BondLaw& other) const = 0;
  virtual std::string name() const = 0;
  /// Evaluates a run of bonds whose laws all have this law's dynamic type (explicit dynamics'
  /// residual, ParticleChainKernel::internalForces): one virtual call per run. The default runs
  /// the generic loop (one virtual call per bond); a law makes it a loop compiled for its type,
  /// with its evaluation inlined, by overriding it in its own file as `sweep.run(*this);`
  /// (LinearBond, HertzMindlinBond).
  virtual void sweep(BondSweep& sweep) const;
};

}  // namespace grainbridge::dem
