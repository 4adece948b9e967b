// A stop's checkpoint and the energy balance (the bug fixed in main 341d877): a run stopped at a
// step its Output Interval does not evaluate evaluates that state for its last outputs
// (prepareStop), and that extra sample must not enter the balance the checkpoint saves. Its
// T + U can be a new maximum, and max_relative_energy_error = max |E - E_0| / max (T + U) of the
// continued run then differed from the uninterrupted run's (seen once, in
// driver_restart_sigterm_dem_striker_hits_chain_np2, stopped at step 1027: 5.975823e-05 against
// 5.975868e-05). Here the states are made so that it does: the stop's state has the largest
// velocity of all. The same states are observed without a stop, and with a stop at step 5
// (Output Interval 4: steps 0, 4, 8 and the last are evaluated) followed by a second observer
// resumed from the checkpoint; the continued run must end with the uninterrupted run's maximum
// error, bit for bit, and write the same energy.csv. On 1 and 2 ranks. Mutation: the checkpoint
// saving the balance with the stop's sample (as before 341d877) gives 0.889 against 0.0229, and
// the test fails.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "../dem/ChainFixtures.hpp"
#include "ModelTesting.hpp"
#include "TemporaryDirectoryTest.hpp"
#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/io/ChainOutputObserver.hpp"

using namespace grainbridge;
namespace fs = std::filesystem;

namespace {

constexpr int kStates = 11, kStop = 5, kInterval = 4;

/// State s: x = 1e-11 s sin(1 + i), v = c_s cos(2 + i), a = 0 (i the free dof), c_s = 1e-3 but
/// 3e-3 at the stop. Not a trajectory: T (~1e-12 J) dominates U (~1e-14 J), so the evaluated
/// states' T + U - E_0 is U, a small error, while the stop's is 8 T: if its sample entered the
/// saved balance, both the maximum error and max (T + U) would be the stop's.
struct States {
  std::vector<RCP<Thyra::VectorBase<double>>> x, v;
  RCP<Thyra::VectorBase<double>> a;
};

States makeStates(const Thyra::ModelEvaluator<double>& model) {
  States s;
  const long long n = model.get_x_space()->dim();
  for (int k = 0; k < kStates; ++k) {
    std::vector<double> x(static_cast<size_t>(n)), v(static_cast<size_t>(n));
    for (long long i = 0; i < n; ++i) {
      x[static_cast<size_t>(i)] = 1e-11 * k * std::sin(1.0 + i);
      v[static_cast<size_t>(i)] = (k == kStop ? 3e-3 : 1e-3) * std::cos(2.0 + i);
    }
    s.x.push_back(Thyra::createMember(model.get_x_space()));
    s.v.push_back(Thyra::createMember(model.get_x_space()));
    test::scatterAll(x, *s.x.back());
    test::scatterAll(v, *s.v.back());
  }
  s.a = Thyra::createMember(model.get_x_space());
  Thyra::assign(s.a.ptr(), 0.0);
  return s;
}

double timeOf(int k) { return 1e-7 * k; }

/// A fresh directory, the same name on every rank (rank 0's process id).
fs::path freshDirectory(const Teuchos::Comm<int>& comm, const std::string& what) {
  int pid = static_cast<int>(::getpid());
  Teuchos::broadcast(comm, 0, &pid);
  const fs::path dir = fs::temp_directory_path() / ("grainbridge_stop_checkpoint_" + std::to_string(pid) + "_np" +
                                                    std::to_string(comm.getSize()) + "_" + what);
  if (comm.getRank() == 0) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  comm.barrier();
  return dir;
}

}  // namespace

TEST(StopCheckpoint, TheStopsExtraSampleDoesNotEnterTheSavedBalance) {
  auto comm = Tpetra::getDefaultComm();
  Teuchos::ParameterList de = test::chainList(6, "Linear");
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = Teuchos::rcp(new dem::ParticleChainModel(de, comm));
  const States s = makeStates(*model);

  const fs::path whole = freshDirectory(*comm, "whole"), stopped = freshDirectory(*comm, "stopped");
  io::ChainOutputObserver uninterrupted(model, whole.string(), kInterval);
  for (int k = 0; k < kStates; ++k) uninterrupted.observeSolution(*s.x[k], *s.v[k], *s.a, timeOf(k));
  uninterrupted.finish();

  Checkpoint checkpoint;
  {
    io::ChainOutputObserver first(model, stopped.string(), kInterval);
    for (int k = 0; k <= kStop; ++k) first.observeSolution(*s.x[k], *s.v[k], *s.a, timeOf(k));
    first.prepareStop(*s.x[kStop], *s.v[kStop], *s.a, timeOf(kStop));
    first.saveCheckpoint(checkpoint);
    first.finish("stopped for the test");
    // The stop's state entered the first run's own balance (its summary is that run's)...
    EXPECT_NE(first.maxRelativeEnergyError(), uninterrupted.maxRelativeEnergyError());
  }
  io::ChainOutputObserver continued(model, stopped.string(), kInterval);
  continued.resume(checkpoint, *s.x[kStop], *s.v[kStop], *s.a, timeOf(kStop));
  for (int k = kStop + 1; k < kStates; ++k) continued.observeSolution(*s.x[k], *s.v[k], *s.a, timeOf(k));
  continued.finish();
  // ... but not the checkpoint's: the continued run ends where the uninterrupted one does.
  EXPECT_GT(uninterrupted.maxRelativeEnergyError(), 0.0);
  EXPECT_EQ(continued.maxRelativeEnergyError(), uninterrupted.maxRelativeEnergyError());
  comm->barrier();
  if (comm->getRank() == 0) {
    EXPECT_EQ(test::readFile(stopped / "energy.csv"), test::readFile(whole / "energy.csv"));
    EXPECT_EQ(test::readFile(stopped / "particles.csv"), test::readFile(whole / "particles.csv"));
    if (!HasFailure()) {
      fs::remove_all(whole);
      fs::remove_all(stopped);
    }
  }
}
