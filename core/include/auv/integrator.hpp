#pragma once
/// @file integrator.hpp
/// Fixed-step classical Runge-Kutta (RK4) with the input held constant over the step.

#include "auv/plant.hpp"
#include "auv/state.hpp"

namespace auv {

/// x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4) with k_i = f(t_i, x_i, tau), tau held (zero-order hold).
/// Stage buffers are members, so Step never allocates.
class Rk4Integrator {
 public:
  /// CAUTION: hot loop. Advances `x` from t to t + h under the held input `tau`.
  void Step(const Plant& plant, double t, double h, const Input& tau, State* x) {
    plant.CalcDerivatives(t, *x, tau, &k1_);
    tmp_ = *x + 0.5 * h * k1_;
    plant.CalcDerivatives(t + 0.5 * h, tmp_, tau, &k2_);
    tmp_ = *x + 0.5 * h * k2_;
    plant.CalcDerivatives(t + 0.5 * h, tmp_, tau, &k3_);
    tmp_ = *x + h * k3_;
    plant.CalcDerivatives(t + h, tmp_, tau, &k4_);
    *x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }

  /// Advances over one control period `period` in `substeps` equal RK4 steps, input held throughout.
  void Advance(const Plant& plant, double t, double period, int substeps, const Input& tau, State* x) {
    const double h = period / substeps;
    for (int i = 0; i < substeps; ++i) Step(plant, t + i * h, h, tau, x);
  }

 private:
  State k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace auv
