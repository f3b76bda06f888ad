// The identification: exact recovery, robustness to outliers, standard errors that shrink with
// data, bounds and fixed parameters, and the verdicts.

#include "auv/fitter/fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auv/vehicle_model.hpp"
#include "fit_test_util.hpp"

namespace auv::fitter {
namespace {

using testing::RealisticNoise;
using testing::ShortManoeuvre;
using testing::SyntheticLog;

// relative to the true value; the buoyancy offset W - B (zero on a trimmed vehicle) relative to the weight
double RelativeError(const ParameterEstimate& p, double truth, const VehicleParams& vehicle = VehicleParams{}) {
  const double scale = p.name == "w_minus_b" ? vehicle.W : std::abs(truth);
  return std::abs(p.estimate - truth) / scale;
}

TEST(FitTest, RecoversEveryParameterFromANoiseFreeLogWithin1Percent) {
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), SensorNoise{}, "clean");
  FitOptions opt;
  opt.equation_error_init = false;  // start from the 1.2x model itself
  const FitResult r = FitVehicle({log}, VehicleParams{}.Scaled(1.2), opt);
  const auto truth = FitVector(VehicleParams{});
  ASSERT_TRUE(r.converged) << r.solver_brief;
  for (int i = 0; i < kNumFitParams; ++i) {
    EXPECT_LT(RelativeError(r.parameters[i], truth[i]), 1e-6) << r.parameters[i].name;
    EXPECT_NEAR(r.parameters[i].initial, 1.2 * truth[i], 1e-9 * std::abs(truth[i]));
  }
  EXPECT_NEAR(r.vehicle.restoring(), VehicleParams{}.restoring(), 1e-6);
  for (int ch = 0; ch < kNumFitChannels; ++ch) EXPECT_LT(r.residual_rms[ch], 1e-9) << kFitChannelNames[ch];
}

TEST(FitTest, EquationErrorPassLandsNearTheTruthOnCleanData) {
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), SensorNoise{}, "clean");
  FitOptions opt;
  opt.max_iterations = 1;
  const FitResult r = FitVehicle({log}, VehicleParams{}.Scaled(1.5), opt);
  const auto truth = FitVector(VehicleParams{});
  // the integral regression is exact up to the trapezoid rule: a few per cent at most
  for (int i = 0; i < kNumFitParams; ++i) {
    ParameterEstimate ee = r.parameters[i];
    ee.estimate = ee.equation_error;
    EXPECT_LT(RelativeError(ee, truth[i]), 0.05) << r.parameters[i].name;
  }
}

TEST(FitTest, RobustLossBeatsPlainLeastSquaresWithOutliers) {
  // the same noise draws with and without 1 % outliers at 20 sigma (AddSensorNoise draws the
  // outliers on top of the white noise), so the outlier-free fit is the reference
  const IdentLog clean = SyntheticLog(ShortManoeuvre(30.0), RealisticNoise(3, 0.0), "noise");
  const IdentLog dirty = SyntheticLog(ShortManoeuvre(30.0), RealisticNoise(3, 0.01), "outliers");
  auto fit = [](const IdentLog& log, FitOptions::Loss loss, bool covariance = false) {
    FitOptions opt;
    opt.loss = loss;
    opt.covariance = covariance;
    return FitVehicle({log}, VehicleParams{}.Scaled(1.2), opt);
  };
  const FitResult ref = fit(clean, FitOptions::Loss::kNone, true);
  // root-mean-square shift from the reference, in reference standard errors
  auto shift = [&](const FitResult& r) {
    double s2 = 0;
    for (int i = 0; i < kNumFitParams; ++i) {
      s2 += std::pow((r.parameters[i].estimate - ref.parameters[i].estimate) / ref.parameters[i].std_error, 2);
    }
    return std::sqrt(s2 / kNumFitParams);
  };
  const double plain = shift(fit(dirty, FitOptions::Loss::kNone));
  const double huber = shift(fit(dirty, FitOptions::Loss::kHuber));
  const double cauchy = shift(fit(dirty, FitOptions::Loss::kCauchy));
  EXPECT_GT(plain, 0.5);  // the outliers do move plain least squares
  EXPECT_LT(huber, 0.3 * plain) << "huber " << huber << " vs plain " << plain;
  EXPECT_LT(cauchy, 0.3 * plain) << "cauchy " << cauchy << " vs plain " << plain;
}

