#include "grainbridge/micropolar/MicropolarBeamElement.hpp"

namespace grainbridge::micropolar {
namespace {

constexpr int n = CellKernel::kCellDofs;

/// Generalized strains at the element midpoint, [u', gamma^sh, theta'] = B q (eqs. 13-14 with
/// linear u, v, theta): u' = (u_b - u_a)/L, gamma^sh = (v_b - v_a)/L - (theta_a + theta_b)/2,
/// theta' = (theta_b - theta_a)/L.
void strainMatrix(double L, double B[3][n]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n; ++j) B[i][j] = 0.0;
  B[0][0] = -1.0 / L;
  B[0][3] = 1.0 / L;
  B[1][1] = -1.0 / L;
  B[1][2] = -0.5;
  B[1][4] = 1.0 / L;
  B[1][5] = -0.5;
  B[2][2] = -1.0 / L;
  B[2][5] = 1.0 / L;
}

}  // namespace

MicropolarBeamElement::MicropolarBeamElement(const MicropolarMaterial& material,
                                             const BeamCrossSection& section,
                                             std::shared_ptr<const BeamMesh> mesh,
                                             ShearFormulation shear, MassType mass)
    : material_(material), section_(section), mesh_(std::move(mesh)), shear_(shear), massType_(mass) {
  const double A = section_.area(), I = section_.secondMoment();
  // eq. (15) integrated over the section: int sigma_11 dA, int -x2 sigma_11 dA, int sigma_12 dA,
  // int m_13 dA (docs/theory/micropolar-beam.md, "Section resultants").
  EA_ = material_.axialModulus() * A;
  EI_ = material_.axialModulus() * I + material_.gamma() * A;
  GA_ = material_.shearModulus12() * A;
  const double rho = material_.density();
  rhoA_ = rho * A;
  rhoIr_ = rho * (I + material_.microInertia() * A);
  rhoS_ = rho * section_.firstMoment();
}

double MicropolarBeamElement::elementShearStiffness(long long cell) const {
  if (shear_ == ShearFormulation::ReducedIntegration) return GA_;
  // Residual bending flexibility: 1/GA_e = 1/GA + L^2/(12 EI), i.e. GA_e = GA phi/(1+phi).
  const double L = mesh_->elementLength(cell);
  return 1.0 / (1.0 / GA_ + L * L / (12.0 * EI_));
}

void MicropolarBeamElement::stiffness(long long cell, double* K) const {
  const double L = mesh_->elementLength(cell);
  double B[3][n];
  strainMatrix(L, B);
  // One-point (midpoint) rule: exact for the constant u' and theta', reduced for gamma^sh.
  const double D[3] = {EA_ * L, elementShearStiffness(cell) * L, EI_ * L};
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      double s = 0.0;
      for (int i = 0; i < 3; ++i) s += B[i][a] * D[i] * B[i][b];
      K[a * n + b] = s;
    }
}

void MicropolarBeamElement::evaluateCell(long long cell, const double* q, double* energy,
                                         double* gradient, double* hessian) const {
  double Kloc[n * n];
  double* K = hessian ? hessian : Kloc;
  stiffness(cell, K);
  // Linear elasticity: U = 1/2 q^T K q, dU/dq = K q, d2U/dq2 = K (eqs. 20-22).
  double Kq[n];
  for (int a = 0; a < n; ++a) {
    double s = 0.0;
    for (int b = 0; b < n; ++b) s += K[a * n + b] * q[b];
    Kq[a] = s;
  }
  if (gradient)
    for (int a = 0; a < n; ++a) gradient[a] = Kq[a];
  if (energy) {
    double e = 0.0;
    for (int a = 0; a < n; ++a) e += q[a] * Kq[a];
    *energy = 0.5 * e;
  }
}

void MicropolarBeamElement::sectionResultants(long long cell, const double* q, double& N, double& V,
                                              double& M, double& Mc) const {
  const double L = mesh_->elementLength(cell);
  double B[3][n];
  strainMatrix(L, B);
  double e[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n; ++j) e[i] += B[i][j] * q[j];
  N = EA_ * e[0];
  V = elementShearStiffness(cell) * e[1];
  M = EI_ * e[2];
  Mc = material_.gamma() * section_.area() * e[2];
}

void MicropolarBeamElement::cellMass(long long cell, double* M) const {
  for (int i = 0; i < n * n; ++i) M[i] = 0.0;
  if (massType_ != MassType::Consistent) return;
  const double L = mesh_->elementLength(cell);
  // int N_a N_b dx for linear N: L/6 [[2, 1], [1, 2]].
  const double w[2][2] = {{L / 3.0, L / 6.0}, {L / 6.0, L / 3.0}};
  // Per-length mass of eq. (20) from T = 1/2 int rho (u1_dot^2 + u2_dot^2) + rho j theta_dot^2 dV with
  // u1 = u - x2 theta: diag(rho A, rho A, rho (I + j A)) and the u-theta coupling -rho S.
  const double m[3][3] = {{rhoA_, 0.0, -rhoS_}, {0.0, rhoA_, 0.0}, {-rhoS_, 0.0, rhoIr_}};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M[(3 * a + i) * n + 3 * b + j] = w[a][b] * m[i][j];
}

void MicropolarBeamElement::pointMass(long long node, double* m) const {
  for (int i = 0; i < kDofsPerPoint; ++i) m[i] = 0.0;
  if (massType_ != MassType::Lumped) return;
  // Row-sum lumping of the consistent mass: half of each adjacent element.
  double half = 0.0;
  if (node > 0) half += 0.5 * mesh_->elementLength(node - 1);
  if (node < mesh_->numElements()) half += 0.5 * mesh_->elementLength(node);
  m[0] = m[1] = rhoA_ * half;
  m[2] = rhoIr_ * half;
}

}  // namespace grainbridge::micropolar
