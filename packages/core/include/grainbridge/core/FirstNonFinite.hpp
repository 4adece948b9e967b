#pragma once
/// \file FirstNonFinite.hpp
/// \brief The first non-finite value met in a pass that touches the data anyway.

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief Records the index of the first non-finite value handed to check(), in the loop that
/// reads or writes the values anyway (the copy of a state, the gather of a residual, an
/// explicit kick), so that finding a blow-up costs no separate scan over memory.
///
/// v - v is 0 for every finite v and NaN for +-inf or NaN: one subtraction and one comparison per
/// value, a branch that is never taken in a healthy run. The project is built without
/// -ffast-math, which would fold it away.
class FirstNonFinite {
 public:
  static constexpr LO kNone = -1;

  void check(double v, LO i) {
    if (!(v - v == 0.0) && first_ == kNone) first_ = i;
  }
  bool found() const { return first_ != kNone; }
  /// The first index checked with a non-finite value, or kNone.
  LO index() const { return first_; }

 private:
  LO first_ = kNone;
};

}  // namespace grainbridge