TEST(FitTest, StandardErrorsShrinkAsTheLogGrows) {
  const SensorNoise noise = RealisticNoise(5, 0.0);
  const IdentLog short_log = SyntheticLog(ShortManoeuvre(15.0), noise, "short");
  const IdentLog long_log = SyntheticLog(ShortManoeuvre(60.0), noise, "long");
  FitOptions opt;
  opt.loss = FitOptions::Loss::kNone;
  const FitResult a = FitVehicle({short_log}, VehicleParams{}.Scaled(1.2), opt);
  const FitResult b = FitVehicle({long_log}, VehicleParams{}.Scaled(1.2), opt);
  ASSERT_TRUE(a.covariance_ok) << a.covariance_message;
  ASSERT_TRUE(b.covariance_ok) << b.covariance_message;
  for (int i = 0; i < kNumFitParams; ++i) {
    // four times the data: about half the standard error
    EXPECT_LT(b.parameters[i].std_error, 0.8 * a.parameters[i].std_error) << a.parameters[i].name;
    EXPECT_GT(b.parameters[i].std_error, 0.0);
  }
  EXPECT_NEAR(b.sigma_scale, 1.0, 0.2);  // the weights are the true noise levels
}

TEST(FitTest, SchurCovarianceEqualsCeresCovarianceOnAnyThreadCount) {
  // the window-by-window elimination is the same matrix as ceres::Covariance's sparse QR of the
  // whole Jacobian, with free and with log-anchored start states, and with a fixed parameter
  const IdentLog log = SyntheticLog(ShortManoeuvre(20.0), RealisticNoise(7, 0.0), "noise");
  for (FitOptions::Anchor anchor : {FitOptions::Anchor::kFree, FitOptions::Anchor::kLog}) {
    FitOptions opt;
    opt.anchor = anchor;
    opt.fixed = {"Mqq"};
    opt.covariance_method = FitOptions::CovarianceMethod::kCeres;
    const FitResult ceres = FitVehicle({log}, VehicleParams{}.Scaled(1.2), opt);
    opt.covariance_method = FitOptions::CovarianceMethod::kSchur;
    const FitResult one = FitVehicle({log}, VehicleParams{}.Scaled(1.2), opt);
    opt.threads = 2;
    const FitResult two = FitVehicle({log}, VehicleParams{}.Scaled(1.2), opt);
    ASSERT_TRUE(ceres.covariance_ok && one.covariance_ok && two.covariance_ok) << one.covariance_message;
    for (int i = 0; i < kNumFitParams; ++i) {
      const ParameterEstimate& p = one.parameters[i];
      if (p.name == "Mqq") {
        EXPECT_EQ(p.std_error, 0.0);
        continue;
      }
      EXPECT_GT(p.std_error, 0.0) << p.name;
      EXPECT_NEAR(p.std_error, ceres.parameters[i].std_error, 1e-9 * ceres.parameters[i].std_error) << p.name;
      EXPECT_NEAR(p.std_error, two.parameters[i].std_error, 1e-9 * p.std_error) << p.name;
    }
    for (int i = 0; i < kNumFitParams; ++i) {
      for (int j = 0; j < kNumFitParams; ++j) {
        const double a = one.correlation(i, j), b = ceres.correlation(i, j);
        if (std::isnan(b)) continue;
        EXPECT_NEAR(a, b, 1e-9) << i << "," << j;
      }
    }
  }
}

