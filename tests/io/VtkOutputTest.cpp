// VTK output (Output -> VTK): the files VtkPointSetWriter and the observers write, read back with
// VTK's own vtkXMLUnstructuredGridReader and the .pvd as generic XML (VtkReadBack.hpp):
//  - a known particle state and a known node state: point and cell counts, cell types and
//    connectivity, field names, every value to the last bit, the series' steps and times;
//  - role codes; a stopped run's series says so; no .pvd before finish(); an earlier run's
//    files under the same names are removed by the first write;
//  - a ChainOutputObserver run (1 and 2 ranks: the states are gathered to rank 0): the series
//    holds the steps of the table at the Output Interval and agrees with particles.csv.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>

#include "../dem/ChainFixtures.hpp"
#include "ModelTesting.hpp"
#include "VtkReadBack.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/io/ChainOutputObserver.hpp"
#include "grainbridge/io/VtkPointSetWriter.hpp"

using namespace grainbridge;
using io::PointSet;
using io::VtkPointSetWriter;
namespace fs = std::filesystem;

namespace {

/// A fresh directory per test, the same on every rank (rank 0's process id), removed afterwards.
class VtkOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    comm_ = Tpetra::getDefaultComm();
    int pid = static_cast<int>(::getpid());
    Teuchos::broadcast(*comm_, 0, &pid);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::temp_directory_path() /
            ("grainbridge_vtk_" + std::to_string(pid) + "_np" + std::to_string(comm_->getSize()) + "_" +
             info->name())).string();
    if (comm_->getRank() == 0) {
      fs::remove_all(dir_);
      fs::create_directories(dir_);
    }
    comm_->barrier();
  }
  void TearDown() override {
    comm_->barrier();
    if (comm_->getRank() == 0 && !HasFailure()) fs::remove_all(dir_);  // kept when a check failed
  }
  bool root() const { return comm_->getRank() == 0; }

  RCP<const Comm> comm_;
  std::string dir_;
};

/// Three particles whose numbers need all 17 digits.
PointSet threeParticles() {
  PointSet s;
  s.name = "particles";
  s.x0 = {0.0, 0.1 + 0.2, 1.0 / 3.0};
  s.radii = {5.0e-4, 2.5e-4, 1.0 / 3000.0};
  s.roles = {"prescribed", "free", "ghost"};
  s.cells = PointSet::Cells::Vertices;
  return s;
}

/// 3 values a point: x, y, rotation.
std::vector<double> stateOf(double scale) {
  std::vector<double> v;
  for (int i = 0; i < 9; ++i) v.push_back(scale * std::sin(1.0 + i) / 7.0);
  return v;
}

std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_F(VtkOutputTest, KnownParticleStateReadsBackThroughVtk) {
  if (!root()) return;  // the writers run on rank 0 only (ModuleOutput gathers there)
  const PointSet set = threeParticles();
  VtkPointSetWriter writer(dir_, set);
  const std::vector<double> times = {0.0, 0.7 / 3.0};
  const std::vector<long long> steps = {0, 5};
  for (size_t s = 0; s < steps.size(); ++s) writer.write(steps[s], times[s], stateOf(1e-9 * (s + 1)), stateOf(-1e-4 * (s + 1)), {});
  writer.finish("");

  const auto series = test::readCollection(dir_ + "/particles.pvd");
  ASSERT_EQ(series.size(), 2u);
  for (size_t s = 0; s < steps.size(); ++s) {
    EXPECT_EQ(series[s].time, times[s]);
    EXPECT_EQ(series[s].file, VtkPointSetWriter::stepFile("particles", steps[s]));
    auto grid = test::readGrid(dir_ + "/" + series[s].file);
    ASSERT_EQ(grid->GetNumberOfPoints(), 3);
    ASSERT_EQ(grid->GetNumberOfCells(), 3);
    for (vtkIdType c = 0; c < 3; ++c) EXPECT_EQ(grid->GetCellType(c), VTK_VERTEX);
    EXPECT_EQ(test::pointArrayComponents(*grid, "displacement"), 3);
    EXPECT_EQ(test::pointArrayComponents(*grid, "rotation"), 1);
    EXPECT_EQ(test::pointArrayComponents(*grid, "force"), 3);
    EXPECT_EQ(test::pointArrayComponents(*grid, "moment"), 1);
    EXPECT_EQ(test::pointArrayComponents(*grid, "role"), 1);
    EXPECT_EQ(test::pointArrayComponents(*grid, "radius"), 1);
    const auto q = stateOf(1e-9 * (s + 1)), f = stateOf(-1e-4 * (s + 1));
    const auto u = test::pointArray(*grid, "displacement"), w = test::pointArray(*grid, "rotation"),
               F = test::pointArray(*grid, "force"), M = test::pointArray(*grid, "moment"),
               role = test::pointArray(*grid, "role"), radius = test::pointArray(*grid, "radius");
    for (size_t p = 0; p < 3; ++p) {
      double x[3];
      grid->GetPoint(static_cast<vtkIdType>(p), x);
      EXPECT_EQ(x[0], set.x0[p]);
      EXPECT_EQ(x[1], 0.0);
      EXPECT_EQ(x[2], 0.0);
      EXPECT_EQ(u[3 * p], q[3 * p]);
      EXPECT_EQ(u[3 * p + 1], q[3 * p + 1]);
      EXPECT_EQ(u[3 * p + 2], 0.0);
      EXPECT_EQ(w[p], q[3 * p + 2]);
      EXPECT_EQ(F[3 * p], f[3 * p]);
      EXPECT_EQ(F[3 * p + 1], f[3 * p + 1]);
      EXPECT_EQ(F[3 * p + 2], 0.0);
      EXPECT_EQ(M[p], f[3 * p + 2]);
      EXPECT_EQ(radius[p], set.radii[p]);
      EXPECT_EQ(role[p], VtkPointSetWriter::roleCode(set.roles[p]));
    }
    EXPECT_EQ(test::fieldValue(*grid, "TimeValue"), times[s]);
    EXPECT_EQ(test::fieldValue(*grid, "step"), static_cast<double>(steps[s]));
  }
}

