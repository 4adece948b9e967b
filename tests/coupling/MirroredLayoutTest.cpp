// Coupling -> Continuum Side = Left is the mirror image of the seed's layout (Right): the same
// scene reflected x -> -x must give the reflected answer. Under the reflection a point's axial
// displacement and its rotation change sign (theta is a rotation about z: x -> -x turns it the
// other way), the transverse displacement does not; forces and moments likewise. So with point
// i -> N-1-i, (q_x, q_y, omega) -> (-q_x, q_y, -omega) for particles and nodes alike.
//
// Checked for every strategy (Bridging Scale, Arlequin with a penalty and with multipliers,
// Interface):
//  - the layout: roles (ghosts, driven nodes) and the energy partition's weights of bonds,
//    particles, elements and nodes map onto each other;
//  - the kinematics: the coupled module states of a mirrored x are the mirrored states (the ghost
//    interpolation, with its rotation-dependent transverse term, and the bridging-scale projection);
//  - the dynamics: f(x'', x) at a mirrored state (displacements and accelerations) is the
//    mirrored residual (inertia, weighted energies, constraint);
//  - a static solve (clamp, tip force along x and y and a tip moment) gives the mirrored answer.
// The two scenes differ only in the round-off of the positions (the mirrored chain sums its
// spacings from -(N-1) d), so the answers agree to round-off: 1e-12 of each field's largest
// value for the states and residuals, 1e-11 for the static solve (eps times the condition number
// of the cantilever's bending; measured 0 .. 5.6e-13).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "CoupledScenes.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"

using namespace grainbridge;
using namespace grainbridge::test;
using coupling::CoupledModelEvaluator;

namespace {

constexpr double kTolerance = 1e-12;
/// A direct solve carries eps kappa(W) of round-off (the cantilever's bending): measured 5.6e-13
/// at most (Bridging Scale), asserted 1e-11.
constexpr double kSolveTolerance = 1e-11;

struct Case {
  const char* strategy;
  const char* enforcement;
};

/// The seed's layout (11 particles, 4 elements) with linear bonds, particle 0 clamped, the last
/// node loaded along x and y and by a moment; \p mirrored: its mirror image (particle N-1
/// clamped, node 0 loaded by -Fx, Fy, -M).
CoupledSceneSpec spec(const Case& c, bool mirrored, const std::string& law = "Linear") {
  CoupledSceneSpec s;
  s.law = law;
  if (law == "Hertz-Mindlin") s.overlap = 5.0e-7;
  s.strategy = c.strategy;
  s.enforcement = c.enforcement;
  s.mirrored = mirrored;
  const double sign = mirrored ? -1.0 : 1.0;
  const int tip = mirrored ? 0 : -1;
  s.deConditions = clamp("Particles", mirrored ? -1 : 0);
  s.feConditions = condition("Fx", "Force", "Nodes", tip, "x", sign * 2.0e-2) +
                   condition("Fy", "Force", "Nodes", tip, "y", -1.0e-3) +
                   condition("M", "Force", "Nodes", tip, "rotation", sign * 3.0e-7);
  return s;
}

RCP<CoupledModelEvaluator> build(const CoupledSceneSpec& s) {
  auto scene = coupledScene(s);
  return rcp(new CoupledModelEvaluator(scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"),
                                       scene->sublist("Coupling"), Tpetra::getDefaultComm()));
}

/// Point i -> N-1-i and (x, y, rotation) -> (-x, y, -rotation) of a 3-dofs-per-point vector.
std::vector<double> mirror(const std::vector<double>& v) {
  const size_t n = v.size() / 3;
  std::vector<double> m(v.size());
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < 3; ++k) m[3 * (n - 1 - i) + k] = (k == 1 ? 1.0 : -1.0) * v[3 * i + k];
  return m;
}