TEST(FitTest, FixedParametersKeepTheirInitialValues) {
  const IdentLog log = SyntheticLog(ShortManoeuvre(20.0), SensorNoise{}, "clean");
  FitOptions opt;
  opt.covariance = false;
  opt.fixed = {"m55", "Mqq", "restoring"};
  const VehicleParams initial = VehicleParams{}.Scaled(1.1);
  const FitResult r = FitVehicle({log}, initial, opt);
  const auto init = FitVector(initial);
  for (int i : {3, 12, 15}) {
    EXPECT_TRUE(r.parameters[i].fixed);
    EXPECT_EQ(r.parameters[i].estimate, init[i]) << r.parameters[i].name;
    EXPECT_EQ(r.parameters[i].std_error, 0.0);
    EXPECT_FALSE(r.parameters[i].well_determined);
  }
  EXPECT_EQ(r.free_parameters, kNumFitParams - 3);
  EXPECT_FALSE(r.parameters[0].fixed);
}

TEST(FitTest, FixingM22WithoutM11IsRejected) {
  FitOptions opt;
  opt.fixed = {"m22"};
  EXPECT_THROW(opt.Validate(), ConfigError);
  opt.fixed = {"m11", "m22"};
  EXPECT_NO_THROW(opt.Validate());
  opt.fixed = {"mass"};
  EXPECT_THROW(opt.Validate(), ConfigError);
}

TEST(FitTest, EstimatesRespectTheBounds) {
  const IdentLog log = SyntheticLog(ShortManoeuvre(15.0), RealisticNoise(9, 0.01), "noisy");
  const FitResult r = FitVehicle({log}, VehicleParams{}.Scaled(1.2), FitOptions{});
  for (int i = 0; i < kNumFitParams - 1; ++i) EXPECT_GT(r.parameters[i].estimate, 0.0) << r.parameters[i].name;
  EXPECT_GT(r.vehicle.m22, r.vehicle.m11);
  EXPECT_GT(r.vehicle.m33, r.vehicle.m11);
  EXPECT_NO_THROW(r.vehicle.Validate());
}

TEST(FitTest, UnexcitedPitchIsFlaggedAsPoorlyExcited) {
  ExcitationParams m = ShortManoeuvre(30.0);
  m.pitch_moment = 0.0;  // pitch driven only by the chirp: the pitch damping is barely visible
  m.chirp_amplitude = 2.0;
  const IdentLog log = SyntheticLog(m, RealisticNoise(11, 0.0), "no_pitch");
  const FitResult r = FitVehicle({log}, VehicleParams{}.Scaled(1.2), FitOptions{});
  ASSERT_TRUE(r.covariance_ok) << r.covariance_message;
  EXPECT_FALSE(r.parameters[12].well_determined) << "Mqq rel std " << r.parameters[12].relative_std_error;
  EXPECT_TRUE(r.parameters[0].well_determined) << "m11 rel std " << r.parameters[0].relative_std_error;
}

TEST(FitTest, WithoutYawExcitationOnlyTheYawAndSwayTermsAreFlagged) {
  // no yaw moment at all: r and v stay zero, so sway and yaw damping cannot be seen; the Jacobian
  // is rank deficient and the pseudo-inverse still rates the other parameters
  ExcitationParams m = ShortManoeuvre(30.0);
  m.yaw_moment = 0.0;
  m.chirp_amplitude = 0.0;
  const IdentLog log = SyntheticLog(m, RealisticNoise(4, 0.0), "no_yaw");
  FitOptions opt;
  opt.max_iterations = 15;  // the solver wanders along the null directions; the verdicts do not need it
  const FitResult r = FitVehicle({log}, VehicleParams{}.Scaled(1.2), opt);
  ASSERT_TRUE(r.covariance_ok);
  for (int i : {7, 8, 13, 14}) {  // Yv, Yvv, Nr, Nrr
    EXPECT_FALSE(r.parameters[i].well_determined) << r.parameters[i].name;
  }
  for (int i : {0, 3, 5, 6, 15}) {  // m11, m55, Xu, Xuu, restoring
    EXPECT_TRUE(r.parameters[i].well_determined)
        << r.parameters[i].name << " rel std " << r.parameters[i].relative_std_error;
  }
}

