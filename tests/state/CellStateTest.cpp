// CellState (the committed and trial arrays of the cell history) and the plastic test law of
// PlasticSpringKernel.hpp, checked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "PlasticSpringKernel.hpp"
#include "grainbridge/core/CellState.hpp"

using namespace grainbridge;

TEST(CellState, HoldsTwoContiguousCellMajorArrays) {
  CellState s(3, 4, {"a", "b"});  // cells 3..6, two variables each
  EXPECT_EQ(s.size(), 2);
  EXPECT_EQ(s.names()[1], "b");
  EXPECT_TRUE(s.holds(3) && s.holds(6) && !s.holds(2) && !s.holds(7));
  EXPECT_EQ(s.bytes(), 2u * 4u * 2u * sizeof(double));
  s.initialize([](long long c, double* h) {
    h[0] = static_cast<double>(c);
    h[1] = 10.0 * c;
  });
  for (long long c = 3; c < 7; ++c) {
    EXPECT_EQ(s.committed(c)[0], c);
    EXPECT_EQ(s.committed(c)[1], 10.0 * c);
    EXPECT_EQ(s.trial(c)[1], 10.0 * c);
    EXPECT_EQ(s.trial(c), s.trialData() + (c - 3) * 2);          // cell-major, contiguous
    EXPECT_EQ(s.committed(c), s.committedData() + (c - 3) * 2);
  }
  // A trial value is not committed until commit(); restore() discards it.
  s.trial(4)[1] = -1.0;
  EXPECT_EQ(s.committed(4)[1], 40.0);
  s.restore();
  EXPECT_EQ(s.trial(4)[1], 40.0);
  s.trial(4)[1] = -2.0;
  s.trial(6)[0] = -3.0;
  s.commit();
  EXPECT_EQ(s.committed(4)[1], -2.0);
  EXPECT_EQ(s.committed(6)[0], -3.0);
  EXPECT_EQ(s.committed(5)[0], 5.0);
  s.restore();
  EXPECT_EQ(s.trial(4)[1], -2.0);
}

// assign(committed, trial) (a history moved from another layout, TopologyTransfer) sets the two
// arrays apart, and refuses arrays of the wrong size.
TEST(CellState, AssignsCommittedAndTrialApart) {
  CellState s(2, 3, {"a"});
  s.assign({1.0, 2.0, 3.0}, {4.0, 5.0, 6.0});
  EXPECT_EQ(s.committed(3)[0], 2.0);
  EXPECT_EQ(s.trial(3)[0], 5.0);
  s.restore();
  EXPECT_EQ(s.trial(4)[0], 3.0);
  EXPECT_THROW(s.assign({1.0, 2.0}, {4.0, 5.0, 6.0}), std::invalid_argument);
  EXPECT_THROW(s.assign({1.0, 2.0, 3.0}, {4.0}), std::invalid_argument);
}

TEST(CellState, ZeroVariablesAllocateNothing) {
  CellState s(0, 100000, {});
  EXPECT_EQ(s.size(), 0);
  EXPECT_EQ(s.bytes(), 0u);
  bool called = false;
  s.initialize([&](long long, double*) { called = true; });
  EXPECT_FALSE(called);
  s.commit();
  s.restore();
  EXPECT_EQ(s.bytes(), 0u);
}

// k = 100, f_y = 1: yield opening f_y / k = 0.01.
TEST(PlasticSpringKernel, ReturnMappingByHand) {
  const test::PlasticSpringKernel law;
  constexpr int n = CellKernel::kCellDofs;
  auto run = [&](double dn, double committed, double& trial, double& energy, double* g, double* H) {
    const double q[n] = {0.001, 0.0, 0.0, 0.001 + dn, 0.0, 0.0};
    law.evaluateCellWithHistory(0, q, &committed, &trial, &energy, g, H);
  };
  double p, e, g[n], H[n * n];
  // Elastic: p stays, N = k dn, axial tangent k.
  run(0.005, 0.0, p, e, g, H);
  EXPECT_EQ(p, 0.0);
  EXPECT_NEAR(g[3], 0.5, 1e-14);
  EXPECT_NEAR(g[0], -0.5, 1e-14);
  EXPECT_EQ(H[3 * n + 3], 100.0);
  EXPECT_EQ(H[0 * n + 3], -100.0);
  EXPECT_NEAR(e, 0.5 * 100 * 0.005 * 0.005, 1e-16);
  // Tension beyond yield from p = 0: p = dn - f_y / k = 0.01, N = f_y, tangent 0.
  run(0.02, 0.0, p, e, g, H);
  EXPECT_NEAR(p, 0.01, 1e-15);
  EXPECT_EQ(g[3], 1.0);
  EXPECT_EQ(H[3 * n + 3], 0.0);
  EXPECT_NEAR(e, 0.5 * 100 * 0.01 * 0.01, 1e-15);
  // Unloading from p = 0.01 to dn = 0.015: elastic, N = k (0.015 - 0.01) = 0.5.
  run(0.015, 0.01, p, e, g, H);
  EXPECT_EQ(p, 0.01);
  EXPECT_NEAR(g[3], 0.5, 1e-13);
  // Reversed yield from p = 0.01 at dn = -0.03: f = -4, p = -0.03 + 0.01 = -0.02, N = -f_y.
  run(-0.03, 0.01, p, e, g, H);
  EXPECT_NEAR(p, -0.02, 1e-15);
  EXPECT_EQ(g[3], -1.0);
  EXPECT_EQ(g[0], 1.0);
  // The trial history does not depend on the outputs requested.
  double p2 = 123.0, committed = 0.01;
  const double q[n] = {0.001, 0.0, 0.0, 0.001 - 0.03, 0.0, 0.0};
  law.evaluateCellWithHistory(0, q, &committed, &p2, nullptr, nullptr, nullptr);
  EXPECT_EQ(p2, p);
  // The stateless evaluateCell is the response from the initial history p = 0.
  double g0[n];
  const double q2[n] = {0.0, 0.0, 0.0, 0.02, 0.0, 0.0};
  law.evaluateCell(0, q2, nullptr, g0, nullptr);
  EXPECT_EQ(g0[3], 1.0);
  // Shear and bending are elastic: T = k_t dt, M = k_w dw.
  const double q3[n] = {0.0, 0.001, 0.002, 0.0, 0.004, -0.001};
  law.evaluateCell(0, q3, nullptr, g0, nullptr);
  EXPECT_NEAR(g0[4], 40.0 * 0.003, 1e-15);
  EXPECT_NEAR(g0[5], 5.0 * -0.003, 1e-15);
  EXPECT_NEAR(g0[2], -5.0 * -0.003, 1e-15);
}
