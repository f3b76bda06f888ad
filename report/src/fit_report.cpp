#include "auv/report/fit_report.hpp"

#include <cmath>
#include <cstdio>

#include "auv/io/field_io.hpp"
#include "auv/report/stamp.hpp"

namespace auv::report {
namespace {

using fitter::FitResult;
using fitter::kFitChannelNames;
using fitter::kNumFitChannels;
using io::Json;

Json ChannelObject(const std::array<double, kNumFitChannels>& v) {
  Json j = Json::Object();
  for (int ch = 0; ch < kNumFitChannels; ++ch) j[kFitChannelNames[ch]] = Json(v[ch]);
  return j;
}

const char* Verdict(const fitter::ParameterEstimate& p) {
  if (p.fixed) return "fixed";
  if (!p.estimated) return "not estimated";
  if (p.at_bound) return "at bound";
  return p.well_determined ? "well determined" : "poorly excited";
}

Json ParametersJson(const FitResult& res) {
  Json params = Json::Array();
  for (const fitter::ParameterEstimate& p : res.parameters) {
    params.Push(Json::Object({{"name", Json(p.name)},
                              {"estimate", Json(p.estimate)},
                              {"initial", Json(p.initial)},
                              {"equation_error", Json(p.equation_error)},
                              {"std_error", Json(p.std_error)},
                              {"relative_std_error", Json(p.relative_std_error)},
                              {"verdict", Json(Verdict(p))},
                              {"at_bound", Json(p.at_bound)},
                              {"fixed", Json(p.fixed)}}));
  }
  return params;
}

Json CorrelationsJson(const FitResult& res, double strong_limit) {
  Json matrix = Json::Array(), strong = Json::Array();
  std::vector<std::string> names;
  for (const fitter::ParameterEstimate& p : res.parameters) names.push_back(p.name);
  const auto n = static_cast<Eigen::Index>(names.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<double> row;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double c = res.correlation.rows() == n ? res.correlation(i, k) : NAN;
      row.push_back(c);
      if (k > i && std::isfinite(c) && std::abs(c) >= strong_limit) {
        strong.Push(Json::Object({{"a", Json(names[static_cast<std::size_t>(i)])},
                                  {"b", Json(names[static_cast<std::size_t>(k)])},
                                  {"correlation", Json(c)}}));
      }
    }
    matrix.Push(Json(row));
  }
  return Json::Object({{"names", Json(names)}, {"matrix", matrix}, {"strong_pairs", strong}});
}

const char* ModelVerdict(const fitter::ModelAdequacy& m) {
  if (!m.computed) return "not judged";
  return m.adequate ? "adequate" : "model structure inadequate";
}

Json ModelJson(const FitResult& res, double limit) {
  const fitter::ModelAdequacy& m = res.model;
  Json white = Json::Object();
  for (int ch = 0; ch < kNumFitChannels; ++ch) white[kFitChannelNames[ch]] = m.computed ? Json(m.white[ch]) : Json();
  auto channels = [&](const std::array<double, kNumFitChannels>& v) {
    return m.computed ? ChannelObject(v)
                      : ChannelObject(std::array<double, kNumFitChannels>{NAN, NAN, NAN, NAN, NAN, NAN, NAN});
  };
  return Json::Object(
      {{"verdict", Json(ModelVerdict(m))},
       {"rule",
        Json("\"model structure inadequate\" when the residuals' robust spread (1.4826 x median absolute "
             "deviation) over the configured sigma exceeds inadequate_rms_ratio in any channel")},
       {"inadequate_rms_ratio", Json(limit)},
       {"worst_spread_over_sigma", m.computed ? Json(m.worst_spread_over_sigma) : Json()},
       {"worst_channel", Json(m.worst_channel)},
       {"residual_rms_over_sigma", channels(m.rms_over_sigma)},
       {"residual_robust_spread_over_sigma", channels(m.robust_over_sigma)},
       {"lag1_autocorrelation", channels(m.lag1_autocorrelation)},
       {"ljung_box",
        Json::Object({{"lags", Json(fitter::ModelAdequacy::kLjungBoxLags)},
                      {"critical_99", Json(fitter::ModelAdequacy::kLjungBoxCritical)},
                      {"q", channels(m.ljung_box_q)},
                      {"white", white}})}});
}

}  // namespace