TEST(FitTest, ReAnchoredWindowsAndSeveralLogsAlsoRecoverTheModel) {
  const IdentLog a = SyntheticLog(ShortManoeuvre(12.0), SensorNoise{}, "a");
  ExcitationParams m = ShortManoeuvre(12.0);
  m.yaw_switch_deg = 15.0;
  m.tau1_max = 400.0;
  const IdentLog b = SyntheticLog(m, SensorNoise{}, "b");
  FitOptions opt;
  opt.anchor = FitOptions::Anchor::kLog;
  const FitResult r = FitVehicle({a, b}, VehicleParams{}.Scaled(1.2), opt);
  const auto truth = FitVector(VehicleParams{});
  EXPECT_EQ(r.windows, 24);  // 12 windows of 1 s per 12 s log
  for (int i = 0; i < kNumFitParams; ++i)
    EXPECT_LT(RelativeError(r.parameters[i], truth[i]), 1e-6) << r.parameters[i].name;
}

// a vehicle 2 % heavier than its buoyancy, with its centre of gravity moved: the fit starts from
// its masses and drag at 1.2x and W, B, z_G, z_B of a trimmed vehicle, and estimates both the
// restoring coefficient and W - B
TEST(FitTest, RecoversAVehicleHeavierThanItsBuoyancyWithin1PercentFrom1Point2Start) {
  VehicleParams heavy;
  heavy.B = 0.98 * heavy.W;
  heavy.zG = 0.03;
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), SensorNoise{}, "heavy", heavy);
  const FitResult r = FitVehicle({log}, ScaledStart(VehicleParams{}, 1.2), FitOptions{});
  ASSERT_TRUE(r.converged) << r.solver_brief;
  const auto truth = FitVector(heavy);
  for (int i = 0; i < kNumFitParams; ++i)
    EXPECT_LT(RelativeError(r.parameters[i], truth[i], heavy), 0.01) << r.parameters[i].name;
  EXPECT_NEAR(r.vehicle.B, heavy.B, 0.01 * heavy.W);
  EXPECT_NEAR(r.vehicle.restoring(), heavy.restoring(), 0.01 * std::abs(heavy.restoring()));
  EXPECT_TRUE(r.model.adequate);
}

// holding W - B at the trimmed vehicle's 0 (the old fit) on a heavy vehicle's log leaves residuals well
// above the noise (the verdict says so); with the offset free, the same log is explained
TEST(FitTest, HoldingAWrongBuoyancyOffsetLeavesResidualsAboveTheNoise) {
  VehicleParams heavy;
  heavy.B = 0.98 * heavy.W;
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), RealisticNoise(4, 0.0), "heavy", heavy);
  FitOptions held;
  held.fixed = {"w_minus_b"};
  const FitResult r = FitVehicle({log}, ScaledStart(VehicleParams{}, 1.2), held);
  EXPECT_FALSE(r.model.adequate) << "worst " << r.model.worst_spread_over_sigma << " in " << r.model.worst_channel;
  EXPECT_NE(r.advice.find("model structure inadequate"), std::string::npos) << r.advice;
  const FitResult free = FitVehicle({log}, ScaledStart(VehicleParams{}, 1.2), FitOptions{});
  EXPECT_TRUE(free.model.adequate) << "worst " << free.model.worst_spread_over_sigma << " in "
                                   << free.model.worst_channel;
}

