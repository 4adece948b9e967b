// The micropolar beam model evaluator: symmetry of K and M, Jacobian and energy gradient against
// central finite differences, axial patch tests, rigid-body motions, the cantilever against the
// closed-form Timoshenko solution (through SolverFactory / NOX), 1 vs 2 ranks, and bad input.
// Runs on 1 and 2 ranks (every helper replicates dense results on all ranks).
#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <random>

#include <Teuchos_XMLParameterListHelpers.hpp>

#include "BeamTestSupport.hpp"
#include "InputErrorOf.hpp"
#include "grainbridge/core/Errors.hpp"

using namespace grainbridge;
using namespace grainbridge::mptest;

namespace {

/// Effective stiffnesses computed here from eq. (15) integrated over the b x h section, independent
/// of the element code: EA = (lambda+2mu+kappa) A, GA = (mu+kappa) A, EI = (lambda+2mu+kappa) I + gamma A.
struct Stiffness {
  double EA, GA, EI;
};
Stiffness expectedStiffness(const Teuchos::ParameterList& p) {
  const auto& m = p.sublist("Material");
  const auto& s = p.sublist("Cross Section");
  const double b = s.get<double>("Width"), h = s.get<double>("Height");
  const double A = b * h, I = b * h * h * h / 12.0;
  const double Ec = m.get<double>("Lambda") + 2.0 * m.get<double>("Mu") + m.get<double>("Kappa");
  return {Ec * A, (m.get<double>("Mu") + m.get<double>("Kappa")) * A, Ec * I + m.get<double>("Gamma") * A};
}

std::vector<double> randomVector(int n, double scale, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = scale * d(gen);
  return v;
}

double symmetryDefect(const std::vector<double>& A, int n) {
  double d = 0.0, s = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      d = std::max(d, std::abs(A[i * n + j] - A[j * n + i]));
      s = std::max(s, std::abs(A[i * n + j]));
    }
  return d / s;
}

/// A clamped-free beam on an irregular mesh with a load on every dof type.
Teuchos::ParameterList loadedCantilever(const std::string& shear, const std::string& mass = "Consistent") {
  auto p = beamList(1.0, 7, 0.1);
  p.sublist("Mesh").set("Grading", 0.4);
  p.set("Shear Formulation", shear);
  p.set("Mass", mass);
  prescribe(p, "Clamp", {0}, {"x", "y", "rotation"});
  load(p, "Tip force", -1, "y", 1.0e3);
  load(p, "Tip axial", -1, "x", 2.0e3);
  load(p, "Mid moment", 3, "rotation", 50.0);
  return p;
}

}  // namespace

// The stored energy of eqs. (11)-(12) under eq. (13) is the quadratic form
// 1/2 int EA u'^2 + GA gamma^2 + EI theta'^2 dx (docs/theory), so K = d2U/dD2 is symmetric, contrary
// to the seed's remark on eq. (20). The entries B_ia D_i B_ib are computed identically for (a,b) and
// (b,a), so the assembled K must be symmetric to the last bit (tolerance 1e-15 relative).
TEST(MicropolarModel, StiffnessAndMassAreSymmetric) {
  for (const std::string shear : {"Interdependent", "Reduced Integration"}) {
    auto model = makeModel(loadedCantilever(shear));
    const int n = numFree(*model);
    EXPECT_LE(symmetryDefect(denseW(*model, 1.0, 0.0), n), 1e-15) << shear;
    EXPECT_LE(symmetryDefect(denseW(*model, 0.0, 1.0), n), 1e-15) << shear;
  }
  // The element matrix, including the theta-u and theta-v blocks the seed calls unsymmetric.
  auto model = makeModel(loadedCantilever("Interdependent"));
  double K[36];
  model->element().stiffness(2, K);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) EXPECT_EQ(K[a * 6 + b], K[b * 6 + a]) << a << "," << b;
}