TEST_F(VtkOutputTest, NodesAreJoinedByLineCells) {
  if (!root()) return;  // the writers run on rank 0 only (ModuleOutput gathers there)
  PointSet set;
  set.name = "nodes";
  set.x0 = {4e-3, 6e-3, 8e-3, 1e-2};
  set.roles = {"prescribed", "prescribed", "free", "free"};
  set.cells = PointSet::Cells::Lines;
  VtkPointSetWriter writer(dir_, set);
  std::vector<double> q(12), f(12);
  for (size_t i = 0; i < 12; ++i) {
    q[i] = -2.3128394753864599e-09 * (i + 1);
    f[i] = 5.0003613463417071e-05 / (i + 1);
  }
  writer.write(3, 1.0, q, f, {});
  writer.finish("");
  auto grid = test::readGrid(dir_ + "/vtk/nodes_000003.vtu");
  ASSERT_EQ(grid->GetNumberOfPoints(), 4);
  ASSERT_EQ(grid->GetNumberOfCells(), 3);
  for (vtkIdType c = 0; c < 3; ++c) {
    EXPECT_EQ(grid->GetCellType(c), VTK_LINE);
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, count, ids);
    ASSERT_EQ(count, 2);
    EXPECT_EQ(ids[0], c);
    EXPECT_EQ(ids[1], c + 1);
  }
  EXPECT_TRUE(test::pointArray(*grid, "radius").empty());
  EXPECT_EQ(test::pointArray(*grid, "rotation")[3], q[11]);
  EXPECT_EQ(test::pointArray(*grid, "moment")[1], f[5]);
  EXPECT_EQ(test::pointArray(*grid, "role")[2], 0.0);
  EXPECT_EQ(test::readCollection(dir_ + "/nodes.pvd").size(), 1u);
}

