// How far the DE window must grow (issue 15; coupling::WindowGrowthRule and the refinement
// criteria): the front of each criterion and the elements k = ceil((f + B h - s_0) / h) against
// closed forms of states made for the purpose. Runs on 1 and 2 ranks
// (coupling_window_growth_rule_test_np2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "CoupledScenes.hpp"
#include "InputErrorOf.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/coupling/WindowGrowthRule.hpp"

#ifndef GB_SOURCE_DIR
#error "GB_SOURCE_DIR (the project's source directory) must be defined"
#endif

using namespace grainbridge;
using coupling::CoupledModelEvaluator;
using coupling::WindowGrowthRule;

namespace {

using test::longBar;  // 21 particles at spacing d = 1 mm, 10 elements of 2d from particle 14 on

RCP<CoupledModelEvaluator> build(Teuchos::ParameterList& all) {
  return rcp(new CoupledModelEvaluator(all.sublist("Discrete Elements"), all.sublist("Micropolar Continuum"),
                                       all.sublist("Coupling"), Tpetra::getDefaultComm()));
}

using test::axialState;

Teuchos::ParameterList refinement(const std::string& criterion, const char* entry, double value, int buffer) {
  Teuchos::ParameterList list("Refinement");
  list.set("Criterion", criterion);
  list.set(entry, value);
  list.set("Buffer Elements", buffer);
  return list;
}

}  // namespace

// Bonds strained (epsilon = 1e-4) from the DE-only end up to particle j = 5 from that end, the
// rest of the bar displaced rigidly: the front is s_j = s of that particle. With the mesh
// beginning at s_0 = s(particle 14) = s_j + 9d and h = 2d, B = 2 needs no growth
// ((s_j + 4d - s_0) / h = -2.5) and B = 6 needs k = ceil(1.5) = 2. A threshold above the strain
// finds no front. Both orientations.
TEST(WindowGrowthRule, AxialStrainInTheBondsGivesItsFrontAndTheElementsToGrow) {
  const double eps = 1.0e-4, d = 1.0e-3;
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    auto all = test::coupledScene(longBar(mirrored));
    const auto model = build(*all);
    const double sign = mirrored ? -1.0 : 1.0;
    // Right: particle i at x = i d, s = x; Left: particle i at x = (i - 20) d, s = -x, the DE-only
    // end at particle 20 (s = 0). Either way the DE-only end is at s = 0 and s_j = 5d.
    const double sj = 5.0 * d, s0 = 14.0 * d;
    const auto u = [&](double x) { return sign * eps * std::min(sign * x, sj); };
    const auto x = axialState(*model, u);
    auto v = x->clone_v();
    Thyra::assign(v.ptr(), 0.0);
    for (const auto& [buffer, k] : {std::pair{2, 0}, {6, 2}}) {
      auto list = refinement("Axial Strain", "Threshold", 0.5 * eps, buffer);
      const WindowGrowthRule rule(list, *model);
      EXPECT_NEAR(rule.front(*model, *x, *v, 0.0), sj, 1e-15) << "buffer " << buffer;
      EXPECT_EQ(rule.elementsToGrow(*model, *x, *v, 0.0), k) << "buffer " << buffer << ", s_0 = " << s0;
    }
    auto high = refinement("Axial Strain", "Threshold", 2.0 * eps, 6);
    const WindowGrowthRule none(high, *model);
    EXPECT_EQ(none.front(*model, *x, *v, 0.0), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(none.elementsToGrow(*model, *x, *v, 0.0), 0);
  }
}

