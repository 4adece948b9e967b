// Dispersion relations of the glued chain and of the micropolar FE mesh (docs/theory/dispersion.md)
// checked against computed eigenfrequencies:
//  - the infinite periodic medium: the Bloch matrices D(k) = sum_l K_{p,p+l} e^{i l k h} and
//    M(k) built from the rows of an interior point of the ASSEMBLED K and M of each model, their
//    generalized eigenvalues against the closed forms written from the bond/element constants;
//  - a finite fixed-fixed bar: its axial eigenfrequencies (LAPACK) are the closed form sampled at
//    k_p = p pi / L exactly, for the chain and for lumped and consistent FE masses.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Teuchos_LAPACK.hpp>

#include "../dem/ChainFixtures.hpp"
#include "../micropolar/BeamTestSupport.hpp"
#include "ModelTesting.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"

using namespace grainbridge;

namespace {

using Complex = std::complex<double>;

/// A lattice of cells of length h: per cell an axial spring k_a, a shear spring k_t on
/// dt = v_b - v_a - h/2 (w_a + w_b) and a bending spring k_b on dw = w_b - w_a; point masses m
/// and J, or the consistent masses m h / 6 [2 1; 1 2] (m, J per cell). The chain (k_a = k_n,
/// h = d) and the two-node micropolar element with one-point shear (k_a = EA/h, k_t = GA_e/h,
/// k_b = EI/h) are both such lattices.
struct Lattice {
  double h, ka, kt, kb, m, J;
  bool consistent;

