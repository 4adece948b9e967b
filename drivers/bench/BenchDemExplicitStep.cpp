/// \file BenchDemExplicitStep.cpp
/// \brief Cost of one explicit central-difference step of an N-particle DE chain (issues 2 and
/// 16): through the Thyra::ModelEvaluator of grainbridge::dem::ParticleChainModel stepped by the
/// registered "Central Difference" stepper (its fused step, through the Stepper interface), through
/// the same model stepped by Thyra vector operations (BenchCommon's ExplicitStepper, the generic
/// path), and as a plain C++ loop over std::vector<double> with the same physics (Linear bond law,
/// same lever arms, same bond kinematics, same lumped masses, particle 0 clamped).
///
/// One step (all paths): v += dt/2 a; x += dt v; f = f(x, x'' = 0, t); a = -M^-1 f; v += dt/2 a.
///
/// Before a size is benchmarked, the paths are built (plain loop first, then the Thyra path, then
/// the stepper), their resident-set growth is measured, they run 10 steps from the same initial
/// velocity field, and the run aborts unless their states agree to 1e-12 (relative, max norm). The
/// benchmarks then keep stepping these states. At the end a table "N, stepper ns/step, ..." is
/// printed.
///
/// Run: build/bin/bench_dem_explicit_step --benchmark_min_time=0.2

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Thyra_ModelEvaluatorBase.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "BenchCommon.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/SolutionState.hpp"
#include "grainbridge/solvers/Stepper.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

namespace {

using grainbridge::GO;
using grainbridge::LO;
using grainbridge::RCP;
using grainbridge::dem::ParticleChainModel;

using namespace grainbridge::bench;
constexpr int kCheckSteps = 10;
constexpr double kCheckTolerance = 1.0e-12;

/// Sets the free dofs of \p v to initialVelocity().
void setInitialVelocity(const ParticleChainModel& model, long long n, ThyraVector& v) {
  const auto& split = model.dofSplit();
  auto vt = Extract::getTpetraVector(Teuchos::rcpFromRef(v));
  auto view = vt->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (long long p = 0; p < n; ++p)
    for (int k = 0; k < grainbridge::kDofsPerPoint; ++k) {
      const LO lid = model.topology().ownedDof(p, k);
      if (!split.isPrescribed(lid)) view(split.splitLid(lid), 0) = initialVelocity(p, k);
    }
}

// ---------------------------------------------------------------------------------------------
// Path 1: through the Thyra::ModelEvaluator

struct ModelEvaluatorPath {
  RCP<ParticleChainModel> model;
  std::unique_ptr<ExplicitStepper> stepper;  // drivers/bench/BenchCommon.hpp

  ModelEvaluatorPath(long long n, double timeStep) {
    Teuchos::ParameterList de = chainParameters(n);
    model = Teuchos::rcp(new ParticleChainModel(de, Tpetra::getDefaultComm()));
    {
      // The mass is diagonal (lumped particle masses): keep its inverse diagonal.
      const grainbridge::solvers::MassMatrixInverse massInverse(*model, model->getNominalValues(),
                                                                Teuchos::null);
      if (!massInverse.isDiagonal()) {
        std::fprintf(stderr, "bench_dem_explicit_step: the DE chain mass is not diagonal\n");
        std::abort();
      }
      stepper = std::make_unique<ExplicitStepper>(model, *massInverse.inverseDiagonal(), timeStep);
    }
    setInitialVelocity(*model, n, *stepper->v);
    stepper->accelerate();
  }

  void step() { stepper->step(); }
};

// ---------------------------------------------------------------------------------------------
// Path 1b: the same model stepped by the registered Central Difference stepper

struct StepperPath {
  RCP<ParticleChainModel> model;
  std::unique_ptr<grainbridge::solvers::Stepper> stepper;
  grainbridge::solvers::SolutionState state;
  double dt;

  StepperPath(long long n, double timeStep) : dt(timeStep) {
    Teuchos::ParameterList de = chainParameters(n);
    model = Teuchos::rcp(new ParticleChainModel(de, Tpetra::getDefaultComm()));
    const auto& entry = grainbridge::solvers::stepperRegistry().at("Central Difference", "Solver Type");
    Teuchos::ParameterList p;
    p.set("Time Step", timeStep);
    p.set("Final Time", 1.0);
    p.set("Check Time Step", false);
    p.validateParametersAndSetDefaults(*entry.validParameters());
    stepper = entry.create(p);
    state = grainbridge::solvers::SolutionState::nominal(*model);
    setInitialVelocity(*model, n, *state.v);
    grainbridge::solvers::StepperContext context;
    context.model = model;
    context.name = "Central Difference";
    stepper->initialize(context, state);
  }