// Strain in the continuum alone: the last element (nodes 9 and 10 from the overlap, s from 32d to
// 34d) stretched, everything else at rest. Grains are needed there: the front is s = 34d, and
// with B = 2 the window must grow by k = (34d + 4d - 14d) / 2d = 12 elements (more than the mesh
// has: the rule says what is needed, WindowRefinement refuses what cannot be done).
TEST(WindowGrowthRule, AxialStrainAheadOfTheWindowIsSeenInTheContinuum) {
  const double eps = 2.0e-4, d = 1.0e-3;
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    auto all = test::coupledScene(longBar(mirrored));
    const auto model = build(*all);
    const double sign = mirrored ? -1.0 : 1.0;
    const double s9 = 32.0 * d;
    const auto x = axialState(*model, [&](double x) { return sign * eps * std::max(sign * x - s9, 0.0); });
    auto v = x->clone_v();
    Thyra::assign(v.ptr(), 0.0);
    auto list = refinement("Axial Strain", "Threshold", 0.5 * eps, 2);
    const WindowGrowthRule rule(list, *model);
    EXPECT_NEAR(rule.front(*model, *x, *v, 0.0), 34.0 * d, 1e-15);
    EXPECT_EQ(rule.elementsToGrow(*model, *x, *v, 0.0), 12);
  }
}

// Strain Gradient. A kink in the chain: bonds strained by epsilon up to particle j, the rest of
// the bar displaced rigidly. Bonds j - 1 and j differ by epsilon over one spacing d, every other
// pair by nothing, so the front is the outer point of that pair, s_{j+1} = (j + 1) d, for a
// threshold of 0.5 epsilon / d, and there is none at 2 epsilon / d. Every kink j = 1 .. 12 of the
// particle-only region: on 2 ranks one of them is the pair across the rank boundary (the
// imported neighbour). A uniform strain has no gradient at all, where Axial Strain holds
// everywhere. A kink in the continuum (elements of 2d strained beyond node 9, s = 32d): the pair
// of elements at node 9 differs by epsilon over 2d: front s_10 = 34d at 0.25 epsilon / d, none at
// 0.75 epsilon / d. Both orientations.
TEST(WindowGrowthRule, StrainGradientFindsTheKinkNotTheStrain) {
  const double eps = 1.0e-4, d = 1.0e-3;
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    auto all = test::coupledScene(longBar(mirrored));
    const auto model = build(*all);
    const double sign = mirrored ? -1.0 : 1.0;
    auto v = axialState(*model, [](double) { return 0.0; });
    const auto front = [&](const std::function<double(double)>& u, double threshold) {
      auto list = refinement("Strain Gradient", "Gradient Threshold", threshold, 2);
      return WindowGrowthRule(list, *model).front(*model, *axialState(*model, u), *v, 0.0);
    };
    for (int j = 1; j <= 12; ++j) {
      const double sj = j * d;
      const auto kink = [&](double x) { return sign * eps * std::min(sign * x, sj); };
      EXPECT_NEAR(front(kink, 0.5 * eps / d), sj + d, 1e-15) << "kink at particle " << j;
      EXPECT_EQ(front(kink, 2.0 * eps / d), -std::numeric_limits<double>::infinity()) << "kink at particle " << j;
    }
    const auto uniform = [&](double x) { return eps * x; };
    EXPECT_EQ(front(uniform, 1e-6 * eps / d), -std::numeric_limits<double>::infinity());
    auto strain = refinement("Axial Strain", "Threshold", 0.5 * eps, 2);
    EXPECT_NEAR(WindowGrowthRule(strain, *model).front(*model, *axialState(*model, uniform), *v, 0.0), 34.0 * d, 1e-15);
    const double s9 = 32.0 * d;
    const auto continuum = [&](double x) { return sign * eps * std::max(sign * x - s9, 0.0); };
    EXPECT_NEAR(front(continuum, 0.25 * eps / d), 34.0 * d, 1e-15);
    EXPECT_EQ(front(continuum, 0.75 * eps / d), -std::numeric_limits<double>::infinity());
  }
}

