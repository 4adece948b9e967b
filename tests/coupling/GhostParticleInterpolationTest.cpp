// Ghost-particle interpolation N_QD (seed eqs. 25-27): exact for fields the FE space holds
// (linear u, v, theta), nodal at nodes, refuses ghosts outside the mesh; on 1 and 2 ranks with
// different distributions of particles and nodes.
#include <gtest/gtest.h>

#include <cmath>

#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"

using namespace grainbridge;
using coupling::GhostParticleInterpolation;

namespace {

struct Layout {
  std::vector<double> particles, nodes;
  std::vector<long long> ghosts;
};

/// 21 touching particles of radius 0.5 mm from x = 0; a graded mesh of 8 elements on
/// [3.5 mm, 21 mm]; ghosts are the particles in [4 mm, 12 mm].
Layout layout() {
  Layout l;
  for (int i = 0; i < 21; ++i) l.particles.push_back(1e-3 * i);
  double x = 3.5e-3, h = 1.2e-3;
  l.nodes.push_back(x);
  for (int e = 0; e < 8; ++e) {
    x += h;
    h *= 1.25;
    l.nodes.push_back(x);
  }
  l.nodes.back() = std::max(l.nodes.back(), 21e-3);
  for (int i = 4; i <= 12; ++i) l.ghosts.push_back(i);
  return l;
}

}  // namespace

TEST(GhostParticleInterpolation, ReproducesLinearFieldsExactly) {
  auto comm = Tpetra::getDefaultComm();
  const Layout l = layout();
  ChainTopology de(static_cast<long long>(l.particles.size()), comm);
  ChainTopology fe(static_cast<long long>(l.nodes.size()), comm);
  GhostParticleInterpolation N(l.ghosts, l.particles, de.ownedDofMap(), l.nodes, fe.ownedDofMap());
  EXPECT_EQ(N.rowMap()->getGlobalNumElements(), 3 * l.ghosts.size());

  // u = 1e-6 + 2e-4 x, v = -3e-7 + 5e-5 x, theta = 4e-3 (stretch and a rigid motion with shear):
  // linear fields with equal nodal rotations, so eq. (25) must give them at every ghost centroid
  // up to round-off (the shear-free term vanishes).
  const double c0[3] = {1e-6, -3e-7, 4e-3}, c1[3] = {2e-4, 5e-5, 0.0};
  Vector d(fe.ownedDofMap()), q(N.rowMap());
  {
    auto v = d.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < v.extent(0); ++i) {
      const GO g = fe.ownedDofMap()->getGlobalElement(static_cast<LO>(i));
      v(i, 0) = c0[g % 3] + c1[g % 3] * l.nodes[g / 3];
    }
  }
  N.apply(d, q);
  auto v = q.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < v.extent(0); ++i) {
    const GO g = N.rowMap()->getGlobalElement(static_cast<LO>(i));
    const double x = l.particles[g / 3];
    const double exact = c0[g % 3] + c1[g % 3] * x;
    // Round-off relative to the size of the field's terms (a component may cross zero).
    const double scale = std::abs(c0[g % 3]) + std::abs(c1[g % 3]) * l.nodes.back();
    EXPECT_NEAR(v(i, 0), exact, 1e-14 * scale) << "dof " << g;
  }
}

TEST(GhostParticleInterpolation, FollowsUniformCurvatureWithoutShear) {
  // theta = kappa x, v = kappa x^2 / 2 (a bent beam without shear): nodal values in, the ghosts
  // must get the same parabola (not its chords), so that ghost bonds do not slip.
  auto comm = Tpetra::getDefaultComm();
  const Layout l = layout();
  ChainTopology de(static_cast<long long>(l.particles.size()), comm);
  ChainTopology fe(static_cast<long long>(l.nodes.size()), comm);
  GhostParticleInterpolation N(l.ghosts, l.particles, de.ownedDofMap(), l.nodes, fe.ownedDofMap());
  const double kappa = 3.0;  // 1/m
  Vector d(fe.ownedDofMap()), q(N.rowMap());
  {
    auto v = d.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < v.extent(0); ++i) {
      const GO g = fe.ownedDofMap()->getGlobalElement(static_cast<LO>(i));
      const double x = l.nodes[g / 3];
      v(i, 0) = g % 3 == 0 ? 0.0 : g % 3 == 1 ? 0.5 * kappa * x * x : kappa * x;
    }
  }
  N.apply(d, q);
  auto v = q.getLocalViewHost(Tpetra::Access::ReadOnly);
  const double scale = kappa * l.nodes.back() * l.nodes.back();
  for (size_t i = 0; i < v.extent(0); ++i) {
    const GO g = N.rowMap()->getGlobalElement(static_cast<LO>(i));
    const double x = l.particles[g / 3];
    const double exact = g % 3 == 0 ? 0.0 : g % 3 == 1 ? 0.5 * kappa * x * x : kappa * x;
    EXPECT_NEAR(v(i, 0), exact, 1e-14 * scale) << "dof " << g;
  }
}

TEST(GhostParticleInterpolation, IsNodalAtNodesAndAPartitionOfUnity) {
  const std::vector<double> nodes = {0.0, 1.0, 3.0, 4.0};
  long long e;
  double wl, wr;
  ASSERT_TRUE(GhostParticleInterpolation::locate(nodes, 1.0, e, wl, wr));
  EXPECT_TRUE((e == 0 && wr == 1.0) || (e == 1 && wl == 1.0));
  ASSERT_TRUE(GhostParticleInterpolation::locate(nodes, 4.0, e, wl, wr));
  EXPECT_EQ(e, 2);
  EXPECT_EQ(wr, 1.0);
  ASSERT_TRUE(GhostParticleInterpolation::locate(nodes, 0.0, e, wl, wr));
  EXPECT_EQ(e, 0);
  EXPECT_EQ(wl, 1.0);
  ASSERT_TRUE(GhostParticleInterpolation::locate(nodes, 2.5, e, wl, wr));
  EXPECT_EQ(e, 1);
  EXPECT_DOUBLE_EQ(wl, 0.25);
  EXPECT_DOUBLE_EQ(wl + wr, 1.0);
  EXPECT_FALSE(GhostParticleInterpolation::locate(nodes, -1e-9, e, wl, wr));
  EXPECT_FALSE(GhostParticleInterpolation::locate(nodes, 4.0 + 1e-9, e, wl, wr));
}

TEST(GhostParticleInterpolation, RefusesAGhostOutsideEveryElement) {
  auto comm = Tpetra::getDefaultComm();
  Layout l = layout();
  l.ghosts.insert(l.ghosts.begin(), 2);  // x = 2 mm, left of the mesh (3.5 mm)
  ChainTopology de(static_cast<long long>(l.particles.size()), comm);
  ChainTopology fe(static_cast<long long>(l.nodes.size()), comm);
  try {
    GhostParticleInterpolation N(l.ghosts, l.particles, de.ownedDofMap(), l.nodes, fe.ownedDofMap());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("ghost particle 2"), std::string::npos) << w;
    EXPECT_NE(w.find("outside every finite element"), std::string::npos) << w;
  }
}
