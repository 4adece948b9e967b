#include "grainbridge/dem/LinearBond.hpp"

namespace grainbridge::dem {

bool LinearBond::evaluate(double dn, double dt, double dw, Response& r) const {
  const double d[3] = {dn, dt, dw};
  r.energy = 0.0;
  for (int i = 0; i < 3; ++i) {
    r.energy += 0.5 * k_[i] * d[i] * d[i];
    r.gradient[i] = k_[i] * d[i];
    for (int j = 0; j < 3; ++j) r.hessian[3 * i + j] = i == j ? k_[i] : 0.0;
  }
  return true;
}

}  // namespace grainbridge::dem