/// Particles whose bonds can fail: the bonds are VTK lines after the particles' vertices, and
/// cell data bond_failure holds -1 on the vertices and each bond's code as written.
TEST_F(VtkOutputTest, BondsThatCanFailAreLineCellsWithTheirFailureCode) {
  if (!root()) return;
  PointSet set = threeParticles();
  set.cellWord = "bond";
  set.failureModes = {"tension", "bending"};
  VtkPointSetWriter writer(dir_, set);
  EXPECT_THROW(writer.write(0, 0.0, stateOf(0.0), stateOf(0.0), {}), std::logic_error);  // one code per bond
  const std::vector<int> codes = {0, 2};
  writer.write(4, 0.25, stateOf(1e-9), stateOf(1e-4), codes);
  writer.finish("");
  auto grid = test::readGrid(dir_ + "/vtk/particles_000004.vtu");
  ASSERT_EQ(grid->GetNumberOfPoints(), 3);
  ASSERT_EQ(grid->GetNumberOfCells(), 5);
  for (vtkIdType c = 0; c < 5; ++c) {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, count, ids);
    if (c < 3) {
      EXPECT_EQ(grid->GetCellType(c), VTK_VERTEX);
      ASSERT_EQ(count, 1);
      EXPECT_EQ(ids[0], c);
    } else {
      EXPECT_EQ(grid->GetCellType(c), VTK_LINE);
      ASSERT_EQ(count, 2);
      EXPECT_EQ(ids[0], c - 3);
      EXPECT_EQ(ids[1], c - 2);
    }
  }
  vtkDataArray* failure = grid->GetCellData()->GetArray("bond_failure");
  ASSERT_NE(failure, nullptr);
  ASSERT_EQ(failure->GetNumberOfTuples(), 5);
  const double expected[] = {-1, -1, -1, 0, 2};
  for (vtkIdType c = 0; c < 5; ++c) EXPECT_EQ(failure->GetComponent(c, 0), expected[c]) << "cell " << c;
  const std::string text = contents(dir_ + "/vtk/particles_000004.vtu");
  EXPECT_NE(text.find("bond_failure: -1 particle, 0 intact, 1 tension, 2 bending"), std::string::npos);
}

/// A breakable chain observed by a ChainOutputObserver with VTK on 1 or 2 ranks (the bonds'
/// codes are gathered to rank 0): bond 5 is unbonded from the start, bond 2 breaks in tension
/// when particle 3 is pulled away from particle 2; each step's bond_failure agrees with
/// bond_failures.csv (compareSeriesWithTable), and the last step shows both.
TEST_F(VtkOutputTest, ChainObserverShowsBrokenBondsAsTheFailureTableLists) {
  Teuchos::ParameterList de = test::chainList(7, "Hertz-Mindlin");
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Breakable", true);
  bond.set("Tensile Strength", 1.0e6);
  bond.set("Shear Strength", 1.0e7);
  bond.set("Unbonded Pairs", Teuchos::Array<int>(1, 5));
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = Teuchos::rcp(new dem::ParticleChainModel(de, comm_));
  io::ChainOutputObserver observer(model, dir_, 1, true);
  auto x = Thyra::createMember(model->get_x_space());
  const long long n = x->space()->dim();
  for (int s = 0; s < 3; ++s) {
    std::vector<double> values(static_cast<size_t>(n), 0.0);
    // x of particle 3 (particle 0 is held): half and 0.7 of delta0 = 5e-7 m, a bond tension of
    // ~0.07 N against the strength's 4e-4 N, short of separation
    if (s > 0) values[3 * 3 - 3] = 1.0e-7 + 1.5e-7 * s;
    test::scatterAll(values, *x);
    observer.observeSolution(*x, 0.1 * s);
  }
  observer.finish();
  if (!root()) return;
  for (const auto& d : test::compareSeriesWithTable(dir_, "particles")) ADD_FAILURE() << d;
  auto first = test::readGrid(dir_ + "/vtk/particles_000000.vtu"), last = test::readGrid(dir_ + "/vtk/particles_000002.vtu");
  vtkDataArray* before = first->GetCellData()->GetArray("bond_failure");
  vtkDataArray* after = last->GetCellData()->GetArray("bond_failure");
  ASSERT_NE(before, nullptr);
  ASSERT_NE(after, nullptr);
  ASSERT_EQ(after->GetNumberOfTuples(), 7 + 6);
  for (long long b = 0; b < 6; ++b) {
    EXPECT_EQ(before->GetComponent(7 + b, 0), b == 5 ? 4.0 : 0.0) << "bond " << b;
    EXPECT_EQ(after->GetComponent(7 + b, 0), b == 5 ? 4.0 : b == 2 ? 1.0 : 0.0) << "bond " << b;
  }
}

TEST_F(VtkOutputTest, RoleCodes) {
  EXPECT_EQ(VtkPointSetWriter::roleCode("free"), 0);
  EXPECT_EQ(VtkPointSetWriter::roleCode("prescribed"), 1);
  EXPECT_EQ(VtkPointSetWriter::roleCode("ghost"), 2);
  EXPECT_THROW(VtkPointSetWriter::roleCode("driven"), std::invalid_argument);
}

