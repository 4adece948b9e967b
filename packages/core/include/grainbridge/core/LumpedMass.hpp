#pragma once
/// \file LumpedMass.hpp
/// \brief The diagonal mass of a model's unknowns, for an explicit stepper that needs only
/// M^-1 (issue 16, point 5: no W graph or mass matrix in an explicit run).

#include <Thyra_VectorBase.hpp>

namespace grainbridge {

/// \brief Implemented by the model evaluators of grainbridge next to Thyra::ModelEvaluator.
///
/// The explicit steppers need M_ff^-1 (seed eq. 2 / 20 with x'' = M^-1 (f_ext - f_int)). A
/// model whose mass is lumped (diagonal) gives its diagonal here, so that the stepper neither
/// builds the Jacobian's graph nor assembles W = M to find out that it is diagonal: at 1e6
/// particles that matrix and its graph were the largest transient of an explicit run's setup
/// (docs/performance.md, "The peer: LAMMPS"). A solver holds only a Thyra::ModelEvaluator; it
/// asks for this interface with a dynamic_cast and falls back to W = M when the model does not
/// provide it or hasLumpedMass() is false (a consistent FE mass, a coupled model's B^T M B).
class LumpedMass {
 public:
  virtual ~LumpedMass() = default;
  /// Is M_ff diagonal, so that lumpedMass() is all of it?
  virtual bool hasLumpedMass() const = 0;
  /// The diagonal of M_ff into \p m (a member of the model's x space), the values W = M would
  /// hold on its diagonal (zero for an unknown without inertia). Local, no communication.
  virtual void lumpedMass(Thyra::VectorBase<double>& m) const = 0;
};

}  // namespace grainbridge