// f is linear in x and in x'', so central differences have no truncation error; what is left is
// round-off eps |f| / h ~ 1e-16 * |K||x| / (1e-3 |x|) ~ 1e-13 relative: 1e-8 leaves ample margin
// and still catches a wrong entry (an error in any entry of K is O(1) relative).
TEST(MicropolarModel, JacobianAndMassMatchCentralDifferences) {
  for (const std::string shear : {"Interdependent", "Reduced Integration"}) {
    auto model = makeModel(loadedCantilever(shear));
    const int n = numFree(*model);
    const auto x = randomVector(n, 1e-4, 7);
    const auto K = denseW(*model, 1.0, 0.0, x);
    const auto M = denseW(*model, 0.0, 1.0, x);
    const auto W = denseW(*model, 2.0, 3.0, x);
    std::vector<double> Kfd(n * n), Mfd(n * n);
    const double h = 1e-7;
    for (int j = 0; j < n; ++j) {
      auto xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const auto fp = residual(*model, xp), fm = residual(*model, xm);
      std::vector<double> ap(n, 0.0), am(n, 0.0);
      ap[j] = 1.0;
      am[j] = -1.0;
      const auto gp = residual(*model, x, ap), gm = residual(*model, x, am);
      for (int i = 0; i < n; ++i) {
        Kfd[i * n + j] = (fp[i] - fm[i]) / (2.0 * h);
        Mfd[i * n + j] = (gp[i] - gm[i]) / 2.0;
      }
    }
    double dK = 0, sK = 0, dM = 0, sM = 0, dW = 0;
    for (int i = 0; i < n * n; ++i) {
      dK = std::max(dK, std::abs(K[i] - Kfd[i]));
      sK = std::max(sK, std::abs(Kfd[i]));
      dM = std::max(dM, std::abs(M[i] - Mfd[i]));
      sM = std::max(sM, std::abs(Mfd[i]));
      dW = std::max(dW, std::abs(W[i] - 2.0 * K[i] - 3.0 * M[i]));
    }
    std::cout << "[verification] FD Jacobian, " << shear << ": max |K - K_fd| / max |K| = " << dK / sK
              << ", mass " << dM / sM << "\n";
    EXPECT_LE(dK / sK, 1e-8) << shear;
    EXPECT_LE(dM / sM, 1e-8) << shear;
    EXPECT_LE(dW / (2.0 * sK), 1e-14) << shear;  // W = beta K + coeff M, assembled in one pass
  }
}

// Energy, gradient and Hessian come from one quadratic form: U = 1/2 q^T K q exactly (up to
// round-off 1e-14), and f_int = dU/dq by central differences of U (exact for a quadratic up to
// round-off eps U / h^2 ~ 1e-16 * |K| x^2 / (1e-6 x)^2 ... ; with h = 1e-3 |x| this is ~1e-10).
TEST(MicropolarModel, InternalForceIsTheEnergyGradient) {
  auto p = beamList(2.0, 6, 0.2);
  p.sublist("Mesh").set("Grading", 2.0);
  auto model = makeModel(p);  // no conditions: every dof is free, f = f_int
  const int n = numFree(*model);
  const auto x = randomVector(n, 1e-3, 11);
  const auto K = denseW(*model, 1.0, 0.0);
  auto energy = [&](const std::vector<double>& q) {
    return model->evaluateFields(*freeVector(*model, q), nullptr, nullptr, 1.0).energies.potential;
  };
  double quad = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) quad += 0.5 * x[i] * K[i * n + j] * x[j];
  EXPECT_NEAR(energy(x), quad, 1e-13 * quad);
  const auto f = residual(*model, x);
  const double h = 1e-6;
  double d = 0.0;
  for (int j = 0; j < n; ++j) {
    auto xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    d = std::max(d, std::abs((energy(xp) - energy(xm)) / (2.0 * h) - f[j]));
  }
  std::cout << "[verification] energy: |U - q^T K q / 2| / U = " << std::abs(energy(x) - quad) / quad
            << ", max |dU/dq_fd - f_int| / max |f_int| = " << d / maxAbs(f) << "\n";
  EXPECT_LE(d / maxAbs(f), 1e-6);
}