// The scaled start moves the hydrodynamic coefficients only: W, B, z_G and z_B are weighed and
// measured, not guessed
TEST(FitTest, TheScaledStartKeepsWeightBuoyancyAndCentresAndScalesTheCoefficients) {
  VehicleParams v;
  v.B = v.W - 25.0;
  v.zG = 0.02;
  const VehicleParams s = ScaledStart(v, 1.3);
  EXPECT_EQ(s.W, v.W);
  EXPECT_EQ(s.B, v.B);
  EXPECT_EQ(s.zG, v.zG);
  EXPECT_EQ(s.zB, v.zB);
  EXPECT_DOUBLE_EQ(s.m11, 1.3 * v.m11);
  EXPECT_DOUBLE_EQ(s.Nrr, 1.3 * v.Nrr);
  // the extended terms are hydrodynamic coefficients too; x_G, x_B are lengths
  v.Yuv = -40.0;
  v.Mwdot = 3.0;
  v.xG = 0.01;
  const VehicleParams e = ScaledStart(v, 1.3);
  EXPECT_DOUBLE_EQ(e.Yuv, 1.3 * v.Yuv);
  EXPECT_DOUBLE_EQ(e.Mwdot, 1.3 * v.Mwdot);
  EXPECT_EQ(e.xG, v.xG);
}

// A log from a vehicle with body-lift and cross-damping terms the fit's model leaves out, with the
// noise the fit is told: the residuals stay well above that noise and the verdict says so; the same
// manoeuvre on the vehicle the model can write down, with the same noise, is judged adequate and
// its residuals are white
// body lift and cross damping on the paper vehicle: terms the paper model leaves out
VehicleParams LiftedVehicle() {
  VehicleParams lifted;
  lifted.Yuv = -60.0;
  lifted.Zuw = -60.0;
  lifted.Muw = 60.0;
  lifted.Nuv = -60.0;
  lifted.Yr = 60.0;
  lifted.Nv = 80.0;
  lifted.Zq = -60.0;
  lifted.Mw = -80.0;
  return lifted;
}

TEST(FitTest, FlagsModelStructureInadequateOnlyWhenTheLogHasTermsTheFitLeavesOut) {
  const VehicleParams lifted = LiftedVehicle();
  const SensorNoise noise = RealisticNoise(6, 0.0);
  const FitResult bad = FitVehicle(
      {SyntheticLog(ShortManoeuvre(30.0), noise, "lifted", lifted)}, ScaledStart(VehicleParams{}, 1.2), FitOptions{});
  ASSERT_FALSE(bad.failed);
  EXPECT_FALSE(bad.model.adequate) << "worst " << bad.model.worst_spread_over_sigma << " in "
                                   << bad.model.worst_channel;
  EXPECT_GT(bad.model.worst_spread_over_sigma, FitOptions{}.inadequate_rms_ratio);
  EXPECT_NE(bad.advice.find("model structure inadequate"), std::string::npos);

  const FitResult good =
      FitVehicle({SyntheticLog(ShortManoeuvre(30.0), noise, "plain")}, ScaledStart(VehicleParams{}, 1.2), FitOptions{});
  ASSERT_TRUE(good.converged) << good.solver_brief;
  EXPECT_TRUE(good.model.adequate) << "worst " << good.model.worst_spread_over_sigma << " in "
                                   << good.model.worst_channel;
  EXPECT_TRUE(good.advice.empty()) << good.advice;
  for (int ch = 0; ch < kNumFitChannels; ++ch) {
    // white noise at the configured sigma: rms / sigma near 1, lag-1 autocorrelation near 0
    EXPECT_NEAR(good.model.rms_over_sigma[ch], 1.0, 0.15) << kFitChannelNames[ch];
    EXPECT_NEAR(good.model.robust_over_sigma[ch], 1.0, 0.15) << kFitChannelNames[ch];
    EXPECT_LT(std::abs(good.model.lag1_autocorrelation[ch]), 0.1) << kFitChannelNames[ch];
  }
}

