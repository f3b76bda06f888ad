// RK4: fourth-order convergence and no allocation in the step.

#include "auv/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"

namespace auv {
namespace {

State Start() {
  State x;
  x << 0, 0, 5, 0.1, 0.2, 1.0, -0.1, 0.05, 0.05, 0.1;
  return x;
}

State Integrate(const Plant& plant, double h, double t_end) {
  State x = Start();
  Rk4Integrator rk4;
  const Input tau(350.0, 60.0, 15.0);
  const long n = std::lround(t_end / h);
  for (long k = 0; k < n; ++k) rk4.Step(plant, static_cast<double>(k) * h, h, tau, &x);
  return x;
}

Plant CurrentPlant() {
  CurrentParams c;
  c.kind = CurrentParams::Kind::kCosine;
  c.speed = 0.5;
  c.omega = 0.05;
  return Plant(VehicleModel(VehicleParams{}), Current(c));
}

TEST(Rk4IntegratorTest, GlobalErrorShrinksSixteenfoldWhenStepHalves) {
  const Plant plant = CurrentPlant();
  const double t_end = 3.0;
  const State ref = Integrate(plant, 0.0001, t_end);
  const double e1 = (Integrate(plant, 0.2, t_end) - ref).norm();
  const double e2 = (Integrate(plant, 0.1, t_end) - ref).norm();
  const double e3 = (Integrate(plant, 0.05, t_end) - ref).norm();
  EXPECT_GT(e1 / e2, 13.0);
  EXPECT_LT(e1 / e2, 19.0);
  EXPECT_GT(e2 / e3, 13.0);
  EXPECT_LT(e2 / e3, 19.0);
}

TEST(Rk4IntegratorTest, SubstepsEqualSmallerSteps) {
  const Plant plant = CurrentPlant();
  State a = Start(), b = Start();
  Rk4Integrator r1, r2;
  const Input tau(300, 1, 2);
  r1.Advance(plant, 3.0, 0.01, 4, tau, &a);
  for (int i = 0; i < 4; ++i) r2.Step(plant, 3.0 + i * 0.0025, 0.0025, tau, &b);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Rk4IntegratorTest, StepDoesNotAllocate) {
  const Plant plant = CurrentPlant();
  State x = Start();
  Rk4Integrator rk4;
  const Input tau(300, 1, 2);
  rk4.Step(plant, 0.0, 0.01, tau, &x);  // warm-up
  const long before = test::AllocationCount();
  for (int k = 1; k < 1000; ++k) rk4.Step(plant, k * 0.01, 0.01, tau, &x);
  State xdot;
  plant.CalcDerivatives(10.0, x, tau, &xdot);
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(x.allFinite());
}

TEST(Rk4IntegratorTest, AllocationCounterSeesAllocations) {
  // guards the test above: the counter must notice a real allocation
  const long before = test::AllocationCount();
  double* volatile p = new double[16];
  p[0] = 1.0;
  delete[] p;
  EXPECT_EQ(test::AllocationCount() - before, 1);
}

}  // namespace
}  // namespace auv