// Uniform axial strain on an irregular mesh (patch test): linear u is in the element space, so the
// nodal values are exact to round-off (1e-12 relative; the condition number of K is ~ N^2 * ratio
// of the element lengths ~ 1e3, times eps). Two variants: tip force and prescribed end displacement.
TEST(MicropolarModel, AxialPatchTestIsExact) {
  const std::vector<double> xs = {0.0, 0.13, 0.2, 0.45, 0.5, 0.81, 1.3};
  for (int variant = 0; variant < 2; ++variant) {
    auto p = beamList(1.0, 1, 0.1);
    p.sublist("Mesh").set("Node Coordinates", Teuchos::Array<double>(xs.begin(), xs.end()));
    const double P = 3.0e4, delta = 1.0e-4, L = xs.back();
    if (variant == 0) {
      prescribe(p, "Clamp", {0}, {"x", "y", "rotation"});
      load(p, "Pull", -1, "x", P);
    } else {
      prescribe(p, "Left", {0}, {"x", "y"});
      prescribe(p, "Right u", {-1}, {"x"}, delta);
      prescribe(p, "Right v", {-1}, {"y"});
    }
    const Stiffness k = expectedStiffness(p);
    auto model = makeModel(p);
    const auto q = nodalDofs(*model, solveStaticDense(*model));
    const double scale = variant == 0 ? P * L / k.EA : delta;
    double worst = 0.0;
    for (size_t i = 0; i < xs.size(); ++i) {
      const double exact = variant == 0 ? P * xs[i] / k.EA : delta * xs[i] / L;
      worst = std::max(worst, std::abs(q[3 * i] - exact) / scale);
      EXPECT_NEAR(q[3 * i], exact, 1e-12 * scale) << "node " << i;
      EXPECT_NEAR(q[3 * i + 1], 0.0, 1e-12 * scale) << "node " << i;
      EXPECT_NEAR(q[3 * i + 2], 0.0, 1e-12 * scale / L) << "node " << i;
    }
    std::cout << "[verification] axial patch test (" << (variant == 0 ? "tip force" : "end displacement")
              << "): max |u - u_exact| / u(L) = " << worst << "\n";
  }
}

// A rigid motion u = a, v = b + c x, theta = c (rigid rotation c: gamma^sh = v' - theta = 0,
// theta' = 0, and the micro-rotation equals the macro-rotation r_3 = (v' + theta)/2 = c) must give
// f_int = 0 and U = 0 up to round-off: |f_int| <= 1e-13 |K| |q|.
TEST(MicropolarModel, RigidBodyMotionHasNoInternalForce) {
  for (const std::string shear : {"Interdependent", "Reduced Integration"}) {
    auto p = beamList(1.5, 9, 0.15);
    p.sublist("Mesh").set("Grading", 3.0);
    p.set("Shear Formulation", shear);
    auto model = makeModel(p);
    const auto& mesh = model->mesh();
    std::vector<double> x(3 * mesh.numNodes());
    const double a = 1e-3, b = -2e-3, c = 5e-3;
    for (long long i = 0; i < mesh.numNodes(); ++i) {
      x[3 * i] = a;
      x[3 * i + 1] = b + c * mesh.node(i);
      x[3 * i + 2] = c;
    }
    const auto f = residual(*model, x);
    const double Knorm = maxAbs(denseW(*model, 1.0, 0.0));
    std::cout << "[verification] rigid body, " << shear << ": max |f_int| / (max |K| max |q|) = "
              << maxAbs(f) / (Knorm * maxAbs(x)) << "\n";
    EXPECT_LE(maxAbs(f), 1e-13 * Knorm * maxAbs(x)) << shear;
    const double U = model->evaluateFields(*freeVector(*model, x), nullptr, nullptr, 1.0).energies.potential;
    EXPECT_LE(std::abs(U), 1e-13 * Knorm * maxAbs(x) * maxAbs(x)) << shear;
  }
}

