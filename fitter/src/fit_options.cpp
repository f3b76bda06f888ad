#include "auv/fitter/fit_options.hpp"

#include <algorithm>

namespace auv::fitter {

std::array<double, kNumFitParams> FitVector(const VehicleParams& p) {
  return {p.m11,
          p.m22,
          p.m33,
          p.m55,
          p.m66,
          p.Xu,
          p.Xuu,
          p.Yv,
          p.Yvv,
          p.Zw,
          p.Zww,
          p.Mq,
          p.Mqq,
          p.Nr,
          p.Nrr,
          p.restoring(),
          p.W - p.B};
}

VehicleParams ScaledStart(const VehicleParams& known, double factor) {
  VehicleParams p = known.Scaled(factor);
  p.W = known.W;
  p.B = known.B;
  return p;
}

VehicleParams FromFitVector(const std::array<double, kNumFitParams>& v, const VehicleParams& base) {
  VehicleParams p = base;
  double* f[kFitRestoring] = {&p.m11,
                              &p.m22,
                              &p.m33,
                              &p.m55,
                              &p.m66,
                              &p.Xu,
                              &p.Xuu,
                              &p.Yv,
                              &p.Yvv,
                              &p.Zw,
                              &p.Zww,
                              &p.Mq,
                              &p.Mqq,
                              &p.Nr,
                              &p.Nrr};
  for (int i = 0; i < kFitRestoring; ++i) *f[i] = v[i];
  p.B = base.W - v[kFitBuoyancy];
  p.zG = (v[kFitRestoring] + base.zB * p.B) / base.W;
  return p;
}

void FitOptions::Validate() const {
  FitOptions copy = *this;
  CheckFieldRules(copy, "fit options");
  auto is_fixed = [&](const char* n) { return std::find(fixed.begin(), fixed.end(), n) != fixed.end(); };
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    if (std::find(kFitParamNames.begin(), kFitParamNames.end(), fixed[i]) == kFitParamNames.end()) {
      std::string names;
      for (const char* n : kFitParamNames) names += (names.empty() ? "" : ", ") + std::string(n);
      throw ConfigError(
          "", "/fixed/" + std::to_string(i), "\"" + fixed[i] + "\"", "must be one of " + names, "fit options");
    }
  }
  // the fit estimates m22 - m11 and m33 - m11 (so that the bounds m22, m33 > m11 are box bounds)
  if (!is_fixed("m11") && (is_fixed("m22") || is_fixed("m33"))) {
    throw ConfigError("",
                      "/fixed",
                      is_fixed("m22") ? "\"m22\"" : "\"m33\"",
                      "m22 and m33 can be fixed only together with m11 (the fit estimates m22 - m11, m33 - m11)",
                      "fit options");
  }
}

}  // namespace auv::fitter
