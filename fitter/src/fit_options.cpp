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

std::vector<std::string> FitLayout::names() const {
  std::vector<std::string> out(kFitParamNames.begin(), kFitParamNames.end());
  if (extended) out.insert(out.end(), kExtendedFitParamNames.begin(), kExtendedFitParamNames.end());
  if (actuators) out.insert(out.end(), kActuatorFitParamNames.begin(), kActuatorFitParamNames.end());
  return out;
}

namespace {

// the extended terms of a vehicle, kExtendedFitParamNames order
std::array<double*, kNumExtendedFitParams> ExtendedTerms(VehicleParams* p) {
  return {&p->Yrdot,
          &p->Nvdot,
          &p->Zqdot,
          &p->Mwdot,
          &p->Yr,
          &p->Nv,
          &p->Zq,
          &p->Mw,
          &p->Yuv,
          &p->Yur,
          &p->Zuw,
          &p->Zuq,
          &p->Muw,
          &p->Muq,
          &p->Nuv,
          &p->Nur};
}

}  // namespace

std::vector<double> FitVector(const VehicleParams& p, const FitLayout& layout, double time_constant) {
  const std::array<double, kNumFitParams> paper = FitVector(p);
  std::vector<double> out(paper.begin(), paper.end());
  if (layout.extended) {
    VehicleParams copy = p;
    for (double* f : ExtendedTerms(&copy)) out.push_back(*f);
  }
  if (layout.actuators) {
    out.insert(out.end(), kNumTimeConstants, time_constant);
    out.insert(out.end(), kNumActuatorFitParams - kNumTimeConstants, 0.0);
  }
  return out;
}

VehicleParams ScaledStart(const VehicleParams& known, double factor) {
  VehicleParams p = known.Scaled(factor);
  for (double* f : ExtendedTerms(&p)) *f *= factor;
  p.W = known.W;
  p.B = known.B;
  return p;
}

VehicleParams FromFitVector(const std::vector<double>& v, const FitLayout& layout, const VehicleParams& base) {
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
  if (layout.extended) {
    const std::array<double*, kNumExtendedFitParams> e = ExtendedTerms(&p);
    for (int i = 0; i < kNumExtendedFitParams; ++i) *e[i] = v[static_cast<std::size_t>(layout.extended_offset() + i)];
  }
  return p;
}

void FitOptions::Validate() const {
  FitOptions copy = *this;
  CheckFieldRules(copy, "fit options");
  auto is_fixed = [&](const char* n) { return std::find(fixed.begin(), fixed.end(), n) != fixed.end(); };
  const std::vector<std::string> fitted = layout().names();
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    if (std::find(fitted.begin(), fitted.end(), fixed[i]) == fitted.end()) {
      std::string names;
      for (const std::string& n : fitted) names += (names.empty() ? "" : ", ") + n;
      const bool elsewhere = std::find(kExtendedFitParamNames.begin(), kExtendedFitParamNames.end(), fixed[i]) !=
                                 kExtendedFitParamNames.end() ||
                             std::find(kActuatorFitParamNames.begin(), kActuatorFitParamNames.end(), fixed[i]) !=
                                 kActuatorFitParamNames.end();
      throw ConfigError("",
                        "/fixed/" + std::to_string(i),
                        "\"" + fixed[i] + "\"",
                        std::string("must be one of the fitted parameters: ") + names +
                            (elsewhere ? " (it is fitted only with model \"extended\" or fit_actuators true)" : ""),
                        "fit options");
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