// The interdependent formulation's stiffness is the exact Timoshenko element stiffness, so the nodal
// values of a cantilever under a tip force are exact on any mesh (here graded): 1e-10 relative is
// round-off (cond(K) ~ 1e6) with margin. Solved by the production path (SolverFactory, NOX).
TEST(MicropolarModel, CantileverTipLoadIsNodallyExact) {
  for (const double h : {0.5, 0.05, 0.005}) {  // L/h = 2, 20, 200
    auto p = beamList(1.0, 6, h);
    p.sublist("Mesh").set("Grading", 0.3);
    const double P = -1.0e-3 * 1.16e10 * h * h * h;  // keeps the deflection moderate for every h
    prescribe(p, "Clamp", {0}, {"x", "y", "rotation"});
    load(p, "Tip force", -1, "y", P);
    const Stiffness k = expectedStiffness(p);
    auto model = makeModel(p);
    EXPECT_DOUBLE_EQ(model->element().bendingStiffness(), k.EI);
    EXPECT_DOUBLE_EQ(model->element().shearStiffness(), k.GA);
    EXPECT_DOUBLE_EQ(model->element().axialStiffness(), k.EA);
    const auto q = nodalDofs(*model, solveStaticNox(model));
    const auto exact = timoshenkoCantilever(P, 1.0, k.EI, k.GA);
    const long long N = model->mesh().numElements();
    std::cout << "[verification] cantilever, Interdependent, graded 6 elements, L/h = " << 1 / h
              << ": tip deflection rel. error " << std::abs(q[3 * N + 1] / exact.deflection - 1)
              << ", tip rotation rel. error " << std::abs(q[3 * N + 2] / exact.rotation - 1) << "\n";
    EXPECT_NEAR(q[3 * N + 1], exact.deflection, 1e-10 * std::abs(exact.deflection)) << "L/h " << 1 / h;
    EXPECT_NEAR(q[3 * N + 2], exact.rotation, 1e-10 * std::abs(exact.rotation)) << "L/h " << 1 / h;
    for (long long i = 0; i <= N; ++i) {  // v(x) = P (x^2/2 - x^3/6)/EI + P x/GA (L = 1), theta = P (x - x^2/2)/EI
      const double x = model->mesh().node(i);
      EXPECT_NEAR(q[3 * i + 1], P * (x * x / 2 - x * x * x / 6) / k.EI + P * x / k.GA,
                  1e-10 * std::abs(exact.deflection));
      EXPECT_NEAR(q[3 * i + 2], P * (x - x * x / 2) / k.EI, 1e-10 * std::abs(exact.rotation));
      EXPECT_NEAR(q[3 * i], 0.0, 1e-12 * std::abs(exact.deflection));
    }
  }
}

// Consistent and lumped mass: the translational mass of the u and v dofs adds up to rho A L, the
// rotational to rho (I + j A) L (exact sums of the element matrices, 1e-14 relative), and the lumped
// matrix is diagonal.
TEST(MicropolarModel, MassMatricesHaveTheBeamsMass) {
  for (const std::string mass : {"Consistent", "Lumped"}) {
    auto p = beamList(1.2, 5, 0.1);
    p.sublist("Mesh").set("Grading", 2.5);
    p.set("Mass", mass);
    auto model = makeModel(p);
    const int n = numFree(*model);
    const auto M = denseW(*model, 0.0, 1.0);
    double sum[3] = {0, 0, 0}, offDiagonal = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i % 3 == j % 3) sum[i % 3] += M[i * n + j];
        if (i != j) offDiagonal = std::max(offDiagonal, std::abs(M[i * n + j]));
        if (i % 3 != j % 3) {
          EXPECT_EQ(M[i * n + j], 0.0);  // S = 0: no u-theta coupling
        }
      }
    const double b = 0.05, h = 0.1, A = b * h, I = b * h * h * h / 12, rho = 2650, j = 0.02 * h * h;
    EXPECT_NEAR(sum[0], rho * A * 1.2, 1e-14 * rho * A * 1.2) << mass;
    EXPECT_NEAR(sum[1], rho * A * 1.2, 1e-14 * rho * A * 1.2) << mass;
    EXPECT_NEAR(sum[2], rho * (I + j * A) * 1.2, 1e-14 * rho * (I + j * A) * 1.2) << mass;
    if (mass == "Lumped") {
      EXPECT_EQ(offDiagonal, 0.0);
    } else {
      EXPECT_GT(offDiagonal, 0.0);
    }
  }
}

