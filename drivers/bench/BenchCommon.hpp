#pragma once
/// \file BenchCommon.hpp
/// \brief Setup shared by the benchmarks of drivers/bench: the benchmark DE chain (Linear bonds,
/// quartz-like spheres, particle 0 clamped), its initial velocity field, resident-set readings,
/// and one explicit central-difference step through any Thyra::ModelEvaluator with a diagonal
/// mass (v += dt/2 a; x += dt v; f = f(x, x'' = 0, t); a = -M^-1 f; v += dt/2 a), and the main
/// of a one-rank benchmark driver.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Thyra_ModelEvaluator.hpp>
#include <Thyra_ModelEvaluatorBase.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "grainbridge/core/AllocatorPolicy.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"

namespace grainbridge::bench {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
using ThyraVector = Thyra::VectorBase<double>;

// The chain of the benchmarks: Linear bonds, quartz-like spheres, left end clamped.
constexpr double kRadius = 5.0e-4;           // m
constexpr double kDensity = 2650.0;          // kg/m^3
constexpr double kOverlap = 1.0e-6;          // m, "Initial Overlap" (default)
constexpr double kNormalStiffness = 1.0e7;   // N/m
constexpr double kTangentStiffness = 1.0e7;  // N/m
constexpr double kBendingStiffness = 1.0;    // N m / rad

/// The "Discrete Elements" list of an \p n particle chain, with the keys of
/// input/dem_axial_pulse.xml (Linear bonds, particle 0 clamped).
inline Teuchos::ParameterList chainParameters(long long n) {
  Teuchos::ParameterList de("Discrete Elements");
  de.set("Number of Particles", static_cast<int>(n));
  de.set("Radius", kRadius);
  de.set("Density", kDensity);
  de.set("Young's Modulus", 2.9e10);
  de.set("Poisson's Ratio", 0.25);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Law", std::string("Linear"));
  bond.set("Initial Overlap", kOverlap);
  bond.set("Normal Stiffness", kNormalStiffness);
  bond.set("Tangential Stiffness", kTangentStiffness);
  bond.set("Bending Stiffness", kBendingStiffness);
  Teuchos::ParameterList& clamp = de.sublist("Boundary Conditions").sublist("Clamp left end");
  clamp.set("Type", std::string("Displacement"));
  clamp.set("Particles", Teuchos::Array<int>(1, 0));
  clamp.set("Components", Teuchos::Array<std::string>(Teuchos::tuple<std::string>("x", "y", "rotation")));
  return de;
}

/// Initial velocity of dof \p component of particle \p p (a smooth, deterministic field).
inline double initialVelocity(long long p, int component) {
  const double s = static_cast<double>(p);
  switch (component) {
    case 0: return 1.0e-3 * std::sin(0.37 * s);
    case 1: return 1.0e-3 * std::cos(0.23 * s);
    default: return 1.0e-3 / kRadius * std::sin(0.11 * s + 0.5);
  }
}

// ---------------------------------------------------------------------------------------------
// Memory measurement

inline long long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<long long>(sysconf(_SC_PAGESIZE));
}

/// Resets the peak resident set (VmHWM); false if the kernel does not allow it.
inline bool resetPeakResident() {
  std::ofstream clear("/proc/self/clear_refs");
  if (!clear) return false;
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

inline long long peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      long long kb = 0;
      status >> kb;
      return kb * 1024;
    }
    status.ignore(1 << 20, '\n');
  }
  return -1;
}

// ---------------------------------------------------------------------------------------------
// One explicit central-difference step through a Thyra::ModelEvaluator

/// The state and work vectors of an explicit step of \p model, with either the inverse mass
/// diagonal \p minv (on the x space; a = -minv .* f) or, for a mass that is not diagonal, the
/// factored mass \p massInverse (a = -M^-1 f, one solve per step, as CentralDifferenceStepper
/// does). x, v start at 0 (set them before calling accelerate()); InArgs/OutArgs are reused.
struct ExplicitStepper {
  Teuchos::RCP<const Thyra::ModelEvaluator<double>> model;
  Teuchos::RCP<ThyraVector> x, v, a, f, zero, minv;
  std::shared_ptr<const solvers::MassMatrixInverse> massInverse;
  Thyra::ModelEvaluatorBase::InArgs<double> in;
  Thyra::ModelEvaluatorBase::OutArgs<double> out;
  double dt = 0.0, t = 0.0;