  /// Mass factor of the Bloch wave: 1 (lumped) or (2 + cos kh) / 3 (consistent).
  double massFactor(double k) const { return consistent ? (2.0 + std::cos(k * h)) / 3.0 : 1.0; }
  /// omega of the axial branch: omega^2 = 4 k_a sin^2(kh/2) / (m f(k)).
  double axial(double k) const {
    const double s = std::sin(0.5 * k * h);
    return std::sqrt(4.0 * ka * s * s / (m * massFactor(k)));
  }
  /// The two transverse branches (flexural, rotational): roots of
  /// m' J' w^4 - (m' K22 + J' K11) w^2 + 16 k_t k_b sin^4 s = 0, s = kh/2,
  /// K11 = 4 k_t sin^2 s, K22 = k_t h^2 cos^2 s + 4 k_b sin^2 s, m' = m f, J' = J f.
  void transverse(double k, double& flexural, double& rotational) const {
    const double s = std::sin(0.5 * k * h), c = std::cos(0.5 * k * h), f = massFactor(k);
    const double K11 = 4.0 * kt * s * s, K22 = kt * h * h * c * c + 4.0 * kb * s * s;
    const double a = m * J * f * f, b = -f * (m * K22 + J * K11), det = 16.0 * kt * kb * s * s * s * s;
    const double disc = std::sqrt(b * b - 4.0 * a * det);
    // The small root as c / (a x_big) (no cancellation at small k).
    const double big = (-b + disc) / (2.0 * a);
    flexural = std::sqrt(det / (a * big));
    rotational = std::sqrt(big);
  }
};

/// Eigenvalues (ascending) of the Hermitian pencil (D, M) of size 1 or 2, D, M row-major.
std::vector<double> pencilEigenvalues(const std::vector<Complex>& D, const std::vector<Complex>& M, int n) {
  if (n == 1) return {D[0].real() / M[0].real()};
  // det(D - l M) = a l^2 + b l + c, real for Hermitian D and M.
  const double a = (M[0] * M[3] - M[1] * M[2]).real();
  const double b = -(D[0] * M[3] + D[3] * M[0] - D[1] * M[2] - D[2] * M[1]).real();
  const double c = (D[0] * D[3] - D[1] * D[2]).real();
  const double disc = std::sqrt(b * b - 4.0 * a * c);
  const double big = (-b + disc) / (2.0 * a);
  return {c / (a * big), big};
}

/// Bloch eigenfrequencies at wavenumber k of the dofs \p comps of interior point \p p, from the
/// dense all-dof K and M (row-major, n x n, 3 dofs per point, neighbours p +- 1).
std::vector<double> blochFrequencies(const std::vector<double>& K, const std::vector<double>& M, int n, int p,
                                     double h, double k, const std::vector<int>& comps) {
  const int nc = static_cast<int>(comps.size());
  std::vector<Complex> D(nc * nc), Mk(nc * nc);
  for (int a = 0; a < nc; ++a)
    for (int b = 0; b < nc; ++b)
      for (int l = -1; l <= 1; ++l) {
        const int i = 3 * p + comps[a], j = 3 * (p + l) + comps[b];
        const Complex phase = std::polar(1.0, l * k * h);
        D[a * nc + b] += K[i * n + j] * phase;
        Mk[a * nc + b] += M[i * n + j] * phase;
      }
  auto l = pencilEigenvalues(D, Mk, nc);
  for (auto& x : l) x = std::sqrt(x);
  return l;
}

/// The dense K (beta = 1) and M (x'' coefficient 1) of \p model at x = 0.
void stiffnessAndMass(const Thyra::ModelEvaluator<double>& model, std::vector<double>& K, std::vector<double>& M) {
  test::State s0;
  s0.x.assign(model.get_x_space()->dim(), 0.0);
  K = test::denseW(model, s0, 1.0, 0.0);
  M = test::denseW(model, s0, 0.0, 1.0);
}

/// Every Bloch frequency of an interior point of \p model against \p lattice, for kh in (0, pi].
void expectBlochBranches(const Thyra::ModelEvaluator<double>& model, int interior, const Lattice& lattice,
                         const std::string& what) {
  std::vector<double> K, M;
  stiffnessAndMass(model, K, M);
  const int n = model.get_x_space()->dim();
  // u does not couple to v and w in a straight chain or beam with a symmetric section.
  for (int l = -1; l <= 1; ++l)
    for (int c = 1; c < 3; ++c) {
      EXPECT_EQ(K[(3 * interior) * n + 3 * (interior + l) + c], 0.0) << what;
      EXPECT_EQ(M[(3 * interior) * n + 3 * (interior + l) + c], 0.0) << what;
    }
  for (int q = 1; q <= 16; ++q) {
    const double k = q * kPi / (16.0 * lattice.h);
    const auto ax = blochFrequencies(K, M, n, interior, lattice.h, k, {0});
    const auto tr = blochFrequencies(K, M, n, interior, lattice.h, k, {1, 2});
    double flex = 0, rot = 0;
    lattice.transverse(k, flex, rot);
    // Tolerance: the assembled entries carry a few ulps of their row's largest entry; the
    // flexural eigenvalue is a difference of O(k_t h^2) terms of size k_b sin^4: at kh = pi/16 it
    // is ~1e-6 of them for the chain, so 1e-9 relative covers 1e3 ulps of cancellation.
    EXPECT_NEAR(ax[0], lattice.axial(k), 1e-12 * lattice.axial(k)) << what << " axial, kh = " << k * lattice.h;
    EXPECT_NEAR(tr[0], flex, 1e-9 * flex) << what << " flexural, kh = " << k * lattice.h;
    EXPECT_NEAR(tr[1], rot, 1e-12 * rot) << what << " rotational, kh = " << k * lattice.h;
  }
}

/// The axial eigenfrequencies (ascending) of \p model: the u rows and columns of K and M.
std::vector<double> axialEigenfrequencies(const Thyra::ModelEvaluator<double>& model, int pointsFree) {
  std::vector<double> K, M;
  stiffnessAndMass(model, K, M);
  const int n = model.get_x_space()->dim(), na = pointsFree;
  std::vector<double> Ka(na * na), Ma(na * na), w(na), work(8 * na);
  for (int a = 0; a < na; ++a)
    for (int b = 0; b < na; ++b) {
      Ka[a * na + b] = K[(3 * a) * n + 3 * b];
      Ma[a * na + b] = M[(3 * a) * n + 3 * b];
    }
  int info = 0;
  Teuchos::LAPACK<int, double>().SYGV(1, 'N', 'U', na, Ka.data(), na, Ma.data(), na, w.data(), work.data(),
                                      static_cast<int>(work.size()), &info);
  EXPECT_EQ(info, 0);
  for (auto& x : w) x = std::sqrt(x);
  return w;
}

/// Micropolar lattice constants of the BeamTestSupport beam (rectangle 0.5 h x h, j = 0.02 h^2),
/// from the material and section directly: EA = (lambda + 2 mu + kappa) A, GA = (mu + kappa) A,
/// EI = (lambda + 2 mu + kappa) I + gamma A, and GA_e = 1/(1/GA + he^2/(12 EI)) (Interdependent).
Lattice beamLattice(double hSection, double he, bool interdependent, bool consistent) {
  const double lambda = 1.16e10, mu = 1.16e10, kappa = 4.0e9, gamma = 0.05 * 1.16e10 * hSection * hSection;
  const double A = 0.5 * hSection * hSection, I = 0.5 * hSection * std::pow(hSection, 3) / 12.0;
  const double EA = (lambda + 2 * mu + kappa) * A, GA = (mu + kappa) * A;
  const double EI = (lambda + 2 * mu + kappa) * I + gamma * A;
  const double GAe = interdependent ? 1.0 / (1.0 / GA + he * he / (12.0 * EI)) : GA;
  const double rho = 2650.0, j = 0.02 * hSection * hSection;
  return {he, EA / he, GAe / he, EI / he, rho * A * he, rho * (I + j * A) * he, consistent};
}

}  // namespace

