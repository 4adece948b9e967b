// The overlap's energy partition (WeightedCellKernel, seed eq. 29) keeps a law's history: the
// trial history is the unweighted law's, energy, force and stiffness are w times the law's.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "PlasticSpringKernel.hpp"
#include "grainbridge/coupling/WeightedCellKernel.hpp"

using namespace grainbridge;

TEST(WeightedCellKernel, PassesHistoryThroughAndWeighsTheResponse) {
  auto law = std::make_shared<test::PlasticSpringKernel>();
  const double w = 0.3;
  coupling::WeightedCellKernel weighted(law, {w, 1.0}, {1.0, 1.0, 1.0});
  ASSERT_EQ(weighted.historySize(), law->historySize());
  ASSERT_GT(weighted.historySize(), 0);
  EXPECT_EQ(weighted.historyNames(), law->historyNames());
  constexpr int n = CellKernel::kCellDofs;
  // Opened to twice the yield opening: plastic, so the trial history moves.
  double q[n] = {0, 0, 0, 0.02, 0.001, 0.002};
  const int h = law->historySize();
  std::vector<double> committed(h), trialLaw(h), trialWeighted(h);
  law->initialHistory(0, committed.data());
  double eL, eW, gL[n], gW[n], HL[n * n], HW[n * n];
  law->evaluateCellWithHistory(0, q, committed.data(), trialLaw.data(), &eL, gL, HL);
  weighted.evaluateCellWithHistory(0, q, committed.data(), trialWeighted.data(), &eW, gW, HW);
  EXPECT_EQ(trialWeighted, trialLaw);
  EXPECT_NE(trialLaw, committed);
  EXPECT_DOUBLE_EQ(eW, w * eL);
  for (int i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(gW[i], w * gL[i]) << i;
  for (int i = 0; i < n * n; ++i) EXPECT_DOUBLE_EQ(HW[i], w * HL[i]) << i;
}
