// The overlap's energy partition (WeightedCellKernel, seed eq. 29) keeps a law's history: the
// trial history is the unweighted law's, energy, force and stiffness are w times the law's, and
// the increments of the dissipation variables w times the law's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "ChainFixtures.hpp"
#include "PlasticSpringKernel.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/WeightedCellKernel.hpp"
#include "grainbridge/dem/BondFailureModel.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"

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

namespace {

/// Bond 0 of a glued pair of radius-R quartz grains with a breakable Hertz-Mindlin bond, as the
/// full chain (dem::ParticleChainKernel) sees it.
std::shared_ptr<const dem::ParticleChainKernel> breakablePair() {
  auto de = test::chainList(2, "Hertz-Mindlin", 5.0e-4);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Breakable", true);
  bond.set("Tensile Strength", 8.0e7);
  bond.set("Shear Strength", 8.0e8);
  bond.set("Friction Coefficient", 0.5);
  validateAndSetDefaults(de, *dem::ParticleChain::getValidParameters());
  return std::make_shared<const dem::ParticleChainKernel>(std::make_shared<const dem::ParticleChain>(de));
}

/// One cell driven through a list of states, committing after each: its history after each.
struct DrivenCell {
  explicit DrivenCell(const CellKernel& k) : kernel(k), committed(k.historySize()), trial(k.historySize()) {
    kernel.initialHistory(0, committed.data());
  }
  void step(const double* q) {
    double f[CellKernel::kCellDofs];
    kernel.evaluateCellWithHistory(0, q, committed.data(), trial.data(), nullptr, f, nullptr);
    committed = trial;
  }
  const CellKernel& kernel;
  std::vector<double> committed, trial;
};

}  // namespace

// A breakable bond in the overlap (weight w): it breaks in the step in which the full chain's
// bond breaks (the unweighted criterion, on the same deformation), and what it dissipates -- the
// energy its break releases and, once broken, its friction work -- is w times the full bond's, so
// T + U + D keeps its balance in the weighted energy (eq. 29). The slip and the failure mode
// pass through unweighted.
TEST(WeightedCellKernel, WeighsWhatABreakingBondDissipatesNotWhetherItBreaks) {
  auto law = breakablePair();
  const double w = 0.25;
  coupling::WeightedCellKernel weighted(law, {w}, {1.0, 1.0});
  EXPECT_EQ(weighted.failureVariable(), law->failureVariable());
  EXPECT_EQ(weighted.dissipationVariables(), law->dissipationVariables());
  EXPECT_EQ(weighted.failureModeName(dem::kBrokenInTension), law->failureModeName(dem::kBrokenInTension));
  ASSERT_EQ(law->dissipationVariables(),
            (std::vector<int>{dem::ParticleChainKernel::kFrictionWork, dem::ParticleChainKernel::kBreakEnergy}));
  DrivenCell full(*law), share(weighted);
  // Pulled apart in steps of 1e-9 m (the glue holds 5e-7 m of overlap: it breaks on the way),
  // then pushed back into contact and slid sideways, so the broken pair rubs (friction work).
  std::vector<std::array<double, 6>> path;
  for (int k = 1; k <= 400; ++k) path.push_back({0, 0, 0, 1.0e-9 * k, 0, 0});
  for (int k = 1; k <= 400; ++k) path.push_back({0, 0, 0, -2.0e-7, 1.0e-9 * k, 0});
  int breakStep = -1;
  for (size_t k = 0; k < path.size(); ++k) {
    full.step(path[k].data());
    share.step(path[k].data());
    const int state = dem::ParticleChainKernel::kState, slip = dem::ParticleChainKernel::kSlip;
    ASSERT_EQ(share.committed[state], full.committed[state]) << "step " << k;
    ASSERT_EQ(share.committed[slip], full.committed[slip]) << "step " << k;
    if (breakStep < 0 && full.committed[state] != dem::kIntact) breakStep = static_cast<int>(k);
    // Equal but for round-off: each step's increment is formed and added with a few roundings
    // (relative eps each), which accumulate over the k + 1 increments so far.
    const double roundOff = 4.0 * static_cast<double>(k + 1) * std::numeric_limits<double>::epsilon();
    for (int d : law->dissipationVariables())
      ASSERT_NEAR(share.committed[d], w * full.committed[d], roundOff * std::abs(full.committed[d])) << "step " << k;
  }
  // The path did what it is for: a break in tension on the way out, friction work on the way back.
  EXPECT_GT(breakStep, 0);
  EXPECT_EQ(full.committed[dem::ParticleChainKernel::kState], dem::kBrokenInTension);
  EXPECT_GT(full.committed[dem::ParticleChainKernel::kBreakEnergy], 0.0);
  EXPECT_GT(full.committed[dem::ParticleChainKernel::kFrictionWork], 0.0);
}