Json FitReportJson(const FitResult& res, const FitReportInputs& in) {
  Json j = Json::Object();
  const Json options = io::ToJson(in.options);
  std::string log_list;
  for (const std::string& l : in.logs) log_list += (log_list.empty() ? "" : ", ") + l;
  StampReport("fit", options.Dump() + "|" + log_list + "|" + in.initial_vehicle, in.wall_time_s, &j);
  j["logs"] = Json(in.logs);
  j["initial_vehicle"] = Json(in.initial_vehicle);
  j["options"] = options;
  j["parameters"] = ParametersJson(res);
  j["correlations"] = CorrelationsJson(res, in.options.strong_correlation);
  j["covariance"] = Json::Object({{"computed", Json(res.covariance_ok)},
                                  {"message", Json(res.covariance_message)},
                                  {"sigma_scale", Json(res.sigma_scale)},
                                  {"time_s", Json(res.covariance_time_s)}});
  j["residual_rms"] = ChannelObject(res.residual_rms);
  j["model"] = ModelJson(res, in.options.inadequate_rms_ratio);
  j["advice"] = Json(res.advice);
  j["residual_units"] = Json::Object({{"theta", Json("rad")},
                                      {"psi", Json("rad")},
                                      {"u", Json("m/s")},
                                      {"v", Json("m/s")},
                                      {"w", Json("m/s")},
                                      {"q", Json("rad/s")},
                                      {"r", Json("rad/s")}});
  if (in.validation) {
    j["validation"] = Json::Object(
        {{"log", Json(in.validation_log)},
         {"prediction_error_rms", ChannelObject(in.validation->open_loop_rms)},
         {"window_prediction_error_rms", ChannelObject(in.validation->window_rms)},
         {"window_s", Json(in.validation->window_s)},
         {"duration_s", Json(in.validation->duration_s)},
         {"note",
          Json("prediction_error_rms: one open-loop simulation of the fitted model over the whole held-out log "
               "from its first row; window_prediction_error_rms: windows re-anchored at the logged state")}});
  }
  j["solver"] = Json::Object({{"iterations", Json(res.iterations)},
                              {"termination", Json(res.termination)},
                              {"converged", Json(res.converged)},
                              {"initial_cost", Json(res.initial_cost)},
                              {"final_cost", Json(res.final_cost)},
                              {"time_s", Json(res.solver_time_s)},
                              {"windows", Json(res.windows)},
                              {"residuals", Json(res.residuals)},
                              {"free_parameters", Json(res.free_parameters)},
                              {"brief", Json(res.solver_brief)}});
  return j;
}

std::string FitSummaryText(const FitResult& res, const FitReportInputs& in) {
  std::string out;
  char line[256];
  std::snprintf(line,
                sizeof(line),
                "fit: %d windows, %ld residuals, %d iterations, %s, %.2f s (solver %.2f s, covariance %.2f s)\n",
                res.windows,
                res.residuals,
                res.iterations,
                res.termination.c_str(),
                in.wall_time_s,
                res.solver_time_s,
                res.covariance_time_s);
  out += line;
  out += "| parameter | initial | estimate | std error | rel. std | verdict |\n|---|---:|---:|---:|---:|---|\n";
  for (const fitter::ParameterEstimate& p : res.parameters) {
    std::snprintf(line,
                  sizeof(line),
                  "| %s | %.6g | %.6g | %.3g | %.3g | %s |\n",
                  p.name.c_str(),
                  p.initial,
                  p.estimate,
                  p.std_error,
                  p.relative_std_error,
                  Verdict(p));
    out += line;
  }
  out += "residual rms:";
  for (int ch = 0; ch < kNumFitChannels; ++ch) {
    std::snprintf(line, sizeof(line), " %s %.3g", kFitChannelNames[ch], res.residual_rms[ch]);
    out += line;
  }
  out += "\n";
  if (res.model.computed) {
    std::snprintf(line,
                  sizeof(line),
                  "model: %s (worst residual spread %.3g sigma in %s; limit %.3g); residuals white (Ljung-Box Q(%d) <= "
                  "%.2f):",
                  ModelVerdict(res.model),
                  res.model.worst_spread_over_sigma,
                  res.model.worst_channel.c_str(),
                  in.options.inadequate_rms_ratio,
                  fitter::ModelAdequacy::kLjungBoxLags,
                  fitter::ModelAdequacy::kLjungBoxCritical);
    out += line;
    for (int ch = 0; ch < kNumFitChannels; ++ch) {
      out += std::string(" ") + kFitChannelNames[ch] + (res.model.white[ch] ? " yes" : " no");
    }
    out += "\n";
  }
  if (!res.advice.empty()) out += "advice: " + res.advice + "\n";
  if (in.validation) {
    out += "validation (" + in.validation_log + ") open-loop prediction rms:";
    for (int ch = 0; ch < kNumFitChannels; ++ch) {
      std::snprintf(line, sizeof(line), " %s %.3g", kFitChannelNames[ch], in.validation->open_loop_rms[ch]);
      out += line;
    }
    out += "\n";
  }
  if (!res.covariance_message.empty()) out += "covariance: " + res.covariance_message + "\n";
  return out;
}

}  // namespace auv::report
