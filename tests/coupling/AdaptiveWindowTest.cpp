// A run's DE window (issue 15; coupling::AdaptiveWindow): when it checks, by how much it grows,
// and what it does when the mesh cannot give the growth asked for. The references are the rule's
// closed forms (WindowGrowthRuleTest) and WindowRefinement's own refusals, asked independently.
// Runs on 1 and 2 ranks (coupling_adaptive_window_test_np2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "CoupledScenes.hpp"
#include "InputErrorOf.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/AdaptiveWindow.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"

using namespace grainbridge;
using coupling::AdaptiveWindow;
using coupling::CoupledModelEvaluator;
using coupling::WindowRefinement;

namespace {

WindowRefinement::Scene sceneOf(const Teuchos::ParameterList& all) {
  return {all.sublist("Discrete Elements"), all.sublist("Micropolar Continuum"), all.sublist("Coupling")};
}

RCP<CoupledModelEvaluator> build(const WindowRefinement::Scene& scene) {
  WindowRefinement::Scene copy = scene;  // the constructor calibrates the continuum list
  return rcp(new CoupledModelEvaluator(copy.particles, copy.continuum, copy.coupling, Tpetra::getDefaultComm()));
}

using test::axialState;

Teuchos::ParameterList refinement(double threshold, int buffer, int interval) {
  Teuchos::ParameterList list("Refinement");
  list.set("Criterion", "Axial Strain");
  list.set("Threshold", threshold);
  list.set("Buffer Elements", buffer);
  list.set("Check Interval", interval);
  return list;
}

struct Bar {
  Teuchos::RCP<Teuchos::ParameterList> all;
  WindowRefinement::Scene scene;
  RCP<CoupledModelEvaluator> model;
  explicit Bar(bool mirrored) : all(test::coupledScene(test::longBar(mirrored))), scene(sceneOf(*all)), model(build(scene)) {}
};

}  // namespace

// The state of WindowGrowthRule's first test: bonds strained by 1e-4 up to s = 5d from the DE-only
// end, the rest rigid; with B = 6 the rule asks for k = 2 (closed form there). Checked every 3
// steps: nothing at steps 1 and 2, the growth at step 3; applied, the window has grown by 2
// elements: 2 p = 4 particles more, 2 nodes fewer (p = h / d = 2).
TEST(AdaptiveWindow, ChecksEveryCheckIntervalStepsAndGrowsAsTheRuleAsks) {
  const double eps = 1.0e-4, d = 1.0e-3;
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    Bar bar(mirrored);
    const double sign = mirrored ? -1.0 : 1.0;
    const auto x = axialState(*bar.model, [&](double X) { return sign * eps * std::min(sign * X, 5.0 * d); });
    auto v = x->clone_v();
    Thyra::assign(v.ptr(), 0.0);
    auto list = refinement(0.5 * eps, 6, 3);
    AdaptiveWindow window(bar.scene, list, *bar.model);
    EXPECT_FALSE(window.plan(*bar.model, 1, *x, *v, 0.0));
    EXPECT_FALSE(window.plan(*bar.model, 2, *x, *v, 0.0));
    const auto growth = window.plan(*bar.model, 3, *x, *v, 0.0);
    ASSERT_TRUE(growth);
    EXPECT_EQ(growth->refinement->elements(), 2);
    EXPECT_EQ(growth->elementsAsked, 2);
    EXPECT_NEAR(growth->front, sign * 5.0 * d, 1e-15);  // x of the front
    EXPECT_TRUE(window.saturation().empty());
    const auto moved = window.apply(*growth, *bar.model, *x, *v, *v, 0.0);
    EXPECT_EQ(window.elementsGrown(), 2);
    EXPECT_EQ(growth->model->particleModule().numPoints(), bar.model->particleModule().numPoints() + 4);
    EXPECT_EQ(growth->model->continuumModule().numPoints(), bar.model->continuumModule().numPoints() - 2);
    EXPECT_TRUE(moved.x->space()->isCompatible(*growth->model->get_x_space()));
    // At rest nothing grows, and the window is not saturated by it.
    auto rest = Thyra::createMember(growth->model->get_x_space());
    Thyra::assign(rest.ptr(), 0.0);
    EXPECT_FALSE(window.plan(*growth->model, 6, *rest, *rest, 0.0));
    EXPECT_TRUE(window.saturation().empty());
  }
}

// Strain everywhere (a uniform 1e-4): the front is the mesh's far end, s = 34d, and with B = 2 the
// rule asks for k = (34d + 4d - 14d) / 2d = 12, more than the 10-element mesh has. The window
// grows by the largest k the mesh can give (the model of k + 1 is refused, asked here
// independently of the window), is saturated, says why, and is not checked again.
TEST(AdaptiveWindow, GrowsAsFarAsTheMeshAllowsAndIsThenSaturated) {
  const double eps = 1.0e-4;
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    Bar bar(mirrored);
    const auto x = axialState(*bar.model, [&](double X) { return eps * X; });
    auto v = x->clone_v();
    Thyra::assign(v.ptr(), 0.0);
    auto list = refinement(0.5 * eps, 2, 1);
    AdaptiveWindow window(bar.scene, list, *bar.model);
    const auto growth = window.plan(*bar.model, 1, *x, *v, 0.0);
    ASSERT_TRUE(growth);
    EXPECT_EQ(growth->elementsAsked, 12);
    const int k = growth->refinement->elements();
    EXPECT_GE(k, 1);
    EXPECT_LT(k, 12);
    // k + 1 cannot be built: refused by the lists or by the coupled model.
    const std::string refused = test::inputErrorOf([&] { build(WindowRefinement(bar.scene, k + 1).refined()); });
    EXPECT_FALSE(refused.empty()) << "a growth by " << k + 1 << " elements was possible";
    EXPECT_NE(window.saturation().find("asked for 12 elements and the mesh could give " + std::to_string(k)),
              std::string::npos)
        << window.saturation();
    window.apply(*growth, *bar.model, *x, *v, *v, 0.0);
    EXPECT_FALSE(window.plan(*growth->model, 2, *axialState(*growth->model, [&](double X) { return eps * X; }), *v, 0.0))
        << "a saturated window is not checked again";
  }
}

// A scene whose window cannot grow at all is refused before the run, naming the entry: per-particle
// radii (the new grains' radii would be unknown).
TEST(AdaptiveWindow, ASceneWhoseWindowCannotGrowIsRefused) {
  test::CoupledSceneSpec spec = test::longBar(false);
  auto all = test::coupledScene(spec);
  all->sublist("Discrete Elements").set("Radii", Teuchos::Array<double>(static_cast<size_t>(spec.particles), spec.radius));
  const auto scene = sceneOf(*all);
  const auto model = build(scene);
  auto list = refinement(1e-6, 2, 1);
  const std::string message = test::inputErrorOf([&] { AdaptiveWindow(scene, list, *model); });
  EXPECT_NE(message.find("cannot grow"), std::string::npos) << message;
  EXPECT_NE(message.find("Radii"), std::string::npos) << message;
}
