#pragma once
/// \file EnergyPartition.hpp
/// \brief The partition of unity w_DE(x) + w_FE(x) = 1 that weights the two models' energies in
/// the overlap (seed eqs. 28-29).

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::coupling {

/// \brief Weight of the particle model across an overlap from x0 (the particle side) to x1 (the
/// continuum side), s = (x - x0) / (x1 - x0): w_DE = 1 for s <= 0, w_DE = 0 for s >= 1, and in
/// between (x1 > x0: the particles on the left, the seed's Fig. 4; x1 < x0: its mirror image,
/// Coupling -> Continuum Side = Left)
///   - "Constant": w_DE = Value (the seed's volume-fraction weighting; default 1/2);
///   - "Linear":   w_DE = 1 - s;
///   - "Cubic":    w_DE = 1 - 3 s^2 + 2 s^3   (C^1: no kink at the overlap ends).
/// w_FE = 1 - w_DE everywhere. The coupling module discretises it on the FE mesh (PartitionWeights:
/// elements weighted at their midpoints, bonds by the mean of that element-wise field over them).
class EnergyPartition {
 public:
  enum class Ramp { Constant, Linear, Cubic };

  EnergyPartition(Ramp ramp, double x0, double x1, double constant = 0.5);
  /// Reads "Energy Partition": Ramp (Constant | Linear | Cubic) and, for Constant, Value in
  /// [0, 1]; the overlap [x0, x1] comes from the regions. InputError on bad input.
  static EnergyPartition create(Teuchos::ParameterList& list, double x0, double x1);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  double particleWeight(double x) const;
  double continuumWeight(double x) const { return 1.0 - particleWeight(x); }
  /// d w_DE / dx (zero outside the overlap and for Constant).
  double particleWeightSlope(double x) const;

 private:
  /// On the particle side of x0 (s <= 0), and outside (x0, x1) (s <= 0 or s >= 1), compared on x
  /// itself so that the ends are exact.
  bool beforeOverlap(double x) const;
  bool outside(double x) const;

  Ramp ramp_;
  double x0_, x1_, constant_;
};

}  // namespace grainbridge::coupling
