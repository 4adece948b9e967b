#include "grainbridge/dem/ParticleChainKernel.hpp"

#include <sstream>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::dem {

void ParticleChainKernel::evaluateCell(long long cell, const double* q, double* energy,
                                       double* gradient, double* hessian) const {
  double la, lb;
  chain_->leverArms(cell, la, lb);
  // [dn, dt, dw] = B q, written out (B has 9 nonzeros of 18).
  const double dn = q[3] - q[0];
  const double dt = q[4] - q[1] - la * q[2] - lb * q[5];
  const double dw = q[5] - q[2];
  BondLaw::Response r;
  const bool ok = (energy || hessian) ? chain_->bond(cell).evaluate(dn, dt, dw, r)
                                      : chain_->bond(cell).evaluateGradient(dn, dt, dw, r.gradient);
  if (!ok) {
    std::ostringstream os;
    os << "bond " << cell << " between particles " << cell << " and " << cell + 1
       << " has separated (normal opening dn = " << dn
       << " m exceeds the glued overlap); bond failure is not modelled";
    throw RunError(os.str());
  }
  if (energy) *energy = r.energy;
  if (gradient) {
    // f = B^T dU/d(dn, dt, dw): normal force Fn, shear force Ft, moment Mb.
    const double Fn = r.gradient[0], Ft = r.gradient[1], Mb = r.gradient[2];
    gradient[0] = -Fn;
    gradient[1] = -Ft;
    gradient[2] = -la * Ft - Mb;
    gradient[3] = Fn;
    gradient[4] = Ft;
    gradient[5] = -lb * Ft + Mb;
  }
  if (hessian) {
    const double B[3][6] = {{-1, 0, 0, 1, 0, 0}, {0, -1, -la, 0, 1, -lb}, {0, 0, -1, 0, 0, 1}};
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