// 1 % of cells at 20 sigma raise the raw rms above twice the noise, not the robust spread the
// verdict reads: outliers are a sensor's, not the model's, fault
TEST(FitTest, OutliersDoNotMakeAMatchingModelLookInadequate) {
  const FitResult r = FitVehicle({SyntheticLog(ShortManoeuvre(30.0), RealisticNoise(6, 0.01), "outliers")},
                                 ScaledStart(VehicleParams{}, 1.2),
                                 FitOptions{});
  ASSERT_TRUE(r.converged) << r.solver_brief;
  EXPECT_TRUE(r.model.adequate) << "worst " << r.model.worst_spread_over_sigma << " in " << r.model.worst_channel;
  double worst_raw = 0;
  for (double v : r.model.rms_over_sigma) worst_raw = std::max(worst_raw, v);
  EXPECT_GT(worst_raw, FitOptions{}.inadequate_rms_ratio);
}

// A parameter the data push below zero ends on its bound and is said to be there, never "well determined"
TEST(FitTest, AParameterPinnedAtItsBoundIsMarkedAtBound) {
  VehicleParams no_drag;
  no_drag.Xuu = 0.0;  // the log's vehicle has no quadratic surge drag; the fit's bound is 1e-6
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), SensorNoise{}, "no_drag", no_drag);
  const FitResult r = FitVehicle({log}, ScaledStart(VehicleParams{}, 1.2), FitOptions{});
  const ParameterEstimate& xuu = r.parameters[6];
  ASSERT_EQ(xuu.name, "Xuu");
  EXPECT_TRUE(xuu.at_bound) << xuu.estimate;
  EXPECT_FALSE(xuu.well_determined);
  EXPECT_NE(r.advice.find("Xuu ended at its bound"), std::string::npos) << r.advice;
}

// A vehicle with every extended term (couplings, cross damping, lift) at values of the REMUS
// preset's sign and order relative to the paper vehicle's masses and drag
VehicleParams ExtendedVehicle() {
  VehicleParams v;
  v.Yrdot = 12.0;
  v.Nvdot = 9.0;
  v.Zqdot = -12.0;
  v.Mwdot = -9.0;
  v.Yr = 40.0;
  v.Nv = -30.0;
  v.Zq = -40.0;
  v.Mw = 30.0;
  v.Yuv = -60.0;
  v.Yur = 25.0;
  v.Zuw = -60.0;
  v.Zuq = -25.0;
  v.Muw = 60.0;
  v.Muq = -20.0;
  v.Nuv = -60.0;
  v.Nur = -20.0;
  return v;
}

TEST(FitTest, TheExtendedModelRecoversEveryCouplingCrossDampingAndLiftTermWithin1Percent) {
  const VehicleParams truth = ExtendedVehicle();
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), SensorNoise{}, "extended", truth);
  FitOptions opt;
  opt.model = FitOptions::Model::kExtended;
  const FitResult r = FitVehicle({log}, ScaledStart(truth, 1.2), opt);
  ASSERT_TRUE(r.converged) << r.solver_brief;
  const std::vector<double> want = FitVector(truth, opt.layout(), 0.0);
  ASSERT_EQ(r.parameters.size(), want.size());
  ASSERT_EQ(r.parameters.size(), 33u);
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_LT(RelativeError(r.parameters[i], want[i], truth), 0.01) << r.parameters[i].name;
  }
  // the vehicle written back holds the fitted terms
  EXPECT_NEAR(r.vehicle.Yuv, truth.Yuv, 0.01 * std::abs(truth.Yuv));
  EXPECT_NEAR(r.vehicle.Mwdot, truth.Mwdot, 0.01 * std::abs(truth.Mwdot));
  EXPECT_EQ(r.correlation.rows(), 33);
}

