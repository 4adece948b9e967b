// The regions of Fig. 4: roles of particles and nodes for the seed's layout (11 particles, 4
// elements), and refusal of inconsistent layouts with messages naming the culprit.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/OverlapRegions.hpp"

using namespace grainbridge;
using coupling::OverlapRegions;

namespace {

OverlapRegions regions(double a, double b, double c,
                       coupling::ContinuumSide side = coupling::ContinuumSide()) {
  Teuchos::ParameterList pl("Regions");
  pl.set("Prescribed Overlap Start", a);
  pl.set("Ghost Overlap Start", b);
  pl.set("Ghost Overlap End", c);
  return OverlapRegions(pl, side);
}

const coupling::ContinuumSide kLeft(coupling::ContinuumSide::Side::Left);

/// The seed's layout reflected x -> -x: particles at -10 .. 0 mm, nodes at -12 .. -4 mm.
std::vector<double> negated(std::vector<double> x) {
  for (double& v : x) v = -v;
  std::reverse(x.begin(), x.end());
  return x;
}

std::vector<double> seedParticles() {
  std::vector<double> x;
  for (int i = 0; i <= 10; ++i) x.push_back(1e-3 * i);  // 11 particles, 1 mm apart
  return x;
}

const std::vector<double> kSeedNodes = {4e-3, 6e-3, 8e-3, 10e-3, 12e-3};  // 4 elements

void expectInputError(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

/// Every role list of \p got against \p expected (the same struct, written out).
void expectRoles(const OverlapRegions::Roles& got, const OverlapRegions::Roles& expected) {
  EXPECT_EQ(got.freeParticles, expected.freeParticles);
  EXPECT_EQ(got.ghostParticles, expected.ghostParticles);
  EXPECT_EQ(got.projectionParticles, expected.projectionParticles);
  EXPECT_EQ(got.prescribedNodes, expected.prescribedNodes);
  EXPECT_EQ(got.freeNodes, expected.freeNodes);
}

}  // namespace

TEST(OverlapRegions, SeedLayoutOfFigure4) {
  expectRoles(regions(4e-3, 6e-3, 10e-3).classify(seedParticles(), kSeedNodes),
              {{0, 1, 2, 3, 4, 5, 6}, {7, 8, 9, 10}, {4, 5, 6}, {0, 1}, {2, 3, 4}});
}

TEST(OverlapRegions, EmptyPrescribedOverlapLeavesEveryNodeFree) {
  const auto r = regions(4e-3, 4e-3, 10e-3).classify(seedParticles(), kSeedNodes);
  EXPECT_TRUE(r.prescribedNodes.empty());
  EXPECT_TRUE(r.projectionParticles.empty());
  EXPECT_EQ(r.freeNodes.size(), 5u);
  EXPECT_EQ(r.ghostParticles, (std::vector<long long>{5, 6, 7, 8, 9, 10}));
}

TEST(OverlapRegions, RefusesInconsistentLayouts) {
  expectInputError([] { regions(6e-3, 4e-3, 10e-3); }, "Ghost Overlap Start");
  expectInputError([] { regions(4e-3, 6e-3, 5e-3); }, "Ghost Overlap End");
  expectInputError([] { regions(4e-3, 6e-3, 8e-3).classify(seedParticles(), kSeedNodes); },
                   "particle 9");  // x = 9 mm > c: the chain reaches into B-bar
  expectInputError([] { regions(3e-3, 6e-3, 10e-3).classify(seedParticles(), kSeedNodes); },
                   "mesh must start at a");
  expectInputError([] { regions(4e-3, 7e-3, 10e-3).classify(seedParticles(), kSeedNodes); },
                   "must start and end on FE nodes");
  expectInputError([] { regions(4e-3, 6e-3, 13e-3).classify(seedParticles(), kSeedNodes); },
                   "right of the last node");
  expectInputError([] { regions(5e-3, 6e-3, 10e-3).classify(seedParticles(), {4e-3, 6e-3, 8e-3, 10e-3}); },
                   "node 0");  // x = 4 mm < a: a node in the pure particle region
}

TEST(OverlapRegions, LeftIsTheMirrorImageOfFigure4) {
  // Continuum Side = Left: B-bar (..., c), B-tilde [c, b), B-hat [b, a], B^DE (a, ...), with
  // a = -4, b = -6, c = -10 mm: particle i of the mirror is particle 10 - i of the seed.
  expectRoles(regions(-4e-3, -6e-3, -10e-3, kLeft).classify(negated(seedParticles()), negated(kSeedNodes)),
              {{4, 5, 6, 7, 8, 9, 10}, {0, 1, 2, 3}, {4, 5, 6}, {3, 4}, {0, 1, 2}});
}

TEST(OverlapRegions, LeftRefusesTheMirrorsOfTheInconsistentLayouts) {
  const auto P = negated(seedParticles()), N = negated(kSeedNodes);
  // The order: a >= b >= c, each refusal naming the parameter and the orientation.
  expectInputError([] { regions(-6e-3, -4e-3, -10e-3, kLeft); }, "Ghost Overlap Start");
  expectInputError([] { regions(-6e-3, -4e-3, -10e-3, kLeft); }, "a >= b >= c");
  expectInputError([] { regions(-4e-3, -6e-3, -5e-3, kLeft); }, "Ghost Overlap End");
  expectInputError([] { regions(4e-3, 6e-3, 10e-3, kLeft); }, "Continuum Side = Left");  // Right's order
  expectInputError([&] { regions(-4e-3, -6e-3, -8e-3, kLeft).classify(P, N); }, "particle 0");  // x = -10 mm < c
  expectInputError([&] { regions(-4e-3, -6e-3, -8e-3, kLeft).classify(P, N); }, "the chain must start inside");
  expectInputError([&] { regions(-3e-3, -6e-3, -10e-3, kLeft).classify(P, N); }, "mesh must end at a");
  expectInputError([&] { regions(-4e-3, -7e-3, -10e-3, kLeft).classify(P, N); }, "must start and end on FE nodes");
  expectInputError([&] { regions(-4e-3, -6e-3, -13e-3, kLeft).classify(P, N); }, "left of the first node");
  expectInputError([&] { regions(-4e-3, -6e-3, -10e-3, kLeft).classify({-9e-3, -8e-3, -7e-3, -6e-3, -5e-3, -4e-3}, N); },
                   "left of the first particle");  // c beyond the chain: the overlap not covered
  expectInputError([] { regions(-5e-3, -6e-3, -10e-3, kLeft).classify(negated(seedParticles()), {-10e-3, -8e-3, -6e-3, -4e-3}); },
                   "node 3");  // x = -4 mm > a: a node in the pure particle region
}
