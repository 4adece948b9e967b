#pragma once
/// \file StiffeningModel.hpp
/// \brief A model made of several modules whose cells may stiffen as they close (the DE striker's
/// Hertz contact in a coupled run): the bound the explicit critical step adds.

namespace grainbridge {

/// \brief What a model that is not a PhysicsModule (the coupled model) tells the critical time
/// step about cells that stiffen as they close: the largest raise of omega_max^2 of M^-1 K they
/// can cause over the run (CellKernel::stiffeningSquaredFrequency() of a module; Weyl's
/// inequality adds it to the linearised estimate). solvers::estimateCriticalTimeStep finds this
/// interface with a dynamic_cast.
class StiffeningModel {
 public:
  virtual ~StiffeningModel() = default;
  /// The raise of omega_max^2 (1/s^2) the stiffening cells can cause; 0 when none stiffens.
  virtual double stiffeningSquaredFrequency() const = 0;
};

}  // namespace grainbridge
