#include "grainbridge/dem/ParticleChainKernel.hpp"

#include <sstream>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::dem {

void ParticleChainKernel::evaluateCell(long long cell, const double* q, double* energy,
                                       double* gradient, double* hessian) const {
  double la, lb;
  chain_->leverArms(cell, la, lb);
  const double B[3][6] = {{-1, 0, 0, 1, 0, 0}, {0, -1, -la, 0, 1, -lb}, {0, 0, -1, 0, 0, 1}};
  double d[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j) d[i] += B[i][j] * q[j];
  BondLaw::Response r;
  if (!chain_->bond(cell).evaluate(d[0], d[1], d[2], r)) {
    std::ostringstream os;
    os << "bond " << cell << " between particles " << cell << " and " << cell + 1
       << " has separated (normal opening dn = " << d[0]
       << " m exceeds the glued overlap); bond failure is not modelled";
    throw RunError(os.str());
  }
  if (energy) *energy = r.energy;
  if (gradient)
    for (int j = 0; j < 6; ++j) {
      gradient[j] = 0.0;
      for (int i = 0; i < 3; ++i) gradient[j] += B[i][j] * r.gradient[i];
    }
  if (hessian) {
    double HB[3][6];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 6; ++j) {
        HB[i][j] = 0.0;
        for (int k = 0; k < 3; ++k) HB[i][j] += r.hessian[3 * i + k] * B[k][j];
      }
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        double s = 0.0;
        for (int i = 0; i < 3; ++i) s += B[i][a] * HB[i][b];
        hessian[6 * a + b] = s;
      }
  }
}

void ParticleChainKernel::pointMass(long long point, double* m) const {
  m[0] = m[1] = chain_->mass(point);
  m[2] = chain_->rotationalInertia(point);
}

}  // namespace grainbridge::dem
