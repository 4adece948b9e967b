// The partition of unity of the energy weighting (seed eqs. 28-29): sums to one, is one and
// zero outside the overlap, continuous, C^1 for the cubic ramp, slope consistent with the weight.
#include <gtest/gtest.h>

#include <cmath>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/EnergyPartition.hpp"

using namespace grainbridge;
using coupling::EnergyPartition;

TEST(EnergyPartition, IsAPartitionOfUnityWithTheRightEnds) {
  for (auto ramp : {EnergyPartition::Ramp::Constant, EnergyPartition::Ramp::Linear, EnergyPartition::Ramp::Cubic}) {
    EnergyPartition w(ramp, 4e-3, 10e-3, 0.3);
    for (double x = 0.0; x <= 14e-3; x += 0.25e-3) {
      EXPECT_DOUBLE_EQ(w.particleWeight(x) + w.continuumWeight(x), 1.0);
      EXPECT_GE(w.particleWeight(x), 0.0);
      EXPECT_LE(w.particleWeight(x), 1.0);
    }
    EXPECT_EQ(w.particleWeight(3e-3), 1.0);
    EXPECT_EQ(w.particleWeight(11e-3), 0.0);
  }
  EnergyPartition c(EnergyPartition::Ramp::Constant, 4e-3, 10e-3, 0.3);
  EXPECT_EQ(c.particleWeight(7e-3), 0.3);
  EnergyPartition l(EnergyPartition::Ramp::Linear, 4e-3, 10e-3);
  EXPECT_NEAR(l.particleWeight(5.5e-3), 0.75, 1e-15);
}

TEST(EnergyPartition, RampsAreContinuousAndTheCubicIsC1) {
  const double x0 = 4e-3, x1 = 10e-3, h = 1e-9;
  for (auto ramp : {EnergyPartition::Ramp::Linear, EnergyPartition::Ramp::Cubic}) {
    EnergyPartition w(ramp, x0, x1);
    for (double x : {x0, x1}) EXPECT_NEAR(w.particleWeight(x - h), w.particleWeight(x + h), 2e-6);
    // The slope is the derivative of the weight (central differences, h = 1e-9 m).
    for (double x : {5e-3, 7e-3, 9e-3})
      EXPECT_NEAR(w.particleWeightSlope(x), (w.particleWeight(x + h) - w.particleWeight(x - h)) / (2 * h),
                  1e-6 / (x1 - x0));
  }
  EnergyPartition cubic(EnergyPartition::Ramp::Cubic, x0, x1);
  EXPECT_NEAR(cubic.particleWeightSlope(x0 + h), 0.0, 1e-5 / (x1 - x0));  // no kink at the ends
  EXPECT_NEAR(cubic.particleWeightSlope(x1 - h), 0.0, 1e-5 / (x1 - x0));
  EnergyPartition linear(EnergyPartition::Ramp::Linear, x0, x1);
  EXPECT_NEAR(linear.particleWeightSlope(x0 + h), -1.0 / (x1 - x0), 1e-9 / (x1 - x0));  // the linear ramp kinks
}

TEST(EnergyPartition, RejectsBadInput) {
  Teuchos::ParameterList pl("Energy Partition");
  pl.set("Ramp", "Constant");
  pl.set("Value", 1.5);
  try {
    EnergyPartition::create(pl, 0.0, 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Value"), std::string::npos) << e.what();
  }
  Teuchos::ParameterList bad("Energy Partition");
  bad.set("Ramp", "Quadratic");
  EXPECT_THROW(EnergyPartition::create(bad, 0.0, 1.0), InputError);
  EXPECT_THROW(EnergyPartition(EnergyPartition::Ramp::Linear, 1.0, 1.0), InputError);
}

TEST(EnergyPartition, AReversedOverlapIsTheMirrorImage) {
  // x1 < x0 (Coupling -> Continuum Side = Left): w(-x) of the overlap [-x0, -x1] is w(x) of
  // [x0, x1], value for value (the reflection negates x - x0 and x1 - x0 exactly), and the slope
  // changes sign.
  for (auto ramp : {EnergyPartition::Ramp::Constant, EnergyPartition::Ramp::Linear, EnergyPartition::Ramp::Cubic}) {
    const EnergyPartition right(ramp, 4e-3, 10e-3, 0.3), left(ramp, -4e-3, -10e-3, 0.3);
    for (double x = 0.0; x <= 14e-3; x += 0.25e-3) {
      EXPECT_EQ(left.particleWeight(-x), right.particleWeight(x)) << x;
      EXPECT_EQ(left.particleWeightSlope(-x), -right.particleWeightSlope(x)) << x;
    }
    EXPECT_EQ(left.particleWeight(-3e-3), 1.0);  // the particle side is x > x0 = -4 mm
    EXPECT_EQ(left.particleWeight(-11e-3), 0.0);
  }
}