// The same scene on all ranks of the run and on one rank (a split communicator) gives the same
// nodal solution to 1e-12 relative with the same solver (the 1-vs-2-rank requirement; in
// the np2 run the partition is real, in the serial run the comparison is trivial): dense LAPACK
// solves of the gathered K, and SolverFactory / NOX with Amesos2. Between the two solvers
// (different factorizations) the difference is round-off times cond(K) ~ 1e5: 1e-9 relative.
TEST(MicropolarModel, SameSolutionOnAllRanksAndOnOneRank) {
  auto comm = Tpetra::getDefaultComm();
  auto self = comm->split(comm->getRank(), 0);
  ASSERT_EQ(self->getSize(), 1);
  auto p = loadedCantilever("Interdependent");
  p.sublist("Mesh").set("Number of Elements", 33);
  auto all = makeModel(p, comm);
  auto one = makeModel(p, self);
  auto compare = [](const std::vector<double>& a, const std::vector<double>& b, double tol,
                    const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    const double scale = maxAbs(b);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tol * scale) << what << ", dof " << i;
  };
  const auto Ka = denseW(*all, 1.0, 0.0), Ko = denseW(*one, 1.0, 0.0);
  compare(Ka, Ko, 1e-15, "K");
  const auto denseOne = nodalDofs(*one, solveStaticDense(*one));
  compare(nodalDofs(*all, solveStaticDense(*all)), denseOne, 1e-12, "dense solve, all ranks vs one");
  const auto noxOne = nodalDofs(*one, solveStaticNox(one));
  compare(noxOne, denseOne, 1e-9, "NOX vs dense on one rank");
  compare(nodalDofs(*all, solveStaticNox(all)), noxOne, 1e-12, "NOX, all ranks vs one");
}

namespace {

/// Builds the model from \p p and returns the InputError message ("" if none was thrown).
std::string inputErrorOf(Teuchos::ParameterList p) {
  return test::inputErrorOf([&] { makeModel(p); });
}

}  // namespace

