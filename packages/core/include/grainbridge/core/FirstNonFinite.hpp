#pragma once
/// \file FirstNonFinite.hpp
/// \brief Finding a non-finite value in a pass that touches the data anyway.

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief The check for non-finite values folded into a loop that reads or writes them anyway
/// (the copy of a state, the gather of a residual, an explicit kick), so that finding a blow-up
/// costs no separate pass over memory: the loop ORs flag(v) of its values, and only if the result
/// is set does firstIn() scan again for where (a run that stops anyway).
///
/// flag() is branch-free integer arithmetic on the bits of v (+-inf and NaN are the values whose
/// 11 exponent bits are all set; adding one unit of the exponent's lowest bit to |v|'s bits then
/// carries into the top bit), so the loop around it stays vectorizable even on x86-64's baseline
/// SSE2, which a comparison and branch per value (or a floating-point sum, a serial chain without
/// -ffast-math) would prevent.
class FirstNonFinite {
 public:
  static constexpr LO kNone = -1;

  /// 1 for +-inf or NaN, 0 for every finite value.
  static std::uint64_t flag(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return ((bits & 0x7fffffffffffffffULL) + 0x0010000000000000ULL) >> 63;
  }

  /// For j < n, stores value(j) with store(j, v) (a copy between two numberings); returns the OR
  /// of the values' flags (non-zero: one was non-finite).
  template <class Value, class Store>
  static std::uint64_t copyFlagging(std::size_t n, Value value, Store store) {
    std::uint64_t flags = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double v = value(j);
      store(j, v);
      flags |= flag(v);
    }
    return flags;
  }

  /// The first index i < n with data[i] non-finite, or kNone.
  static LO firstIn(const double* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (flag(data[i])) return static_cast<LO>(i);
    return kNone;
  }
};

}  // namespace grainbridge
