#pragma once
/// \file LinearSpringCell.hpp
/// \brief The cell of test kernels: a linear spring of stiffness k on every component. Test code
/// only, not a shipped law.

#include "grainbridge/core/CellKernel.hpp"

namespace grainbridge::test {

/// With d_j = q_j^b - q_j^a per component j: U = sum_j 1/2 k d_j^2, gradient (-k d, k d), Hessian
/// B^T k B with B = [-I, I]. Null outputs are skipped.
inline void linearSpringCell(double k, const double* q, double* energy, double* gradient, double* hessian) {
  constexpr int n = CellKernel::kCellDofs;
  double e = 0.0;
  for (int j = 0; j < kDofsPerPoint; ++j) {
    const double d = q[kDofsPerPoint + j] - q[j];
    e += 0.5 * k * d * d;
    if (gradient) {
      gradient[j] = -k * d;
      gradient[kDofsPerPoint + j] = k * d;
    }
  }
  if (energy) *energy = e;
  if (hessian) {
    for (int i = 0; i < n * n; ++i) hessian[i] = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int j = 0; j < kDofsPerPoint; ++j) hessian[(a * kDofsPerPoint + j) * n + b * kDofsPerPoint + j] = a == b ? k : -k;
  }
}

}  // namespace grainbridge::test
