// Core infrastructure: time functions against their closed forms and finite differences, the
// chain partition, the free/prescribed dof split, boundary-condition parsing and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/DofSplit.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/TimeFunction.hpp"

using namespace grainbridge;

namespace {
std::shared_ptr<const TimeFunction> make(const std::string& type, double value,
                                         const std::string& key = "", double v2 = 0) {
  Teuchos::ParameterList pl("Function");
  pl.set("Type", type);
  pl.set("Value", value);
  if (!key.empty()) pl.set(key, v2);
  return TimeFunction::create(pl);
}
}  // namespace

TEST(TimeFunction, ClosedFormsAndDerivatives) {
  auto ramp = make("Ramp", 2.0, "Ramp Time", 4.0);
  EXPECT_DOUBLE_EQ(ramp->value(1.0), 0.5);
  EXPECT_DOUBLE_EQ(ramp->value(9.0), 2.0);
  EXPECT_DOUBLE_EQ(ramp->rate(1.0), 0.5);
  auto sine = make("Sine", 3.0, "Frequency", 2.0);
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(sine->value(0.1), 3.0 * std::sin(4 * pi * 0.1), 1e-15);
  // Derivatives against central differences (h = 1e-5: error ~ h^2 g''' ~ 1e-8 relative).
  for (const auto& f : {make("Smooth Ramp", 1.5, "Ramp Time", 2.0), sine,
                        make("Half Sine Pulse", 2.0, "Duration", 3.0)}) {
    for (double t : {0.3, 0.9, 1.7}) {
      const double h = 1e-5;
      EXPECT_NEAR(f->rate(t), (f->value(t + h) - f->value(t - h)) / (2 * h), 1e-7 * 100);
      EXPECT_NEAR(f->acceleration(t), (f->rate(t + h) - f->rate(t - h)) / (2 * h), 1e-6 * 1000);
    }
  }
  auto smooth = make("Smooth Ramp", 1.5, "Ramp Time", 2.0);
  EXPECT_DOUBLE_EQ(smooth->value(2.0), 1.5);
  EXPECT_DOUBLE_EQ(smooth->rate(2.0), 0.0);
  EXPECT_DOUBLE_EQ(smooth->acceleration(0.0), 0.0);
}

TEST(TimeFunction, RejectsBadParameters) {
  EXPECT_THROW(make("Ramp", 1.0, "Ramp Time", 0.0), InputError);
  EXPECT_THROW(make("Sine", 1.0, "Frequency", -1.0), InputError);
  EXPECT_THROW(make("Cosine", 1.0), InputError);
  try {
    make("Ramp", 1.0, "Ramp Tim", 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Ramp Tim"), std::string::npos);
  }
}

// Table: piecewise-linear through (0, 0), (1, 2), (3, -2), held outside; values and slopes by
// hand at the knots, inside the segments and outside.
TEST(TimeFunction, TableInterpolatesLinearlyAndHoldsItsEnds) {
  Teuchos::ParameterList pl("Function");
  pl.set("Type", "Table");
  pl.set("Times", Teuchos::Array<double>(std::vector<double>{0.0, 1.0, 3.0}));
  pl.set("Values", Teuchos::Array<double>(std::vector<double>{0.0, 2.0, -2.0}));
  const auto g = TimeFunction::create(pl);
  const double cases[][3] = {{-1.0, 0.0, 0.0}, {0.0, 0.0, 2.0}, {0.25, 0.5, 2.0}, {1.0, 2.0, -2.0},
                             {2.0, 0.0, -2.0}, {2.5, -1.0, -2.0}, {3.0, -2.0, 0.0}, {7.0, -2.0, 0.0}};
  for (const auto& c : cases) {
    EXPECT_DOUBLE_EQ(g->value(c[0]), c[1]) << "t = " << c[0];
    EXPECT_DOUBLE_EQ(g->rate(c[0]), c[2]) << "t = " << c[0];
    EXPECT_EQ(g->acceleration(c[0]), 0.0);
  }
  Teuchos::ParameterList one("Function");
  one.set("Type", "Table");
  one.set("Times", Teuchos::Array<double>(1, 0.5));
  one.set("Values", Teuchos::Array<double>(1, 3.0));
  EXPECT_EQ(TimeFunction::create(one)->value(-1.0), 3.0);
  EXPECT_EQ(TimeFunction::create(one)->value(9.0), 3.0);
}

TEST(TimeFunction, TableRefusesInconsistentPointsNamingTheParameter) {
  const auto refused = [](const std::vector<double>& t, const std::vector<double>& v) {
    Teuchos::ParameterList pl("Function");
    pl.set("Type", "Table");
    pl.set("Times", Teuchos::Array<double>(t));
    pl.set("Values", Teuchos::Array<double>(v));
    try {
      TimeFunction::create(pl);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused({}, {}).find("\"Function->Times\" is empty"), std::string::npos);
  EXPECT_NE(refused({0.0, 1.0}, {1.0}).find("one value per time"), std::string::npos);
  EXPECT_NE(refused({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}).find("not strictly increasing: entry 2"), std::string::npos);
  EXPECT_NE(refused({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}).find("not strictly increasing"), std::string::npos);
}

TEST(ChainTopology, EveryPointAndCellIsOwnedOnce) {
  auto comm = Tpetra::getDefaultComm();
  for (long long n : {1LL, 2LL, 3LL, 10LL, 101LL}) {
    ChainTopology topo(n, comm);
    long long points = topo.numOwnedPoints(), cells = 0;
    for (long long c = topo.firstCell(); c < topo.firstCell() + topo.numLocalCells(); ++c)
      cells += topo.ownsCell(c) ? 1 : 0;
    long long allPoints = 0, allCells = 0;
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_SUM, points, Teuchos::outArg(allPoints));
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_SUM, cells, Teuchos::outArg(allCells));
    EXPECT_EQ(allPoints, n);
    EXPECT_EQ(allCells, n - 1);
    EXPECT_EQ(topo.ownedDofMap()->getGlobalNumElements(), static_cast<size_t>(3 * n));
  }
}

