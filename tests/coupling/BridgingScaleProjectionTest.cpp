// Bridging-scale projection D-hat = P Q: recovers any field of the element interpolation exactly
// (hats for u and theta, hats plus the shear-free term (h/2) xi (1 - xi) (theta_a - theta_b) for
// v, written out independently here), satisfies the mass-weighted normal equations for fields
// outside it (checked independently here),
// and refuses prescribed nodes the particles cannot determine; on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "ModelTesting.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/BridgingScaleProjection.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"

using namespace grainbridge;
using coupling::BridgingScaleProjection;

namespace {

/// 12 particles of unequal masses at x_i = 1 mm * i; 6 nodes with uneven spacing; nodes 0-2 are
/// prescribed, particles 0-6 (x in [0, 6 mm]) lie in their elements [0, 2.5 mm] and [2.5, 6 mm].
struct OverlapFixture {
  std::vector<double> particles, masses, nodes = {0.0, 2.5e-3, 6e-3, 8e-3, 9.5e-3, 11e-3};
  std::vector<long long> prescribed = {0, 1, 2}, projection = {0, 1, 2, 3, 4, 5, 6};
  OverlapFixture() {
    for (int i = 0; i < 12; ++i) {
      particles.push_back(1e-3 * i);
      const double m = 1e-6 * (1.0 + 0.3 * i);  // unequal, so the weighting matters
      masses.insert(masses.end(), {m, m, 0.1 * m * 2.5e-7});
    }
  }
};

/// Weight of dof j of node a in component k of the element interpolation at x (independent of the
/// code under test: hats, and for v the shear-free quadratic term in the rotations).
double interpolation(const std::vector<double>& nodes, int k, long long a, int j, double x) {
  long long e;
  double wl, wr;
  if (!coupling::GhostParticleInterpolation::locate(nodes, x, e, wl, wr)) return 0.0;
  if (a != e && a != e + 1) return 0.0;
  const double h = nodes[e + 1] - nodes[e], hatA = a == e ? wl : wr;
  if (j == k) return hatA;
  if (k == 1 && j == 2) return (a == e ? 0.5 : -0.5) * h * wl * wr;
  return 0.0;
}

/// Particle dofs q_k(alpha) = f_k(x_alpha) as a DE all-dof vector.
template <class Fixture, class F>
Vector particleField(const ChainTopology& de, const Fixture& s, F f) {
  Vector q(de.ownedDofMap());
  auto v = q.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t i = 0; i < v.extent(0); ++i) {
    const GO g = de.ownedDofMap()->getGlobalElement(static_cast<LO>(i));
    v(i, 0) = f(static_cast<int>(g % 3), s.particles[g / 3]);
  }
  return q;
}

/// Checks the mass-weighted normal equations of D-hat = P Q for the particle field f,
///   sum_s sum_k m_k N_k,(a,j)(x_s) (f_k(x_s) - sum_(b,i) N_k,(b,i)(x_s) d_(b,i)) = 0,
/// evaluated here independently of the code under test, to 1e-10 of the sum of the magnitudes of
/// its terms (cond(N^T M N) * eps with the tiny rotational weights, as for the recovery test).
template <class Fixture, class F>
void expectNormalEquations(const Fixture& s, const BridgingScaleProjection& P, const ChainTopology& de, F f) {
  Vector q = particleField(de, s, f);
  Vector d(P.rowMap());
  P.apply(q, d);
  const auto dAll = test::gatherAll(d);  // ordered by row gid: 3 a + j, a in prescribed (0, 1, ...)
  std::vector<double> fit(3 * s.projection.size(), 0.0);  // (N d)_k at each projection particle
  for (size_t p = 0; p < s.projection.size(); ++p)
    for (int k = 0; k < 3; ++k)
      for (long long b : s.prescribed)
        for (int i = 0; i < 3; ++i)
          fit[3 * p + k] += interpolation(s.nodes, k, b, i, s.particles[s.projection[p]]) * dAll[3 * b + i];
  for (long long a : s.prescribed)
    for (int j = 0; j < 3; ++j) {
      double r = 0.0, scale = 0.0;
      for (size_t p = 0; p < s.projection.size(); ++p)
        for (int k = 0; k < 3; ++k) {
          const long long particle = s.projection[p];
          const double x = s.particles[particle], m = s.masses[3 * particle + k];
          const double w = interpolation(s.nodes, k, a, j, x);
          r += m * w * (f(k, x) - fit[3 * p + k]);
          scale += m * std::abs(w) * std::abs(f(k, x));
        }
      EXPECT_NEAR(r, 0.0, 1e-10 * scale) << "dof " << j << " of node " << a;
    }
}

/// The seed's grains (R = 0.5 mm, rho = 2650 kg/m^3, m_omega = 2/5 m R^2) at spacing d = 2 R, an FE
/// node on every second particle, and an overlap of nA prescribed nodes (0 .. nA - 1) whose
/// elements hold the projection particles 0 .. 2 (nA - 1); the mesh goes on for 10 more nodes.
struct LongOverlap {
  std::vector<double> particles, masses, nodes;
  std::vector<long long> prescribed, projection;
  explicit LongOverlap(int nA) {
    const double R = 0.5e-3, d = 2 * R, m = 2650.0 * 4.0 / 3.0 * M_PI * R * R * R;
    for (int i = 0; i < 2 * (nA + 10) + 1; ++i) {
      particles.push_back(d * i);
      masses.insert(masses.end(), {m, m, 0.4 * m * R * R});
    }
    for (int a = 0; a < nA + 11; ++a) nodes.push_back(2 * d * a);
    for (int a = 0; a < nA; ++a) prescribed.push_back(a);
    for (int i = 0; i <= 2 * (nA - 1); ++i) projection.push_back(i);
  }
};