  void step() {
    stepper->takeStep(state, dt, state.t + dt);
    state.t += dt;
  }
};

// ---------------------------------------------------------------------------------------------
// Path 2: a plain loop over std::vector<double>, dofs [q_x, q_y, omega] per particle

struct PlainLoopPath {
  long long n;
  double dt, t = 0.0;
  std::vector<double> q, v, a, f, minv;  // 3 n each
  std::vector<double> la, lb;            // lever arms, n - 1 each

  PlainLoopPath(long long numParticles, double timeStep)
      : n(numParticles), dt(timeStep), q(3 * n, 0.0), v(3 * n, 0.0), a(3 * n, 0.0),
        f(3 * n, 0.0), minv(3 * n, 0.0), la(n > 0 ? n - 1 : 0), lb(n > 0 ? n - 1 : 0) {
    // Same reference geometry as ParticleChain: x_{i+1} = x_i + R_i + R_{i+1} - delta0, and the
    // lever arms to the contact plane l_a = (d^2 + Ra^2 - Rb^2) / (2 d), l_b = d - l_a.
    double x0 = 0.0;
    for (long long b = 0; b + 1 < n; ++b) {
      const double x1 = x0 + kRadius + kRadius - kOverlap;
      const double d = x1 - x0;
      la[b] = (d * d + kRadius * kRadius - kRadius * kRadius) / (2.0 * d);
      lb[b] = d - la[b];
      x0 = x1;
    }
    const double m = kDensity * 4.0 / 3.0 * grainbridge::kPi * std::pow(kRadius, 3);
    const double mw = 0.4 * m * kRadius * kRadius;
    for (long long p = 0; p < n; ++p) {
      minv[3 * p] = minv[3 * p + 1] = 1.0 / m;
      minv[3 * p + 2] = 1.0 / mw;
    }
    for (long long p = 1; p < n; ++p)  // particle 0 is clamped
      for (int k = 0; k < 3; ++k) v[3 * p + k] = initialVelocity(p, k);
    accelerate();
  }

  /// f = dU/dq over all bonds, then a = -M^-1 f on the free dofs (particle 0 clamped).
  void accelerate() {
    std::fill(f.begin(), f.end(), 0.0);
    const double kn = kNormalStiffness, kt = kTangentStiffness, kb = kBendingStiffness;
    for (long long b = 0; b + 1 < n; ++b) {
      const double* qa = &q[3 * b];
      const double* qb = qa + 3;
      const double dn = qb[0] - qa[0];
      const double dtan = qb[1] - qa[1] - la[b] * qa[2] - lb[b] * qb[2];
      const double dw = qb[2] - qa[2];
      const double fn = kn * dn, ft = kt * dtan, mb = kb * dw;  // dU/d(dn, dt, dw)
      double* fa = &f[3 * b];
      double* fb = fa + 3;  // B^T [fn, ft, mb]
      fa[0] -= fn;
      fa[1] -= ft;
      fa[2] -= la[b] * ft + mb;
      fb[0] += fn;
      fb[1] += ft;
      fb[2] += mb - lb[b] * ft;
    }
    for (long long i = 3; i < 3 * n; ++i) a[i] = -minv[i] * f[i];
  }