// the log with lift and cross-damping terms that the paper model cannot explain (the inadequacy
// test above) is explained by the extended model: the verdict turns adequate, the residuals white
TEST(FitTest, TheExtendedModelIsJudgedAdequateWhereThePaperModelIsNot) {
  const VehicleParams truth = LiftedVehicle();
  const IdentLog log = SyntheticLog(ShortManoeuvre(30.0), RealisticNoise(6, 0.0), "extended", truth);
  const FitResult paper = FitVehicle({log}, ScaledStart(truth, 1.2), FitOptions{});
  EXPECT_FALSE(paper.model.adequate) << "worst " << paper.model.worst_spread_over_sigma;
  FitOptions opt;
  opt.model = FitOptions::Model::kExtended;
  const FitResult ext = FitVehicle({log}, ScaledStart(truth, 1.2), opt);
  ASSERT_TRUE(ext.converged) << ext.solver_brief;
  EXPECT_TRUE(ext.model.adequate) << "worst " << ext.model.worst_spread_over_sigma << " in " << ext.model.worst_channel;
  for (int ch = 0; ch < kNumFitChannels; ++ch) {
    EXPECT_NEAR(ext.model.robust_over_sigma[ch], 1.0, 0.15) << kFitChannelNames[ch];
  }
}

// A log of the paper vehicle driven through first-order input lags (thrust 0.5 s, pitch moment
// 0.2 s, yaw moment 0.3 s) with fin side forces proportional to the moments (the REMUS preset's
// ratios Z_delta / M_delta = 1.57 and Y_delta / N_delta = -1.57 per metre), made here by an
// independent integration of the 13-state system (vehicle plus lag states) at a tenth of the log
// step; the commands are those of the excitation manoeuvre. The log holds the commanded (tau_cmd)
// and the applied (tau) inputs.
constexpr std::array<double, 3> kTimeConstants = {0.5, 0.2, 0.3};
constexpr double kHeavePerPitch = 1.57, kSwayPerYaw = -1.57;

