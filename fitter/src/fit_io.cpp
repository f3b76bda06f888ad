#include "auv/fitter/fit_io.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace auv {
namespace {

using nlohmann::json;

std::string Shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

json ParseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::exception& e) {
    throw ConfigError(path, "", "", std::string("malformed JSON: ") + e.what());
  }
}

// strict reader over a VisitFields table (the pattern of core/src/config_io.cpp): every field
// optional, unknown fields rejected, each value checked against its rule
class Reader {
 public:
  Reader(const json& obj, std::string file, std::string path) : obj_(obj), file_(std::move(file)), path_(std::move(path)) {
    if (!obj_.is_object()) throw Error("", Shown(obj_), "must be a JSON object");
  }
  ConfigError Error(const std::string& name, const std::string& value, const std::string& rule) const {
    return ConfigError(file_, name.empty() ? path_ : path_ + "/" + name, value, rule);
  }
  const json* Take(const char* name) {
    known_.insert(name);
    auto it = obj_.find(name);
    return it == obj_.end() ? nullptr : &*it;
  }
  void Field(const char* name, double* x, Rule r, const char*, const char*) {
    if (const json* v = Take(name)) {
      if (!v->is_number()) throw Error(name, Shown(*v), "must be a number");
      if (!r.Admits(v->get<double>())) throw Error(name, Shown(*v), r.Describe());
      *x = v->get<double>();
    }
  }
  void Field(const char* name, int* x, Rule r, const char*, const char*) {
    if (const json* v = Take(name)) {
      if (!v->is_number_integer()) throw Error(name, Shown(*v), "must be an integer");
      if (!r.Admits(v->get<double>())) throw Error(name, Shown(*v), r.Describe());
      *x = v->get<int>();
    }
  }
  void Flag(const char* name, bool* x, const char*) {
    if (const json* v = Take(name)) {
      if (!v->is_boolean()) throw Error(name, Shown(*v), "must be true or false");
      *x = v->get<bool>();
    }
  }
  template <class E, std::size_t N>
  void Choice(const char* name, E* x, const std::array<const char*, N>& names, const char*) {
    const json* v = Take(name);
    if (!v) return;
    std::string options;
    for (std::size_t i = 0; i < N; ++i) {
      options += (i ? ", " : "") + std::string("\"") + names[i] + "\"";
      if (v->is_string() && v->get<std::string>() == names[i]) {
        *x = static_cast<E>(i);
        return;
      }
    }
    throw Error(name, Shown(*v), "must be one of " + options);
  }
  void Finish() const {
    for (auto it = obj_.begin(); it != obj_.end(); ++it) {
      if (!known_.count(it.key())) {
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        throw Error(it.key(), Shown(it.value()), "unknown field (known fields: " + list + ")");
      }
    }
  }

 private:
  const json& obj_;
  std::string file_, path_;
  std::set<std::string> known_;
};

class Writer {
 public:
  explicit Writer(json* out) : out_(out) {}
  void Field(const char* name, double* x, Rule, const char*, const char*) {
    (*out_)[name] = std::isfinite(*x) ? json(*x) : json(nullptr);
  }
  void Field(const char* name, int* x, Rule, const char*, const char*) { (*out_)[name] = *x; }
  void Flag(const char* name, bool* x, const char*) { (*out_)[name] = *x; }
  template <class E, std::size_t N>
  void Choice(const char* name, E* x, const std::array<const char*, N>& names, const char*) {
    (*out_)[name] = names[static_cast<std::size_t>(*x)];
  }

 private:
  json* out_;
};

template <class S>
void ReadStruct(const json& obj, const std::string& file, const std::string& path, S* s) {
  Reader r(obj, file, path);
  s->VisitFields(r);
  r.Finish();
  try {
    s->Validate();
  } catch (const ConfigError& e) {
    throw e.Within(file, path);
  }
}

json Num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json ChannelObject(const std::array<double, kNumFitChannels>& v) {
  json j = json::object();
  for (int ch = 0; ch < kNumFitChannels; ++ch) j[kFitChannelNames[ch]] = Num(v[ch]);
  return j;
}

}  // namespace

ExcitationConfig LoadExcitationConfig(const std::string& path) {
  const json j = ParseFile(path);
  ExcitationConfig c;
  Reader r(j, path, "");
  if (const json* d = r.Take("description"); d && !d->is_string()) throw r.Error("description", Shown(*d), "must be a string");
  if (const json* m = r.Take("manoeuvre")) ReadStruct(*m, path, "/manoeuvre", &c.manoeuvre);
  if (const json* n = r.Take("noise")) ReadStruct(*n, path, "/noise", &c.noise);
  r.Finish();
  return c;
}