template <class T>
std::vector<T> reversed(std::vector<T> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

/// The module states (every dof of both modules) of unknowns \p x, as full vectors.
struct Fields {
  std::vector<double> q, d;
};
Fields fieldsOf(const CoupledModelEvaluator& m, const std::vector<double>& x) {
  auto xv = Thyra::createMember(m.get_x_space());
  scatterAll(x, *xv);
  Vector q(m.particleModule().dofSplit().freeMap()), d(m.continuumModule().dofSplit().freeMap());
  m.moduleDisplacements(*xv, 0.0, q, d);
  return {gatherAll(q), gatherAll(d)};
}

/// The unknowns of \p m whose free dofs take the values \p q, \p d (multipliers 0).
std::vector<double> unknownsOf(const CoupledModelEvaluator& m, const Fields& f) {
  Vector q(m.particleModule().dofSplit().freeMap()), d(m.continuumModule().dofSplit().freeMap());
  auto qt = Thyra::createVector<double, LO, GO, Node>(Teuchos::rcpFromRef(q));
  auto dt = Thyra::createVector<double, LO, GO, Node>(Teuchos::rcpFromRef(d));
  scatterAll(f.q, *qt);
  scatterAll(f.d, *dt);
  auto x = Thyra::createMember(m.get_x_space());
  m.restrictToUnknowns(q, d, *x);
  return gatherAll(*x);
}

/// max_i |a_i - b_i| over the largest |b_i| of the same component (x, y, rotation; \p stride 3),
/// over the largest |b_i| of all (\p stride 1).
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b, size_t stride) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t k = 0; k < stride; ++k) {
    double diff = 0.0, scale = 0.0;
    for (size_t i = k; i < a.size() && i < b.size(); i += stride) {
      diff = std::max(diff, std::abs(a[i] - b[i]));
      scale = std::max(scale, std::abs(b[i]));
    }
    if (scale > 0.0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

/// The primal unknowns of x (the multipliers, numbered last, differ in order between the two).
std::vector<double> primal(const CoupledModelEvaluator& m, std::vector<double> x) {
  x.resize(static_cast<size_t>(m.numFreeParticleDofs() + m.numFreeNodeDofs()));
  return x;
}

class MirroredLayout : public ::testing::TestWithParam<Case> {};

TEST_P(MirroredLayout, RolesAndWeightsAreTheMirrorImage) {
  const auto right = build(spec(GetParam(), false)), left = build(spec(GetParam(), true));
  const auto& R = right->layout();
  const auto& L = left->layout();
  EXPECT_EQ(L.ghostParticle, reversed(R.ghostParticle));
  EXPECT_EQ(L.drivenNode, reversed(R.drivenNode));
  EXPECT_EQ(left->particleRoles(), reversed(right->particleRoles()));
  EXPECT_EQ(left->nodeRoles(), reversed(right->nodeRoles()));
  EXPECT_EQ(left->numFreeParticleDofs(), right->numFreeParticleDofs());
  EXPECT_EQ(left->numFreeNodeDofs(), right->numFreeNodeDofs());
  EXPECT_EQ(left->numMultipliers(), right->numMultipliers());
  for (const auto& [l, r] : {std::pair{&L.weights.bonds, &R.weights.bonds}, {&L.weights.particles, &R.weights.particles},
                             {&L.weights.elements, &R.weights.elements}, {&L.weights.nodes, &R.weights.nodes}}) {
    ASSERT_EQ(l->size(), r->size());
    for (size_t i = 0; i < l->size(); ++i) EXPECT_NEAR((*l)[i], (*r)[r->size() - 1 - i], kTolerance) << i;
  }
}

TEST_P(MirroredLayout, StatesAndResidualsOfMirroredStatesAreMirrored) {
  for (const std::string law : {"Linear", "Hertz-Mindlin"}) {
  SCOPED_TRACE(law);
  const auto right = build(spec(GetParam(), false, law)), left = build(spec(GetParam(), true, law));
  // A deterministic state of the Right model (no multipliers: their numbering differs), its
  // accelerations too, and their mirror images as unknowns of the Left model.
  const size_t n = static_cast<size_t>(right->numFreeParticleDofs() + right->numFreeNodeDofs());
  const size_t all = n + static_cast<size_t>(right->numMultipliers());
  State sR{std::vector<double>(all, 0.0), std::vector<double>(all, 0.0), 0.0, {}};
  for (size_t i = 0; i < n; ++i) {
    const double r = std::sin(1.3 * static_cast<double>(i) + 0.2), a = std::cos(0.7 * static_cast<double>(i));
    sR.x[i] = i % 3 == 2 ? 1e-5 * r : 1e-8 * r;
    sR.xDotDot[i] = i % 3 == 2 ? 1e3 * a : 1.0 * a;
  }
  const Fields qR = fieldsOf(*right, sR.x), aR = fieldsOf(*right, sR.xDotDot);
  const Fields qL{mirror(qR.q), mirror(qR.d)}, aL{mirror(aR.q), mirror(aR.d)};
  State sL{unknownsOf(*left, qL), unknownsOf(*left, aL), 0.0, {}};
  // Kinematics: the Left model's states of those unknowns (ghosts and driven nodes included)
  // are the mirrored ones.
  const Fields back = fieldsOf(*left, sL.x);
  EXPECT_LT(relativeDifference(back.q, qL.q, 3), kTolerance);
  EXPECT_LT(relativeDifference(back.d, qL.d, 3), kTolerance);
  // Dynamics: f is a vector of x's layout; its free-dof entries read through the identity rows
  // of B (fieldsOf), mirrored, are the Left model's residual.
  const auto fR = residual(*right, sR), fL = residual(*left, sL);
  const Fields rR = fieldsOf(*right, fR);
  const auto expected = unknownsOf(*left, {mirror(rR.q), mirror(rR.d)});
  EXPECT_LT(relativeDifference(primal(*left, fL), primal(*left, expected), 3), kTolerance);
  // A control that can fail: the unmirrored state is not a mirror image.
  const Fields plain = fieldsOf(*left, unknownsOf(*left, qR));
  EXPECT_GT(relativeDifference(plain.q, qL.q, 3), 1e-3);
  }
}

TEST_P(MirroredLayout, StaticSolutionIsTheMirrorImage) {
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "NOX");
  piro.sublist("Stratimikos").set("Linear Solver Type", "Amesos2");  // direct: the saddle point
  piro.sublist("Load Stepping").set("Number of Steps", 1);
  piro.sublist("Newton").set("Relative Tolerance", 1e-12);  // linear bonds: one exact step
  const auto right = build(spec(GetParam(), false)), left = build(spec(GetParam(), true));
  const Fields R = fieldsOf(*right, solveFinalState(right, piro));
  const Fields L = fieldsOf(*left, solveFinalState(left, piro));
  const double dq = relativeDifference(L.q, mirror(R.q), 3), dd = relativeDifference(L.d, mirror(R.d), 3);
  std::printf("  %s: particles %.2e, nodes %.2e of each component's largest value\n", GetParam().strategy, dq, dd);
  EXPECT_LT(dq, kSolveTolerance);
  EXPECT_LT(dd, kSolveTolerance);
  // Every component is loaded: the comparison sees axial, transverse and rotational fields.
  for (size_t k = 0; k < 3; ++k) EXPECT_NE(R.d[R.d.size() - 3 + k], 0.0) << k;
}

// The handshake damping (Bridging Scale, FineScaleDamping) on a B-hat of two elements: its profile
// rises from a to b in either orientation, so the damping force of a mirrored velocity is the
// mirrored force (Quadratic profile: a profile read the wrong way round would differ by O(1)).
TEST(MirroredLayout, HandshakeDampingForceIsMirrored) {
  auto damped = [](bool mirrored) {
    CoupledSceneSpec s = spec(Case{"Bridging Scale", ""}, mirrored);
    s.ghostStartParticle = 8;  // B-hat = [4d, 8d]: particles 4..8
    auto scene = coupledScene(s);
    scene->sublist("Coupling").sublist("Handshake Damping").set("Type", "Fine Scale").set("Profile", "Quadratic");
    return rcp(new CoupledModelEvaluator(scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"),
                                         scene->sublist("Coupling"), Tpetra::getDefaultComm()));
  };
  const auto right = damped(false), left = damped(true);
  ASSERT_NE(right->handshakeDamping(), nullptr);
  // Velocities only (x = 0, x'' = 0): f is the damping force B_Q^T K_d q'.
  const size_t n = static_cast<size_t>(right->numFreeParticleDofs() + right->numFreeNodeDofs());
  State sR{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), 0.0, {}};
  sR.xDot.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) sR.xDot[i] = (i % 3 == 2 ? 1e2 : 1e-1) * std::sin(2.1 * static_cast<double>(i) + 0.5);
  const Fields vR = fieldsOf(*right, sR.xDot);
  State sL{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), 0.0, {}};
  sL.xDot = unknownsOf(*left, {mirror(vR.q), mirror(vR.d)});
  const auto fR = residual(*right, sR), fL = residual(*left, sL);
  const Fields gR = fieldsOf(*right, fR);
  const auto expected = unknownsOf(*left, {mirror(gR.q), mirror(gR.d)});
  EXPECT_GT(*std::max_element(fR.begin(), fR.end()), 0.0);  // the band damps this velocity
  EXPECT_LT(relativeDifference(fL, expected, 3), kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Strategies, MirroredLayout,
                         ::testing::Values(Case{"Bridging Scale", ""}, Case{"Arlequin", "Penalty"},
                                           Case{"Arlequin", "Lagrange Multipliers"}, Case{"Interface", ""}),
                         [](const auto& info) {
                           std::string n = std::string(info.param.strategy) + info.param.enforcement;
                           n.erase(std::remove_if(n.begin(), n.end(), [](char ch) { return !std::isalnum(ch); }), n.end());
                           return n;
                         });

}  // namespace