// The striker's contact is not a bond: the striker displaced alone (its contact cell compressed
// by 5 um over ~0.7 mm, a strain of ~7e-3 next to bonds at rest) gives no gradient front.
TEST(WindowGrowthRule, StrainGradientLeavesTheStrikersContactOut) {
  auto all = Teuchos::getParametersFromXmlFile(std::string(GB_SOURCE_DIR) + "/input/coupled_striker_hits_chain.xml");
  const auto model = build(*all);
  const double R = 5.0e-4, delta0 = 5.0e-7, d = 2.0 * R - delta0, origin = 2.9985e-2;
  const double xs = origin + 29.0 * d + R + 1.8e-4 + 1.0e-7;
  const auto x = axialState(*model, [&](double X) { return std::abs(X - xs) < 1e-9 ? -5.0e-6 : 0.0; });
  auto v = x->clone_v();
  Thyra::assign(v.ptr(), 0.0);
  auto list = refinement("Strain Gradient", "Gradient Threshold", 1e-3, 1);
  EXPECT_EQ(WindowGrowthRule(list, *model).front(*model, *x, *v, 0.0), -std::numeric_limits<double>::infinity());
}

// The striker scene (Continuum Side = Left, s = -x): the striker's centre at rest is
// x_s = Origin + 29 d + R + R_s + gap (Striker: the target's position, both radii and the gap),
// and the mesh begins at its End, x = 40d (s_0 = -40d). The front is s(x_s + u_s) + D: moved by
// the striker's displacement u_s = -5 um (toward the continuum). With D = 24.7 mm and B = 1, k =
// ceil((f + h - s_0) / h) in closed form.
TEST(WindowGrowthRule, StrikerDistanceFollowsTheStriker) {
  auto all = Teuchos::getParametersFromXmlFile(std::string(GB_SOURCE_DIR) + "/input/coupled_striker_hits_chain.xml");
  const auto model = build(*all);
  const double R = 5.0e-4, delta0 = 5.0e-7, d = 2.0 * R - delta0, origin = 2.9985e-2;
  const double xs = origin + 29.0 * d + R + 1.8e-4 + 1.0e-7, us = -5.0e-6, D = 2.47e-2, h = 2.0 * d;
  const double s0 = -3.998e-2;
  const auto body = model->particleModule().points().bodies.at(0).point;
  const auto x = axialState(*model, [&](double X) { return std::abs(X - xs) < 1e-9 ? us : 0.0; });
  auto v = x->clone_v();
  Thyra::assign(v.ptr(), 0.0);
  auto list = refinement("Striker Distance", "Distance", D, 1);
  const WindowGrowthRule rule(list, *model);
  const double f = -(xs + us) + D;
  EXPECT_NEAR(rule.front(*model, *x, *v, 0.0), f, 1e-15) << "the striker is point " << body;
  EXPECT_EQ(rule.elementsToGrow(*model, *x, *v, 0.0), static_cast<int>(std::ceil((f + h - s0) / h)));
  EXPECT_EQ(static_cast<int>(std::ceil((f + h - s0) / h)), 4);  // the case is not trivial
}

TEST(WindowGrowthRule, BadListsAreRefusedNamingTheEntry) {
  auto all = test::coupledScene(longBar(false));
  const auto model = build(*all);
  const auto message = [&](Teuchos::ParameterList list) {
    return test::inputErrorOf([&] { WindowGrowthRule(list, *model); });
  };
  Teuchos::ParameterList unknown = refinement("Axial Strain", "Threshold", 1e-3, 2);
  unknown.set("Criterion", "Curvature");
  EXPECT_NE(message(unknown).find("Curvature"), std::string::npos);
  EXPECT_NE(message(refinement("Axial Strain", "Threshold", 1e-3, 0)).find("Buffer Elements"), std::string::npos);
  EXPECT_NE(message(refinement("Axial Strain", "Threshold", -1e-3, 2)).find("Threshold"), std::string::npos);
  EXPECT_NE(message(refinement("Axial Strain", "Distance", 1e-3, 2)).find("belongs to Criterion = \"Striker Distance\""),
            std::string::npos);
  EXPECT_NE(message(refinement("Striker Distance", "Distance", 1e-3, 2)).find("needs a striking body"), std::string::npos);
  EXPECT_NE(message(refinement("Strain Gradient", "Threshold", 1e-3, 2)).find("belongs to Criterion = \"Axial Strain\""),
            std::string::npos);
  Teuchos::ParameterList noGradient = refinement("Strain Gradient", "Buffer Elements", 2, 2);
  EXPECT_NE(message(noGradient).find("Gradient Threshold"), std::string::npos);
}