// The glued chain of equal grains (Linear bonds: k_n, k_t, k_b as the scene gives them; d = 2R)
// is a lattice with point masses m = 4/3 pi R^3 rho and J = 2/5 m R^2.
TEST(Dispersion, ChainBlochFrequenciesAreTheLatticeClosedForm) {
  const double R = 5e-4, m = 2650.0 * 4.0 / 3.0 * kPi * R * R * R;
  auto de = test::chainList(9, "Linear", R);
  auto chain = Teuchos::rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
  expectBlochBranches(*chain, 4, {2.0 * R, 1.0e6, 4.0e5, 0.05, m, 0.4 * m * R * R, false}, "chain");
}

// The micropolar mesh, both shear formulations and both mass types, at element sizes 1 and 10
// times the section depth.
TEST(Dispersion, MicropolarMeshBlochFrequenciesAreTheLatticeClosedForm) {
  const double hs = 1e-3;
  for (double he : {hs, 10.0 * hs})
    for (bool interdependent : {false, true})
      for (bool consistent : {false, true}) {
        auto p = mptest::beamList(8 * he, 8, hs);
        p.set("Shear Formulation", interdependent ? "Interdependent" : "Reduced Integration");
        p.set("Mass", consistent ? "Consistent" : "Lumped");
        auto beam = mptest::makeModel(p);
        expectBlochBranches(*beam, 4, beamLattice(hs, he, interdependent, consistent),
                            std::string(interdependent ? "interdependent" : "reduced") +
                                (consistent ? " consistent" : " lumped") + " h = " + std::to_string(he));
      }
}

// A bar held at both ends: u_p = sin(p pi x / L) is an exact mode of the uniform lattice, so its
// N axial eigenfrequencies are the closed form at k_p = p pi / L, p = 1..N (L = (N + 1) h).
TEST(Dispersion, FixedFixedAxialEigenfrequenciesSampleTheClosedForm) {
  const double R = 5e-4, m = 2650.0 * 4.0 / 3.0 * kPi * R * R * R;
  const int nFree = 9;
  auto de = test::chainList(nFree + 2, "Linear", R);
  test::prescribe(de, "ends", {0, nFree + 1}, {"x", "y", "rotation"});
  auto chain = Teuchos::rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
  const Lattice chainLattice{2.0 * R, 1.0e6, 4.0e5, 0.05, m, 0.4 * m * R * R, false};
  const auto w = axialEigenfrequencies(*chain, nFree);
  for (int p = 1; p <= nFree; ++p) {
    const double k = p * kPi / ((nFree + 1) * chainLattice.h);
    EXPECT_NEAR(w[p - 1], chainLattice.axial(k), 1e-12 * chainLattice.axial(k)) << "chain mode " << p;
  }
  const double hs = 1e-3, he = 5.0 * hs;
  for (bool consistent : {false, true}) {
    auto p = mptest::beamList((nFree + 1) * he, nFree + 1, hs);
    p.set("Mass", consistent ? "Consistent" : "Lumped");
    mptest::prescribe(p, "ends", {0, nFree + 1}, {"x", "y", "rotation"});
    auto beam = mptest::makeModel(p);
    const auto lattice = beamLattice(hs, he, true, consistent);
    const auto wb = axialEigenfrequencies(*beam, nFree);
    for (int q = 1; q <= nFree; ++q) {
      const double k = q * kPi / ((nFree + 1) * he);
      EXPECT_NEAR(wb[q - 1], lattice.axial(k), 1e-12 * lattice.axial(k))
          << (consistent ? "consistent" : "lumped") << " mode " << q;
    }
  }
}
