// Kernels without history pay nothing for the cell history: the DE chain stores no history and
// commitState() / restoreState() change none of its results, and the assembler never calls the
// history variant of a stateless kernel (it runs the loops compiled without history). Also on
// 2 ranks (state_stateless_kernel_test_np2).
#include <gtest/gtest.h>

#include <memory>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "LinearSpringCell.hpp"
#include "ModelTesting.hpp"
#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"

using namespace grainbridge;
using test::State;

namespace {

/// Linear springs (k on every component); counts the calls of the history variant, which the
/// assembler must never make for a kernel with historySize() == 0.
class CountingElasticKernel final : public CellKernel {
 public:
  std::string pointWord() const override { return "node"; }
  std::string cellWord() const override { return "spring"; }
  double pointPosition(long long point) const override { return static_cast<double>(point); }
  void evaluateCell(long long /*cell*/, const double* q, double* energy, double* gradient,
                    double* hessian) const override {
    test::linearSpringCell(k, q, energy, gradient, hessian);
  }
  void evaluateCellWithHistory(long long cell, const double* q, const double*, double*, double* energy,
                               double* gradient, double* hessian) const override {
    ++historyCalls;
    evaluateCell(cell, q, energy, gradient, hessian);
  }
  void pointMass(long long, double* m) const override { m[0] = m[1] = m[2] = 1.0; }

  static constexpr double k = 3.0;
  mutable long long historyCalls = 0;
};

long long sumOverRanks(const Comm& comm, long long v) {
  long long s = 0;
  Teuchos::reduceAll<int, long long>(comm, Teuchos::REDUCE_SUM, v, Teuchos::outArg(s));
  return s;
}

}  // namespace

TEST(StatelessKernels, DeChainStoresNoHistoryAndIsUnchangedByCommitAndRestore) {
  const auto comm = Tpetra::getDefaultComm();
  for (const std::string law : {"Hertz-Mindlin", "Linear"}) {
    auto de = test::chainList(8, law);
    test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
    auto model = Teuchos::rcp(new dem::ParticleChainModel(de, comm));
    EXPECT_FALSE(model->hasHistory()) << law;
    EXPECT_EQ(model->cellState(), nullptr) << law;
    EXPECT_EQ(sumOverRanks(*comm, static_cast<long long>(model->historyBytes())), 0) << law;
    // The model is a HistoryDependentModel whose operations are empty.
    auto* history = dynamic_cast<HistoryDependentModel*>(model.get());
    ASSERT_NE(history, nullptr);
    State s;
    const int n = model->get_x_space()->dim();
    for (int i = 0; i < n; ++i) s.x.push_back(1e-8 * ((i * 7) % 5 - 2) * (i % 3 == 2 ? 1e3 : 1.0));
    const auto f = test::residual(*model, s);
    const auto W = test::denseW(*model, s, 1.0, 0.5);
    history->commitState();
    EXPECT_EQ(test::residual(*model, s), f) << law;
    history->restoreState();
    EXPECT_EQ(test::residual(*model, s), f) << law;
    EXPECT_EQ(test::denseW(*model, s, 1.0, 0.5), W) << law;
  }
}

TEST(StatelessKernels, AssemblerNeverCallsTheHistoryVariant) {
  const auto comm = Tpetra::getDefaultComm();
  auto kernel = std::make_shared<CountingElasticKernel>();
  auto model = Teuchos::rcp(new MechanicsModelEvaluator(rcp(new ChainTopology(6, comm)), kernel,
                                                        BoundaryConditionSet(), "elastic chain"));
  EXPECT_FALSE(model->hasHistory());
  EXPECT_EQ(model->historyBytes(), 0u);
  State s;
  for (int i = 0; i < 18; ++i) s.x.push_back(0.01 * i * i);
  // Residual only (the hot path), W, energy, observer fields: every path of the assembler.
  const auto f = test::residual(*model, s);
  test::denseW(*model, s, 1.0, 1.0);
  auto x = Thyra::createMember(model->get_x_space());
  test::scatterAll(s.x, *x);
  {
    auto in = model->createInArgs();
    in.set_x(x);
    auto g = Thyra::createMember(model->get_g_space(0));
    auto out = model->createOutArgs();
    out.set_g(0, g);
    model->evalModel(in, out);
  }
  model->evaluateFields(*x, nullptr, nullptr, 0.0);
  EXPECT_EQ(sumOverRanks(*comm, kernel->historyCalls), 0);
  // And the forces are those of the springs: f_x of point 0 = -k (x_3 - x_0) = -3 * 0.09.
  EXPECT_NEAR(f[0], -3.0 * 0.09, 1e-15);
}