IdentLog ActuatedLog() {
  const IdentLog commands = SyntheticLog(ShortManoeuvre(30.0), SensorNoise{}, "commands");
  const VehicleModel model{VehicleParams{}, true};  // with side forces
  using X13 = Eigen::Matrix<double, 13, 1>;
  auto f = [&](const X13& z, const Input& cmd) {
    State x = z.head<10>();
    State xdot;
    BodyForce force;
    force << z[10], kSwayPerYaw * z[12], kHeavePerPitch * z[11], z[11], z[12];
    model.CalcDerivatives(x, force, Eigen::Vector3d::Zero(), &xdot);
    X13 out;
    out.head<10>() = xdot;
    for (int i = 0; i < 3; ++i) out[10 + i] = (cmd[i] - z[10 + i]) / kTimeConstants[static_cast<std::size_t>(i)];
    return out;
  };
  IdentLog log = commands;
  log.name = "actuated";
  log.tau_cmd = commands.tau;
  X13 z;
  z.head<10>() = commands.x[0];
  z.tail<3>() = commands.tau[0];  // at rest on the first command
  const int sub = 10;
  const double h = log.dt / sub;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    log.x[k] = z.head<10>();
    log.tau[k] = z.tail<3>();
    if (k + 1 == log.rows()) break;
    for (int j = 0; j < sub; ++j) {
      const Input& c = log.tau_cmd[k];
      const X13 k1 = f(z, c), k2 = f(z + 0.5 * h * k1, c), k3 = f(z + 0.5 * h * k2, c), k4 = f(z + h * k3, c);
      z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return log;
}

TEST(FitTest, FitActuatorsRecoversTimeConstantsSideForcesAndTheModelWithin1Percent) {
  const IdentLog log = ActuatedLog();
  FitOptions opt;
  opt.fit_actuators = true;
  opt.initial_time_constant_s = 0.1;
  const FitResult r = FitVehicle({log}, ScaledStart(VehicleParams{}, 1.2), opt);
  ASSERT_TRUE(r.converged) << r.solver_brief;
  ASSERT_EQ(r.parameters.size(), 22u);
  const std::vector<double> want = FitVector(VehicleParams{}, opt.layout(), 0.0);
  for (std::size_t i = 0; i < kNumFitParams; ++i) {
    EXPECT_LT(RelativeError(r.parameters[i], want[i]), 0.01) << r.parameters[i].name;
  }
  const double truth[kNumActuatorFitParams] = {
      kTimeConstants[0], kTimeConstants[1], kTimeConstants[2], kHeavePerPitch, kSwayPerYaw};
  for (std::size_t i = 0; i < kNumActuatorFitParams; ++i) {
    const ParameterEstimate& p = r.parameters[kNumFitParams + i];
    EXPECT_EQ(p.name, kActuatorFitParamNames[i]);
    EXPECT_NEAR(p.estimate, truth[i], 0.01 * std::abs(truth[i])) << p.name;
    EXPECT_EQ(p.initial, i < kNumTimeConstants ? 0.1 : 0.0) << p.name;
  }
  EXPECT_TRUE(r.advice.empty()) << r.advice;
  // the same log fitted without the actuators, on the applied X, M, N held per sample and no side
  // forces: it leaves residuals the actuated fit does not
  const FitResult held = FitVehicle({log}, ScaledStart(VehicleParams{}, 1.2), FitOptions{});
  EXPECT_LT(r.final_cost, 1e-3 * held.final_cost);
}

// the held-out prediction of a model with actuators runs it on the commanded input through its
// lags: with the true values it retraces the log; the same vehicle on the applied input held per
// sample, without side forces, does not
TEST(FitTest, PredictionWithTheActuatorsRetracesTheLogTheVehicleAloneDoesNot) {
  const IdentLog log = ActuatedLog();
  const std::vector<double> truth = {
      kTimeConstants[0], kTimeConstants[1], kTimeConstants[2], kHeavePerPitch, kSwayPerYaw};
  const PredictionError with = PredictLog(log, VehicleParams{}, 1.0, &truth);
  const PredictionError without = PredictLog(log, VehicleParams{}, 1.0);
  for (int ch = 0; ch < kNumFitChannels; ++ch) {
    EXPECT_LT(with.window_rms[ch], 1e-5) << kFitChannelNames[ch];  // 0.5 % of the rate noise of the tests
    EXPECT_GT(without.window_rms[ch], 100.0 * with.window_rms[ch]) << kFitChannelNames[ch];
  }
  EXPECT_LT(with.open_loop_rms[kU - kTheta], 1e-4);
  const IdentLog no_commands = SyntheticLog(ShortManoeuvre(12.0), SensorNoise{}, "no_commands");
  EXPECT_THROW(PredictLog(no_commands, VehicleParams{}, 1.0, &truth), ConfigError);
}

TEST(FitTest, FitActuatorsWithoutCommandedInputColumnsIsRejectedNamingTheColumn) {
  const IdentLog log = SyntheticLog(ShortManoeuvre(12.0), SensorNoise{}, "no_commands");
  FitOptions opt;
  opt.fit_actuators = true;
  try {
    FitVehicle({log}, VehicleParams{}, opt);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tau_cmd1"), std::string::npos) << e.what();
  }
}

TEST(FitTest, FixingAnExtendedTermOfThePaperModelIsRejectedWithTheReason) {
  FitOptions opt;
  opt.fixed = {"Yuv"};
  try {
    opt.Validate();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("extended"), std::string::npos) << e.what();
  }
  opt.model = FitOptions::Model::kExtended;
  EXPECT_NO_THROW(opt.Validate());
}

TEST(FitTest, ALogShorterThanOneWindowIsRejected) {
  const IdentLog log = SyntheticLog(ShortManoeuvre(0.5), SensorNoise{}, "tiny");
  EXPECT_THROW(FitVehicle({log}, VehicleParams{}, FitOptions{}), ConfigError);
}

}  // namespace
}  // namespace auv::fitter