FitOptions LoadFitOptions(const std::string& path) {
  const json j = ParseFile(path);
  FitOptions o;
  Reader r(j, path, "");
  if (const json* d = r.Take("description"); d && !d->is_string()) throw r.Error("description", Shown(*d), "must be a string");
  o.VisitFields(r);
  if (const json* f = r.Take("fixed")) {
    if (!f->is_array()) throw r.Error("fixed", Shown(*f), "must be an array of parameter names");
    for (const json& e : *f) {
      if (!e.is_string()) throw r.Error("fixed", Shown(*f), "must be an array of parameter names");
      o.fixed.push_back(e.get<std::string>());
    }
  }
  r.Finish();
  try {
    o.Validate();
  } catch (const ConfigError& e) {
    throw e.Within(path, "");
  }
  return o;
}

std::string VehicleJson(const VehicleParams& p, const std::string& name, const std::string& description) {
  json j;
  j["name"] = name;
  j["description"] = description;
  VehicleParams copy = p;
  Writer w(&j);
  copy.VisitFields(w);
  return j.dump(2) + "\n";
}

std::string FitOptionsJson(const FitOptions& options) {
  json j;
  FitOptions copy = options;
  Writer w(&j);
  copy.VisitFields(w);
  j["fixed"] = options.fixed;
  return j.dump();
}

std::string FitReportJson(const FitResult& res, const FitReportInputs& in) {
  json j;
  j["logs"] = in.logs;
  j["initial_vehicle"] = in.initial_vehicle;
  j["options"] = json::parse(in.options_json);
  j["parameters"] = json::array();
  for (const ParameterEstimate& p : res.parameters) {
    j["parameters"].push_back({{"name", p.name},
                               {"estimate", Num(p.estimate)},
                               {"initial", Num(p.initial)},
                               {"equation_error", Num(p.equation_error)},
                               {"std_error", Num(p.std_error)},
                               {"relative_std_error", Num(p.relative_std_error)},
                               {"verdict", p.fixed ? "fixed" : p.well_determined ? "well determined" : "poorly excited"},
                               {"fixed", p.fixed}});
  }
  json corr = json::object();
  corr["names"] = kFitParamNames;
  json matrix = json::array();
  json strong = json::array();
  const double limit = in.options_json.empty() ? 0.95 : json::parse(in.options_json).value("strong_correlation", 0.95);
  for (int i = 0; i < kNumFitParams; ++i) {
    json row = json::array();
    for (int k = 0; k < kNumFitParams; ++k) {
      const double c = res.correlation.size() ? res.correlation(i, k) : NAN;
      row.push_back(Num(c));
      if (k > i && std::isfinite(c) && std::abs(c) >= limit) {
        strong.push_back({{"a", kFitParamNames[i]}, {"b", kFitParamNames[k]}, {"correlation", c}});
      }
    }
    matrix.push_back(row);
  }
  corr["matrix"] = matrix;
  corr["strong_pairs"] = strong;
  j["correlations"] = corr;
  j["covariance"] = {{"computed", res.covariance_ok},
                     {"message", res.covariance_message},
                     {"sigma_scale", Num(res.sigma_scale)},
                     {"time_s", res.covariance_time_s}};
  j["residual_rms"] = ChannelObject(res.residual_rms);
  j["residual_units"] = {{"theta", "rad"}, {"psi", "rad"}, {"u", "m/s"}, {"v", "m/s"}, {"w", "m/s"}, {"q", "rad/s"}, {"r", "rad/s"}};
  if (in.validation) {
    j["validation"] = {{"log", in.validation_log},
                       {"prediction_error_rms", ChannelObject(in.validation->open_loop_rms)},
                       {"window_prediction_error_rms", ChannelObject(in.validation->window_rms)},
                       {"window_s", in.validation->window_s},
                       {"duration_s", in.validation->duration_s},
                       {"note", "prediction_error_rms: one open-loop simulation of the fitted model over the whole "
                                "held-out log from its first row; window_prediction_error_rms: windows re-anchored "
                                "at the logged state"}};
  }
  j["solver"] = {{"iterations", res.iterations},
                 {"termination", res.termination},
                 {"converged", res.converged},
                 {"initial_cost", res.initial_cost},
                 {"final_cost", res.final_cost},
                 {"time_s", res.solver_time_s},
                 {"windows", res.windows},
                 {"residuals", res.residuals},
                 {"free_parameters", res.free_parameters},
                 {"brief", res.solver_brief}};
  j["wall_time_s"] = in.wall_time_s;
  return j.dump(2) + "\n";
}

}  // namespace auv
