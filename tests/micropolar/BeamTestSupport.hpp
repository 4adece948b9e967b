#pragma once
/// \file BeamTestSupport.hpp
/// \brief Scene lists, dense views of f, K and M, dense solves and closed-form Timoshenko
/// solutions for the micropolar beam tests. Every helper works on any number of ranks (dense
/// results are replicated on every rank).

#include <cmath>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"
#include "grainbridge/solvers/SolverFactory.hpp"

namespace grainbridge::mptest {

using micropolar::MicropolarBeamModel;
using test::Extract;

/// Quartz-like micropolar material and a rectangular b x h section on a uniform mesh of
/// \p n elements over [0, L]; kappa and gamma nonzero so that every micropolar term acts.
inline Teuchos::ParameterList beamList(double L, int n, double h, double kappa = 4.0e9,
                                       double gamma = -1.0) {
  Teuchos::ParameterList p("Micropolar Continuum");
  auto& m = p.sublist("Material");
  m.set("Lambda", 1.16e10);
  m.set("Mu", 1.16e10);
  m.set("Kappa", kappa);
  // gamma has units of a force: scale it with mu h^2 so that it matters for every h.
  m.set("Gamma", gamma < 0.0 ? 0.05 * 1.16e10 * h * h : gamma);
  m.set("Density", 2650.0);
  m.set("Micro-Inertia", 0.02 * h * h);
  auto& s = p.sublist("Cross Section");
  s.set("Shape", "Rectangular");
  s.set("Width", 0.5 * h);
  s.set("Height", h);
  auto& mesh = p.sublist("Mesh");
  mesh.set("Start", 0.0);
  mesh.set("End", L);
  mesh.set("Number of Elements", n);
  p.sublist("Boundary Conditions");
  return p;
}

/// Displacement condition holding \p comps of \p nodes at \p value (0: a clamp).
inline void prescribe(Teuchos::ParameterList& p, const std::string& name, const std::vector<int>& nodes,
                      const std::vector<std::string>& comps, double value = 0.0) {
  auto& c = p.sublist("Boundary Conditions").sublist(name);
  c.set("Type", "Displacement");
  c.set("Nodes", Teuchos::Array<int>(nodes.begin(), nodes.end()));
  c.set("Components", Teuchos::Array<std::string>(comps.begin(), comps.end()));
  if (value != 0.0) {
    c.sublist("Function").set("Type", "Constant");
    c.sublist("Function").set("Value", value);
  }
}

/// Constant nodal force (or moment, comp "rotation") \p value on \p node.
inline void load(Teuchos::ParameterList& p, const std::string& name, int node, const std::string& comp,
                 double value) {
  auto& c = p.sublist("Boundary Conditions").sublist(name);
  c.set("Type", "Force");
  c.set("Nodes", Teuchos::Array<int>(1, node));
  c.set("Components", Teuchos::Array<std::string>(1, comp));
  c.sublist("Function").set("Type", "Constant");
  c.sublist("Function").set("Value", value);
}

inline Teuchos::RCP<MicropolarBeamModel> makeModel(Teuchos::ParameterList p,
                                                  RCP<const Comm> comm = Teuchos::null) {
  if (comm.is_null()) comm = Tpetra::getDefaultComm();
  return Teuchos::rcp(new MicropolarBeamModel(p, comm));
}

/// A distributed vector as a full std::vector on every rank (tests/common/ModelTesting.hpp).
using test::gatherAll;
inline std::vector<double> gather(const Vector& v) { return gatherAll(v); }
inline std::vector<double> gather(const Thyra::VectorBase<double>& v) { return gatherAll(v); }

/// A Thyra vector of the model's free space from a full std::vector (empty: zero).
inline RCP<Thyra::VectorBase<double>> freeVector(const MechanicsModelEvaluator& model,
                                                 const std::vector<double>& x) {
  auto v = Thyra::createMember(model.get_x_space());
  test::scatterAll(x, *v);
  return v;
}

inline int numFree(const MechanicsModelEvaluator& model) { return model.get_x_space()->dim(); }

/// f(x, x'' = a, t) on the free dofs (x empty: zero).
inline std::vector<double> residual(const MechanicsModelEvaluator& model, const std::vector<double>& x,
                                    const std::vector<double>& a = {}, double t = 1.0) {
  test::State s;
  s.x = x.empty() ? std::vector<double>(model.get_x_space()->dim(), 0.0) : x;
  s.xDotDot = a;
  s.t = t;
  return test::residual(model, s);
}

/// W = beta K + coeff M on the free dofs as a dense row-major matrix (the model is linear, so x
/// does not matter; it is passed to exercise the assembly).
inline std::vector<double> denseW(const MechanicsModelEvaluator& model, double beta, double coeff,
                                  const std::vector<double>& x = {}) {
  test::State s;
  s.x = x.empty() ? std::vector<double>(model.get_x_space()->dim(), 0.0) : x;
  s.t = 1.0;
  return test::denseW(model, s, beta, coeff);
}

/// Solves A x = b (dense, row-major A) by LU; A is copied.
inline std::vector<double> denseSolve(std::vector<double> A, std::vector<double> b) {
  const int n = static_cast<int>(b.size());
  // LAPACK is column-major: solve A^T y = b on the row-major copy, i.e. transpose first.
  std::vector<double> At(A.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) At[j * n + i] = A[i * n + j];
  std::vector<int> ipiv(n);
  int info = 0;
  Teuchos::LAPACK<int, double>().GESV(n, 1, At.data(), n, ipiv.data(), b.data(), n, &info);
  if (info != 0) throw std::runtime_error("denseSolve: GESV info " + std::to_string(info));
  return b;
}

/// Static solution of the linear model by a dense solve: K x = -f(x = 0).
inline std::vector<double> solveStaticDense(const MechanicsModelEvaluator& model) {
  auto f0 = residual(model, {});
  for (double& v : f0) v = -v;
  return denseSolve(denseW(model, 1.0, 0.0), f0);
}

/// Static solution through grainbridge::solvers::SolverFactory (Solver Type NOX, one load step).
inline std::vector<double> solveStaticNox(const Teuchos::RCP<MicropolarBeamModel>& model) {
  auto piro = Teuchos::rcp(new Teuchos::ParameterList("Piro"));
  piro->set("Solver Type", "NOX");
  piro->sublist("Load Stepping").set("Number of Steps", 1);
  piro->sublist("Newton").set("Relative Tolerance", 1.0e-13);
  return test::solveFinalState(model, *piro);
}

/// All nodal dofs (3 per node: u, v, theta) of free state \p x at t = 1, prescribed ones included.
inline std::vector<double> nodalDofs(const MechanicsModelEvaluator& model, const std::vector<double>& x) {
  auto fields = model.evaluateFields(*freeVector(model, x), nullptr, nullptr, 1.0, 1.0);
  return gather(*fields.q);
}

inline double maxAbs(const std::vector<double>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

/// Closed-form Timoshenko cantilever (clamped at x = 0) under tip force P: tip deflection
/// P L^3 / (3 EI) + P L / GA and tip rotation P L^2 / (2 EI).
struct CantileverSolution {
  double deflection, rotation;
};
inline CantileverSolution timoshenkoCantilever(double P, double L, double EI, double GA) {
  return {P * L * L * L / (3.0 * EI) + P * L / GA, P * L * L / (2.0 * EI)};
}

}  // namespace grainbridge::mptest
