// One model: the templated equations of motion in double are the simulator's, bit for bit, and
// their Jet instantiation (what the fitter differentiates) carries the same values (to the last
// bits of the quotients: Ceres' Jet division multiplies by the reciprocal).

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "auv/fitter/fit.hpp"
#include "auv/vehicle_dynamics-inl.hpp"
#include "auv/vehicle_model.hpp"
#include "fit_test_util.hpp"

namespace auv::fitter {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// the equations of SPEC 1.3 as VehicleModel::CalcDerivatives wrote them before the template,
// operation for operation
State Transcribed(
    const VehicleParams& p, double munk_sign, const State& x, const Input& tau, const Eigen::Vector3d& c) {
  const double theta = x[kTheta], psi = x[kPsi];
  const double u = x[kU], v = x[kV], w = x[kW], q = x[kQ], r = x[kR];
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  State d;
  d[kX] = cp * ct * u - sp * v + cp * st * w + c[0];
  d[kY] = sp * ct * u + cp * v + sp * st * w + c[1];
  d[kZ] = -st * u + ct * w + c[2];
  d[kTheta] = q;
  d[kPsi] = r / ct;
  // W != B: the buoyancy's surge component (the extended form; the paper's model has W = B)
  const double surge_b = p.W != p.B ? (p.W - p.B) * st : 0.0;
  d[kU] = (p.m22 * v * r - p.m33 * w * q - p.Xu * u - p.Xuu * std::abs(u) * u - surge_b + tau[0]) / p.m11;
  d[kV] = (-p.m11 * u * r - p.Yv * v - p.Yvv * std::abs(v) * v) / p.m22;
  d[kW] = (p.m11 * u * q - p.Zw * w - p.Zww * std::abs(w) * w + (p.W - p.B) * ct) / p.m33;
  d[kQ] =
      (munk_sign * (p.m33 - p.m11) * u * w - p.Mq * q - p.Mqq * std::abs(q) * q - p.restoring() * st + tau[1]) / p.m55;
  d[kR] = (-(p.m22 - p.m11) * u * v - p.Nr * r - p.Nrr * std::abs(r) * r + tau[2]) / p.m66;
  return d;
}

struct Sample {
  State x;
  Input tau;
  Eigen::Vector3d c;
};

std::vector<Sample> Samples() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Sample> s;
  for (int i = 0; i < 200; ++i) {
    Sample a;
    for (int k = 0; k < 10; ++k) a.x[k] = (k == kU ? 2.0 : 1.0) * U(rng);
    a.x[kTheta] *= 1.2;
    a.x[kPsi] *= 3.0;
    a.tau = {500 * U(rng), 100 * U(rng), 100 * U(rng)};
    a.c = {0.3 * U(rng), 0.3 * U(rng), 0.05 * U(rng)};
    s.push_back(a);
  }
  return s;
}

TEST(VehicleDynamicsTest, SimulatorModelEqualsTranscribedEquationsBitForBit) {
  for (auto munk : {VehicleParams::PitchMunk::kKirchhoff, VehicleParams::PitchMunk::kMatlab}) {
    VehicleParams p;
    p.pitch_munk = munk;
    p.W = 1800.0;  // W != B exercises the heave restoring term
    const VehicleModel model(p);
    const double sign = munk == VehicleParams::PitchMunk::kKirchhoff ? 1.0 : -1.0;
    for (const Sample& s : Samples()) {
      State got;
      model.CalcDerivatives(s.x, s.tau, s.c, &got);
      const State want = Transcribed(p, sign, s.x, s.tau, s.c);
      for (int k = 0; k < 10; ++k) ASSERT_TRUE(SameBits(got[k], want[k])) << k << ": " << got[k] << " vs " << want[k];
    }
  }
}

TEST(VehicleDynamicsTest, JetInstantiationCarriesTheDoubleValues) {
  using J = ceres::Jet<double, 16>;
  VehicleParams p;
  p.W = 1790.0;
  const DynamicsCoefficients<double> cd = CoefficientsOf(p);
  DynamicsCoefficients<J> cj;
  const double* src[16] = {&cd.m11,
                           &cd.m22,
                           &cd.m33,
                           &cd.m55,
                           &cd.m66,
                           &cd.Xu,
                           &cd.Yv,
                           &cd.Zw,
                           &cd.Mq,
                           &cd.Nr,
                           &cd.Xuu,
                           &cd.Yvv,
                           &cd.Zww,
                           &cd.Mqq,
                           &cd.Nrr,
                           &cd.restoring};
  J* dst[16] = {&cj.m11,
                &cj.m22,
                &cj.m33,
                &cj.m55,
                &cj.m66,
                &cj.Xu,
                &cj.Yv,
                &cj.Zw,
                &cj.Mq,
                &cj.Nr,
                &cj.Xuu,
                &cj.Yvv,
                &cj.Zww,
                &cj.Mqq,
                &cj.Nrr,
                &cj.restoring};
  for (int i = 0; i < 16; ++i) *dst[i] = J(*src[i], i);
  cj.w_minus_b = J(cd.w_minus_b);
  cj.pitch_munk_sign = cd.pitch_munk_sign;
  cj.extended = cd.extended;  // W != B: the extended form, without couplings
  PrepareExtended(&cj);
  const VehicleModel model(p);
  for (const Sample& s : Samples()) {
    State want;
    model.CalcDerivatives(s.x, s.tau, s.c, &want);
    J xj[10], dj[10];
    for (int k = 0; k < 10; ++k) xj[k] = J(s.x[k]);
    const BodyForce force = ForceOf(s.tau);
    CalcVehicleDerivatives(cj, xj, force.data(), s.c.data(), dj);
    // Jet division multiplies by the reciprocal, so quotients may differ in the last bits
    for (int k = 0; k < 10; ++k) {
      if (k == kX || k == kY || k == kZ || k == kTheta) {
        ASSERT_TRUE(SameBits(dj[k].a, want[k])) << k;
      } else {
        ASSERT_NEAR(dj[k].a, want[k], 4 * std::numeric_limits<double>::epsilon() * std::abs(want[k])) << k;
      }
    }
    // d u_dot / d X_u = -u / m11 (the derivative the fitter uses)
    EXPECT_NEAR(dj[kU].v[5], -s.x[kU] / p.m11, 1e-15);
  }
}

TEST(VehicleDynamicsTest, FitterIntegrationReproducesTheSimulatorLogExactly) {
  // the fitter's RK4 over windows and the simulator's Rk4Integrator evaluate the same model
  const IdentLog log = testing::SyntheticLog(testing::ShortManoeuvre(10.0), SensorNoise{}, "clean");
  const PredictionError e = PredictLog(log, VehicleParams{}, 1.0);
  for (int ch = 0; ch < kNumFitChannels; ++ch) {
    EXPECT_EQ(e.window_rms[ch], 0.0) << kFitChannelNames[ch];
    EXPECT_EQ(e.open_loop_rms[ch], 0.0) << kFitChannelNames[ch];
  }
}

}  // namespace
}  // namespace auv::fitter
