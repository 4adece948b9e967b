#pragma once
/// \file ContinuumSide.hpp
/// \brief The scene option "Coupling -> Continuum Side": on which side of the particles the
/// continuum lies (the seed's Fig. 4 has it on the right; issue 14's striker needs it on the left).

#include <string>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::coupling {

/// \brief The orientation of a coupled layout.
///
///  - "Right" (default, the seed's Fig. 4): particles, then the overlap, then the continuum, in
///    increasing x.
///  - "Left": the mirror image: the continuum, then the overlap, then the particles.
///
/// Every strategy places its regions along s = sign() x, the coordinate that increases from the
/// particles toward the continuum (s = x on the Right, s = -x on the Left), so that one
/// implementation serves both orientations: the Left layout is the Right one read in the
/// reflected coordinate. What uses actual positions (the ghost interpolation, the bridging-scale
/// projection, the partition weights on the mesh) needs nothing: a hat function or a least-squares
/// fit does not know which way x points. docs/design-notes-coupling.md, "Continuum Side".
class ContinuumSide {
 public:
  enum class Side { Right, Left };

  explicit ContinuumSide(Side side = Side::Right) : side_(side) {}
  /// Reads the validated Coupling list's "Continuum Side" (Right if it has none).
  static ContinuumSide read(const Teuchos::ParameterList& coupling);
  /// Adds "Continuum Side" (Right | Left) to the valid Coupling list.
  static void addValidParameter(Teuchos::ParameterList& couplingValid);
  static const char* parameterName() { return "Continuum Side"; }

  Side side() const { return side_; }
  std::string name() const { return side_ == Side::Right ? "Right" : "Left"; }
  /// +1 on the Right, -1 on the Left: s = sign() x increases toward the continuum.
  double sign() const { return side_ == Side::Right ? 1.0 : -1.0; }
  /// s of a position x, and x of an s (the reflection is its own inverse).
  double s(double x) const { return sign() * x; }
  /// "right" or "left": the words for "toward the continuum" and "toward the particles" in
  /// messages.
  const char* towardContinuum() const { return side_ == Side::Right ? "right" : "left"; }
  const char* towardParticles() const { return side_ == Side::Right ? "left" : "right"; }
  /// "the last" / "the first" particle or node in x order, for the one at the continuum's end
  /// (largest s) and at the particles' end (smallest s).
  const char* continuumEnd() const { return side_ == Side::Right ? "last" : "first"; }
  const char* particleEnd() const { return side_ == Side::Right ? "first" : "last"; }
  /// Index (in x order, of \p n) of the k-th point in s order.
  long long inSOrder(long long k, long long n) const { return side_ == Side::Right ? k : n - 1 - k; }

 private:
  Side side_;
};

}  // namespace grainbridge::coupling