TEST(MicropolarModel, BadInputNamesTheParameter) {
  auto base = beamList(1.0, 4, 0.1);
  prescribe(base, "Clamp", {0}, {"x", "y", "rotation"});
  struct Case {
    std::string what, expect;
    std::function<void(Teuchos::ParameterList&)> edit;
  };
  const std::vector<Case> cases = {
      {"negative shear modulus", "Material->Mu",
       [](auto& p) { p.sublist("Material").set("Mu", -1.0e9); }},
      {"negative Young's modulus", "Material->Young's Modulus",
       [](auto& p) {
         p.sublist("Material").set("Elastic Constants", "Young-Poisson");
         p.sublist("Material").set("Young's Modulus", -2.9e10);
       }},
      {"kappa < 0", "Material->Kappa", [](auto& p) { p.sublist("Material").set("Kappa", -1.0); }},
      {"gamma < 0", "Material->Gamma", [](auto& p) { p.sublist("Material").set("Gamma", -1.0); }},
      {"|beta| > gamma", "Material->Beta", [](auto& p) { p.sublist("Material").set("Beta", 1.0e9); }},
      {"lambda too negative", "Material->Lambda",
       [](auto& p) { p.sublist("Material").set("Lambda", -2.0e10); }},
      {"zero density", "Material->Density", [](auto& p) { p.sublist("Material").set("Density", 0.0); }},
      {"zero-length element", "element 2",
       [](auto& p) {
         p.sublist("Mesh").set("Node Coordinates", Teuchos::Array<double>({0.0, 0.3, 0.6, 0.6, 1.0}));
       }},
      {"decreasing coordinates", "Mesh->Node Coordinates",
       [](auto& p) { p.sublist("Mesh").set("Node Coordinates", Teuchos::Array<double>({0.0, 0.5, 0.4})); }},
      {"End before Start", "Mesh->End", [](auto& p) { p.sublist("Mesh").set("End", -1.0); }},
      {"no elements", "Mesh->Number of Elements",
       [](auto& p) { p.sublist("Mesh").set("Number of Elements", 0); }},
      {"rectangle without height", "Cross Section->Height",
       [](auto& p) { p.sublist("Cross Section").remove("Height"); }},
      {"circle without radius", "Cross Section->Radius",
       [](auto& p) { p.sublist("Cross Section").set("Shape", "Circular"); }},
      {"negative width", "Cross Section->Width",
       [](auto& p) { p.sublist("Cross Section").set("Width", -0.1); }},
      {"unknown shape", "Shape", [](auto& p) { p.sublist("Cross Section").set("Shape", "Hexagonal"); }},
      {"unknown parameter", "Youngs Modulus", [](auto& p) { p.sublist("Material").set("Youngs Modulus", 1.0); }},
      {"node out of range", "Nodes",
       [](auto& p) { prescribe(p, "Far", {17}, {"x"}); }},
  };
  for (const auto& c : cases) {
    auto p = base;
    c.edit(p);
    const std::string msg = inputErrorOf(p);
    EXPECT_NE(msg, "") << c.what << ": no InputError";
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.what << ": message \"" << msg
                                                     << "\" does not name " << c.expect;
  }
  EXPECT_EQ(inputErrorOf(base), "");  // and the base scene itself is valid
}

// The shipped scene input/fe_cantilever_tip_load.xml: its "Micropolar Continuum" and "Piro" lists
// run through MicropolarBeamModel and SolverFactory give the closed-form tip values its comment
// states (1e-10 relative: the Interdependent element is nodally exact, see CantileverTipLoadIsNodallyExact).
TEST(MicropolarModel, CantileverSceneFileGivesTheClosedFormTip) {
  auto scene = Teuchos::getParametersFromXmlFile(GB_SOURCE_DIR "/input/fe_cantilever_tip_load.xml");
  Teuchos::ParameterList& mp = scene->sublist("Micropolar Continuum");
  auto model = Teuchos::rcp(new MicropolarBeamModel(mp, Tpetra::getDefaultComm()));
  auto piro = Teuchos::sublist(scene, "Piro");
  piro->sublist("Newton").set("Print Iterations", false);
  const auto q = nodalDofs(*model, test::solveFinalState(model, *piro));
  const size_t N = q.size() / 3 - 1;
  const double EI = 3.596e10 * 1e-12 / 12.0 + 2900.0 * 1e-6, GA = 1.276e10 * 1e-6;
  const auto exact = timoshenkoCantilever(-0.1, 1e-2, EI, GA);
  EXPECT_NEAR(q[3 * N + 1], exact.deflection, 1e-10 * std::abs(exact.deflection));
  EXPECT_NEAR(q[3 * N + 2], exact.rotation, 1e-10 * std::abs(exact.rotation));
  EXPECT_NEAR(exact.deflection, -5.73128e-6, 1e-11);  // the value quoted in the scene's comment
  EXPECT_NEAR(exact.rotation, -8.47937e-4, 1e-9);
}