  ExplicitStepper(const Teuchos::RCP<const Thyra::ModelEvaluator<double>>& me,
                  const ThyraVector& inverseMassDiagonal, double timeStep)
      : ExplicitStepper(me, timeStep) {
    minv = Thyra::createMember(model->get_x_space());
    Thyra::copy(inverseMassDiagonal, minv.ptr());
  }
  ExplicitStepper(const Teuchos::RCP<const Thyra::ModelEvaluator<double>>& me,
                  std::shared_ptr<const solvers::MassMatrixInverse> mass, double timeStep)
      : ExplicitStepper(me, timeStep) {
    massInverse = std::move(mass);
  }

 private:
  ExplicitStepper(const Teuchos::RCP<const Thyra::ModelEvaluator<double>>& me, double timeStep)
      : model(me), dt(timeStep) {
    const auto space = model->get_x_space();
    x = Thyra::createMember(space);
    v = Thyra::createMember(space);
    a = Thyra::createMember(space);
    f = Thyra::createMember(space);
    zero = Thyra::createMember(space);
    Thyra::assign(x.ptr(), 0.0);
    Thyra::assign(v.ptr(), 0.0);
    Thyra::assign(a.ptr(), 0.0);
    Thyra::assign(f.ptr(), 0.0);
    Thyra::assign(zero.ptr(), 0.0);
    in = model->createInArgs();
    in.set_x(x);
    in.set_x_dot_dot(zero);
    in.set_t(t);
    out = model->createOutArgs();
    out.set_f(f);
  }


 public:
  /// a = -M^-1 f(x, x'' = 0, t)
  void accelerate() {
    model->evalModel(in, out);
    if (massInverse) {
      massInverse->apply(*f, *a);
      Thyra::scale(-1.0, a.ptr());
      return;
    }
    Thyra::assign(a.ptr(), 0.0);
    Thyra::ele_wise_prod(-1.0, *minv, *f, a.ptr());
  }

  void step() {
    Thyra::Vp_StV(v.ptr(), 0.5 * dt, *a);
    Thyra::Vp_StV(x.ptr(), dt, *v);
    t += dt;
    in.set_t(t);
    accelerate();
    Thyra::Vp_StV(v.ptr(), 0.5 * dt, *a);
  }
};

/// The main of a benchmark driver that runs on one MPI rank: the MPI and Kokkos scope, a refusal
/// on more rank (\p name: \p why), Google Benchmark's command line, \p registerBenchmarks(), the
/// run, \p afterRun() (e.g. a summary table) and \p release(), which must drop every Tpetra object
/// the benchmarks kept before Kokkos and MPI are finalized. An exception stops the driver with its
/// message. Returns the exit status.
template <class Register, class AfterRun, class Release>
int runSerialBenchmarks(int argc, char** argv, const char* name, const char* why, Register registerBenchmarks,
                        AfterRun afterRun, Release release) {
  // The drivers' heap policy, so that what is measured is what a run does
  // (GRAINBRIDGE_DEFAULT_MALLOC=1 measures glibc's default instead).
  const bool reused = reuseFreedMemory();
  std::fprintf(stderr, "%s: heap policy %s\n", name,
               reused ? "reuse freed memory (mmap off)" : "C library default");
  Tpetra::ScopeGuard mpi(&argc, &argv);
  int status = 0;
  {
    const auto comm = Tpetra::getDefaultComm();
    if (comm->getSize() != 1) {
      if (comm->getRank() == 0) std::fprintf(stderr, "%s: run on one MPI rank (%s)\n", name, why);
      return 1;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    try {
      registerBenchmarks();
      benchmark::RunSpecifiedBenchmarks();
      benchmark::Shutdown();
      afterRun();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      status = 1;
    }
    release();
  }
  return status;
}

}  // namespace grainbridge::bench
