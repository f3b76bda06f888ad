#pragma once
// Integral equation-error regression (internal to the fitter): the initial guess of the
// output-error fit, linear least squares with Eigen only.

#include <array>
#include <vector>

#include "auv/fitter/fit_options.hpp"
#include "auv/fitter/ident_log.hpp"

namespace auv::fitter::internal {

/// Integrates each equation of motion of SPEC 1.3 over intervals of `interval_s` (trapezoid rule),
/// e.g. m11 (u_b - u_a) - m22 \int v r + m33 \int w q + X_u \int u + X_uu \int |u| u = \int tau_1,
/// which is linear in the parameters and needs no differentiated data, stacks the five equations
/// of every interval and solves for the free parameters (fixed ones move to the right-hand side).
/// With the extended terms in `layout`, their regressors join (the couplings through the rate
/// changes, e.g. -Y_rdot (r_b - r_a) in sway; m x_G and x_G W - x_B B, held, move to the
/// right-hand side); the actuators' parameters are not regressed (they keep `initial`): the
/// regression uses the applied input tau1..3.
/// Estimates that break the bounds with a margin (not above 1e-3 of the initial value; m22 - m11 or
/// m33 - m11 not above 1e-3 of the initial difference) fall back to `initial`.
std::vector<double> EquationErrorEstimate(const std::vector<IdentLog>& logs,
                                          const std::vector<double>& initial,
                                          const std::vector<bool>& fixed,
                                          const FitLayout& layout,
                                          double pitch_munk_sign,
                                          double m_xg,
                                          double restoring_x,
                                          double interval_s);

}  // namespace auv::fitter::internal