TEST_F(VtkOutputTest, SeriesOnlyAtFinishAndAStoppedRunSaysSo) {
  if (!root()) return;  // the writers run on rank 0 only (ModuleOutput gathers there)
  // An earlier run left its files: the first write removes those of this set, not the others.
  fs::create_directories(dir_ + "/vtk");
  for (const char* stale : {"/particles.pvd", "/vtk/particles_000099.vtu", "/vtk/nodes_000001.vtu"})
    std::ofstream(dir_ + stale) << "stale\n";
  VtkPointSetWriter writer(dir_, threeParticles());
  writer.write(0, 0.0, stateOf(0.0), stateOf(0.0), {});
  EXPECT_FALSE(fs::exists(dir_ + "/particles.pvd")) << "a series before the run is over";
  EXPECT_FALSE(fs::exists(dir_ + "/vtk/particles_000099.vtu"));
  EXPECT_TRUE(fs::exists(dir_ + "/vtk/nodes_000001.vtu"));
  writer.write(1, 0.5, stateOf(1e-9), stateOf(1e-4), {});
  writer.finish("bond 0 between particles 0 and 1 has separated -- not modelled-");
  const std::string pvd = contents(dir_ + "/particles.pvd");
  EXPECT_NE(pvd.find("<!-- run stopped: bond 0 between particles 0 and 1 has separated"), std::string::npos) << pvd;
  const auto series = test::readCollection(dir_ + "/particles.pvd");  // still well-formed
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[1].time, 0.5);
  EXPECT_FALSE(fs::exists(dir_ + "/particles.pvd.part"));
  EXPECT_EQ(io::VtkCollection::commentText("a--b-"), "a- -b- ");
}

/// A ChainOutputObserver with VTK on 1 or 2 ranks: 4 observed steps at Output Interval 2 give
/// steps 0, 2 and (at finish) 3, in the table and in the series alike.
TEST_F(VtkOutputTest, ChainObserverSeriesMatchesItsTable) {
  Teuchos::ParameterList de = test::chainList(7, "Linear");
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = Teuchos::rcp(new dem::ParticleChainModel(de, comm_));
  io::ChainOutputObserver observer(model, dir_, 2, true);  // particles.csv, particles.pvd (the module's names)
  auto x = Thyra::createMember(model->get_x_space());
  const long long n = x->space()->dim();
  for (int s = 0; s < 4; ++s) {
    std::vector<double> values(static_cast<size_t>(n));
    for (long long i = 0; i < n; ++i) values[static_cast<size_t>(i)] = 1e-7 * s * std::sin(0.3 + i) / 3.0;
    test::scatterAll(values, *x);
    observer.observeSolution(*x, 0.1 * s);
  }
  observer.finish();
  if (!root()) return;
  EXPECT_TRUE(test::compareSeriesWithTable(dir_, "particles").empty());
  for (const auto& d : test::compareSeriesWithTable(dir_, "particles")) ADD_FAILURE() << d;
  const auto series = test::readCollection(dir_ + "/particles.pvd");
  ASSERT_EQ(series.size(), 3u);
  EXPECT_EQ(series[1].file, "vtk/particles_000002.vtu");
  EXPECT_EQ(series[2].file, "vtk/particles_000003.vtu");
  EXPECT_EQ(series[2].time, 0.1 * 3);
  auto grid = test::readGrid(dir_ + "/" + series[2].file);
  const auto radius = test::pointArray(*grid, "radius"), role = test::pointArray(*grid, "role");
  ASSERT_EQ(radius.size(), 7u);
  for (long long p = 0; p < 7; ++p) EXPECT_EQ(radius[static_cast<size_t>(p)], model->chain().radius(p));
  EXPECT_EQ(role[0], 1.0);  // clamped: prescribed
  EXPECT_EQ(role[6], 0.0);
  EXPECT_NE(test::pointArray(*grid, "displacement")[3 * 6], 0.0);
}

TEST_F(VtkOutputTest, NoVtkFilesUnlessAsked) {
  Teuchos::ParameterList de = test::chainList(3, "Linear");
  auto model = Teuchos::rcp(new dem::ParticleChainModel(de, comm_));
  io::ChainOutputObserver observer(model, dir_, 1);
  auto x = Thyra::createMember(model->get_x_space());
  Thyra::assign(x.ptr(), 0.0);
  observer.observeSolution(*x, 0.0);
  observer.finish();
  comm_->barrier();
  EXPECT_TRUE(fs::exists(dir_ + "/particles.csv"));
  EXPECT_FALSE(fs::exists(dir_ + "/vtk"));
  EXPECT_FALSE(fs::exists(dir_ + "/particles.pvd"));
}

}  // namespace