  void step() {
    const long long nd = 3 * n;
    for (long long i = 3; i < nd; ++i) {
      v[i] += 0.5 * dt * a[i];
      q[i] += dt * v[i];
    }
    t += dt;
    accelerate();
    for (long long i = 3; i < nd; ++i) v[i] += 0.5 * dt * a[i];
  }
};

// ---------------------------------------------------------------------------------------------
// One size: both paths, their memory, and the consistency check

struct Fixture {
  long long n;
  std::unique_ptr<PlainLoopPath> plain;
  std::unique_ptr<ModelEvaluatorPath> me;
  std::unique_ptr<StepperPath> fused;
  double plainBytesPerParticle = 0.0, meBytesPerParticle = 0.0, mePeakBuildBytesPerParticle = -1.0;
  double fusedBytesPerParticle = 0.0;
};

struct Row {
  double meNs = -1.0, plainNs = -1.0, meBytes = -1.0, plainBytes = -1.0, mePeakBytes = -1.0;
  double fusedNs = -1.0, fusedBytes = -1.0;
};

double g_dt = 0.0;
std::unique_ptr<Fixture> g_fixture;
std::map<long long, Row> g_rows;

double relativeDifference(const PlainLoopPath& plain, const ParticleChainModel& model,
                          const std::vector<double>& ref, const ThyraVector& vec) {
  auto vt = Extract::getConstTpetraVector(Teuchos::rcpFromRef(vec));
  auto view = vt->getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto& split = model.dofSplit();
  double diff = 0.0, scale = 0.0;
  for (long long p = 0; p < plain.n; ++p)
    for (int k = 0; k < 3; ++k) {
      const LO lid = model.topology().ownedDof(p, k);
      const double m = split.isPrescribed(lid) ? 0.0 : view(split.splitLid(lid), 0);
      const double r = ref[3 * p + k];
      diff = std::max(diff, std::abs(m - r));
      scale = std::max(scale, std::abs(r));
    }
  return scale > 0.0 ? diff / scale : diff;
}

Fixture& fixture(long long n) {
  if (g_fixture && g_fixture->n == n) return *g_fixture;
  g_fixture.reset();
  malloc_trim(0);

  auto fx = std::make_unique<Fixture>();
  fx->n = n;
  const long long before = residentBytes();
  fx->plain = std::make_unique<PlainLoopPath>(n, g_dt);
  const long long afterPlain = residentBytes();
  const bool peakReset = resetPeakResident();
  fx->me = std::make_unique<ModelEvaluatorPath>(n, g_dt);
  const long long peak = peakReset ? peakResidentBytes() : -1;
  malloc_trim(0);  // give back what the construction freed (e.g. the W graph's row sets)
  const long long afterMe = residentBytes();
  fx->fused = std::make_unique<StepperPath>(n, g_dt);
  malloc_trim(0);
  const long long afterFused = residentBytes();
  const double dn = static_cast<double>(n);
  fx->plainBytesPerParticle = static_cast<double>(afterPlain - before) / dn;
  fx->meBytesPerParticle = static_cast<double>(afterMe - afterPlain) / dn;
  if (peak > 0) fx->mePeakBuildBytesPerParticle = static_cast<double>(peak - afterPlain) / dn;
  fx->fusedBytesPerParticle = static_cast<double>(afterFused - afterMe) / dn;

  for (int s = 0; s < kCheckSteps; ++s) {
    fx->plain->step();
    fx->me->step();
    fx->fused->step();
  }
  double worst = 0.0;
  const auto compare = [&](const char* path, const ParticleChainModel& model, const ThyraVector& x,
                           const ThyraVector& v, const ThyraVector& a) {
    const double dq = relativeDifference(*fx->plain, model, fx->plain->q, x);
    const double dv = relativeDifference(*fx->plain, model, fx->plain->v, v);
    const double da = relativeDifference(*fx->plain, model, fx->plain->a, a);
    std::fprintf(stderr,
                 "check N=%lld: after %d steps, max-norm relative difference %s vs plain: "
                 "x %.2e, v %.2e, a %.2e (tolerance %.0e)\n",
                 n, kCheckSteps, path, dq, dv, da, kCheckTolerance);
    worst = std::max({worst, dq, dv, da});
    if (!(dq == dq && dv == dv && da == da)) worst = 1.0;  // NaN
  };
  compare("ME (Thyra ops)", *fx->me->model, *fx->me->stepper->x, *fx->me->stepper->v, *fx->me->stepper->a);
  compare("ME (stepper)", *fx->fused->model, *fx->fused->state.x, *fx->fused->state.v, *fx->fused->state.a);
  if (!(worst <= kCheckTolerance)) {
    std::fprintf(stderr,
                 "bench_dem_explicit_step: the ModelEvaluator and plain-loop paths disagree for "
                 "N = %lld; the comparison would not be honest. Aborting.\n",
                 n);
    std::abort();
  }
  Row& row = g_rows[n];
  row.meBytes = fx->meBytesPerParticle;
  row.plainBytes = fx->plainBytesPerParticle;
  row.mePeakBytes = fx->mePeakBuildBytesPerParticle;
  row.fusedBytes = fx->fusedBytesPerParticle;
  g_fixture = std::move(fx);
  return *g_fixture;
}

template <class Path>
double timedLoop(benchmark::State& state, Path& path) {
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    path.step();
    benchmark::ClobberMemory();
  }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() /
         static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

void setCommonCounters(benchmark::State& state, long long n, double bytes) {
  state.counters["particles"] = benchmark::Counter(static_cast<double>(n));
  state.counters["bytes_per_particle"] = benchmark::Counter(bytes);
  state.counters["particle_steps/s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PlainLoopStep(benchmark::State& state) {
  const long long n = state.range(0);
  Fixture& fx = fixture(n);
  const double ns = timedLoop(state, *fx.plain);
  g_rows[n].plainNs = ns;
  setCommonCounters(state, n, fx.plainBytesPerParticle);
}

/// Times one model-evaluator path (member \p path of the fixture) into row member \p ns, with
/// its bytes per particle (fixture member \p bytes) and its speed relative to the plain loop
/// (counter \p ratioName).
template <class Path>
void timeModelPath(benchmark::State& state, std::unique_ptr<Path> Fixture::*path, double Row::*ns,
                   double Fixture::*bytes, const char* ratioName) {
  const long long n = state.range(0);
  Fixture& fx = fixture(n);
  Row& row = g_rows[n];
  row.*ns = timedLoop(state, *(fx.*path));
  setCommonCounters(state, n, fx.*bytes);
  if (row.plainNs > 0) state.counters[ratioName] = row.plainNs / row.*ns;
}

void BM_ModelEvaluatorStep(benchmark::State& state) {
  timeModelPath(state, &Fixture::me, &Row::meNs, &Fixture::meBytesPerParticle, "plain_over_ME");
  const Fixture& fx = fixture(state.range(0));
  if (fx.mePeakBuildBytesPerParticle > 0)
    state.counters["peak_build_bytes_per_particle"] = fx.mePeakBuildBytesPerParticle;
}

void BM_StepperStep(benchmark::State& state) {
  timeModelPath(state, &Fixture::fused, &Row::fusedNs, &Fixture::fusedBytesPerParticle, "plain_over_stepper");
}

/// Half the critical step of central differences (grainbridge::solvers::criticalTimeStep) of a
/// 101-particle chain; omega_max of a uniform chain grows with N towards its infinite-chain limit,
/// which the factor 1/2 covers with a wide margin.
double stableTimeStep() {
  Teuchos::ParameterList de = chainParameters(101);
  ParticleChainModel model(de, Tpetra::getDefaultComm());
  const grainbridge::solvers::MassMatrixInverse massInverse(model, model.getNominalValues(),
                                                            Teuchos::null);
  return 0.5 * grainbridge::solvers::criticalTimeStep(model, model.getNominalValues(),
                                                       *massInverse.diagonal());
}

std::string ratio(double num, double den) {
  return num > 0 && den > 0 ? std::to_string(num / den).substr(0, 5) : std::string("-");
}

void printTable() {
  std::printf("\nDE chain, one explicit central-difference step (ns/step from the final timed run)\n");
  std::printf("| N | stepper ns/step | Thyra-ops ns/step | plain ns/step | ratio plain/stepper | "
              "ratio plain/Thyra-ops | stepper bytes/particle | Thyra-ops bytes/particle | "
              "plain bytes/particle | Thyra-ops peak build bytes/particle |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [n, r] : g_rows)
    std::printf("| %lld | %.0f | %.0f | %.0f | %s | %s | %.0f | %.0f | %.0f | %.0f |\n", n, r.fusedNs, r.meNs,
                r.plainNs, ratio(r.plainNs, r.fusedNs).c_str(), ratio(r.plainNs, r.meNs).c_str(), r.fusedBytes,
                r.meBytes, r.plainBytes, r.mePeakBytes);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  return runSerialBenchmarks(
      argc, argv, "bench_dem_explicit_step", "the plain loop is serial",
      [] {
        g_dt = stableTimeStep();
        std::fprintf(stderr, "time step dt = %.6e s (half the critical step)\n", g_dt);
        // Plain loop before the model evaluator for each N, so the ME run can report the ratio.
        for (long long n : {1000LL, 10000LL, 100000LL, 1000000LL}) {
          benchmark::RegisterBenchmark("BM_PlainLoopStep", BM_PlainLoopStep)->Arg(n)->Unit(benchmark::kMicrosecond);
          benchmark::RegisterBenchmark("BM_ModelEvaluatorStep", BM_ModelEvaluatorStep)
              ->Arg(n)
              ->Unit(benchmark::kMicrosecond);
          benchmark::RegisterBenchmark("BM_StepperStep", BM_StepperStep)->Arg(n)->Unit(benchmark::kMicrosecond);
        }
      },
      printTable, [] { g_fixture.reset(); });
}