size_t maxEntriesPerRow(const BridgingScaleProjection& P) {
  return P.matrix()->getGlobalMaxNumRowEntries();
}

}  // namespace

TEST(BridgingScaleProjection, RecoversAnyFieldOfTheFiniteElementSpace) {
  auto comm = Tpetra::getDefaultComm();
  OverlapFixture s;
  ChainTopology de(12, comm), fe(6, comm);
  BridgingScaleProjection P(s.prescribed, s.projection, s.particles, s.masses, de.ownedDofMap(), s.nodes,
                            fe.ownedDofMap());
  // Nodal values of a field in the FE space (any values; here an arbitrary pattern).
  auto nodal = [](int k, long long a) { return (k + 1) * 1e-6 * std::cos(1.0 + a + 2.0 * k); };
  Vector q = particleField(de, s, [&](int k, double x) {
    double v = 0.0;
    for (long long a = 0; a < 6; ++a)
      for (int j = 0; j < 3; ++j) v += interpolation(s.nodes, k, a, j, x) * nodal(j, a);
    return v;
  });
  Vector d(P.rowMap());
  P.apply(q, d);
  auto all = test::gatherAll(d);
  EXPECT_EQ(all.size(), 9u);
  auto v = d.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < v.extent(0); ++i) {
    const GO g = P.rowMap()->getGlobalElement(static_cast<LO>(i));
    // A dense Cholesky solve of a 9x9 normal matrix whose rotation rows carry the tiny rotational
    // masses (m_omega / m ~ 2.5e-8): round-off ~ cond * eps of the values.
    EXPECT_NEAR(v(i, 0), nodal(g % 3, g / 3), 1e-9 * 3e-6) << "dof " << g;
  }
}

TEST(BridgingScaleProjection, SatisfiesTheMassWeightedNormalEquations) {
  auto comm = Tpetra::getDefaultComm();
  OverlapFixture s;
  ChainTopology de(12, comm), fe(6, comm);
  BridgingScaleProjection P(s.prescribed, s.projection, s.particles, s.masses, de.ownedDofMap(), s.nodes,
                            fe.ownedDofMap());
  // A quadratic field is not in the FE space: the projection is its weighted best fit.
  expectNormalEquations(s, P, de, [](int k, double x) { return (1.0 + k) * (2e-6 + 3e-4 * x + 0.05 * x * x); });
}

// A^-1 of the normal matrix is dense, but P is stored without the entries below round-off: over a
// long overlap its rows keep the width they have over a shorter one (a dense P would have every
// projection particle's dofs in every row: 1197 at nA = 200), and P still solves the normal
// equations and recovers fields of the FE space.
TEST(BridgingScaleProjection, StaysBandedOverALongOverlap) {
  auto comm = Tpetra::getDefaultComm();
  size_t widest[2];
  const int sizes[2] = {100, 200};
  for (int n = 0; n < 2; ++n) {
    LongOverlap s(sizes[n]);
    ChainTopology de(static_cast<long long>(s.particles.size()), comm);
    ChainTopology fe(static_cast<long long>(s.nodes.size()), comm);
    BridgingScaleProjection P(s.prescribed, s.projection, s.particles, s.masses, de.ownedDofMap(), s.nodes,
                              fe.ownedDofMap());
    widest[n] = maxEntriesPerRow(P);
    expectNormalEquations(s, P, de, [](int k, double x) {
      return (1.0 + k) * 1e-6 * std::sin(0.7 + 300.0 * x) + 1e-4 * x * x;  // not in the FE space
    });
    const double L = s.nodes.back();
    auto nodal = [L](int k, double x) { return (k + 1) * 1e-6 * std::cos(1.0 + 5.0 * x / L + 2.0 * k); };
    Vector q = particleField(de, s, [&](int k, double x) {
      double v = 0.0;
      for (long long a = 0; a < static_cast<long long>(s.nodes.size()); ++a)
        for (int j = 0; j < 3; ++j) v += interpolation(s.nodes, k, a, j, x) * nodal(j, s.nodes[a]);
      return v;
    });
    Vector d(P.rowMap());
    P.apply(q, d);
    auto v = d.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (size_t i = 0; i < v.extent(0); ++i) {
      const GO g = P.rowMap()->getGlobalElement(static_cast<LO>(i));
      EXPECT_NEAR(v(i, 0), nodal(g % 3, s.nodes[g / 3]), 1e-9 * 3e-6) << "dof " << g << ", nA = " << sizes[n];
    }
  }
  std::printf("widest P rows: %zu (nA = %d), %zu (nA = %d)\n", widest[0], sizes[0], widest[1], sizes[1]);
  EXPECT_LT(widest[0], 3 * LongOverlap(sizes[0]).projection.size() / 2) << "P is not banded";
  EXPECT_LE(widest[1], widest[0] + 6) << "P's rows widen with the overlap: " << widest[0] << " -> " << widest[1];
}

TEST(BridgingScaleProjection, RefusesANodeTheParticlesCannotDetermine) {
  auto comm = Tpetra::getDefaultComm();
  OverlapFixture s;
  ChainTopology de(12, comm), fe(6, comm);
  // Node 3 (x = 8 mm) is prescribed, but no projection particle lies in its elements.
  const std::vector<long long> prescribed = {0, 1, 2, 3};
  try {
    BridgingScaleProjection P(prescribed, s.projection, s.particles, s.masses, de.ownedDofMap(), s.nodes,
                              fe.ownedDofMap());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("prescribed node 3"), std::string::npos) << e.what();
  }
}