TEST(DofSplit, ScatterGatherRoundTripAndFreeIds) {
  auto comm = Tpetra::getDefaultComm();
  ChainTopology topo(6, comm);
  const auto n = topo.ownedDofMap()->getNodeNumElements();
  std::vector<bool> presc(n, false);
  for (size_t i = 0; i < n; ++i) {
    const auto gid = topo.ownedDofMap()->getGlobalElement(i);
    presc[i] = (gid % 4 == 0);  // dofs 0, 4, 8, 12, 16 prescribed
  }
  DofSplit split(topo.ownedDofMap(), topo.overlapDofMap(), topo.overlapImporter(), presc);
  EXPECT_EQ(split.numGlobalPrescribed(), 5u);
  EXPECT_EQ(split.numGlobalFree(), 13u);
  Vector all(topo.ownedDofMap()), free(split.freeMap()), pr(split.prescribedMap()), back(topo.ownedDofMap());
  {
    auto a = all.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < n; ++i) a(i, 0) = 10.0 + topo.ownedDofMap()->getGlobalElement(i);
  }
  split.gatherFree(all, free);
  split.gatherPrescribed(all, pr);
  split.scatter(free, pr, back);
  back.update(-1.0, all, 1.0);
  EXPECT_EQ(back.normInf(), 0.0);
  // Free global ids follow the all-dof order: dof g (not a multiple of 4) is free id g - g/4 - 1.
  for (size_t i = 0; i < topo.overlapDofMap()->getNodeNumElements(); ++i) {
    const long long g = topo.overlapDofMap()->getGlobalElement(i);
    EXPECT_EQ(split.freeGidOfOverlapDof(i), g % 4 == 0 ? -1 : g - g / 4 - 1);
  }
}

TEST(BoundaryConditionSet, ParsesNegativeIndicesAndRejectsConflicts) {
  Teuchos::ParameterList bc("Boundary Conditions");
  auto& c = bc.sublist("end");
  c.set("Type", "Displacement");
  c.set("Particles", Teuchos::Array<int>(Teuchos::tuple<int>(0, -1)));
  c.set("Components", Teuchos::Array<std::string>(Teuchos::tuple<std::string>("x", "rotation")));
  auto set = BoundaryConditionSet::create(bc, 5, "Particles");
  ASSERT_EQ(set.conditions().size(), 4u);
  EXPECT_EQ(set.conditions()[2].point, 4);
  EXPECT_EQ(set.conditions()[3].component, 2);

  auto& f = bc.sublist("load on a clamped dof");
  f.set("Type", "Force");
  f.set("Particles", Teuchos::Array<int>(1, 4));
  f.set("Components", Teuchos::Array<std::string>(1, "x"));
  f.sublist("Function").set("Value", 1.0);
  try {
    BoundaryConditionSet::create(bc, 5, "Particles");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("prescribes"), std::string::npos) << e.what();
  }
}
