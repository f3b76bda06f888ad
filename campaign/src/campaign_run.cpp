#include "auv/campaign/campaign_run.hpp"

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auv/config_io.hpp"
#include "auv/io/hash.hpp"

namespace auv::campaign {
namespace {

// the row of run `run` with only its indices (and its scenario's name and duration) set
Row Indices(const Campaign& c, long run) {
  const long n_entries = static_cast<long>(c.entries.size());
  Row r;
  r.run = run;
  r.scenario_index = static_cast<int>(run / n_entries);
  r.entry = static_cast<int>(run % n_entries);
  const Scenario& sc = c.scenarios[static_cast<std::size_t>(r.scenario_index)].scenario;
  r.scenario = sc.name;
  r.duration = sc.sim.duration;
  return r;
}

eval::EvaluateOptions Options(const RunOptions& o) {
  eval::EvaluateOptions eo;
  eo.threads = o.jobs;
  eo.backend = o.backend;
  eo.progress = o.progress;
  eo.before_run = o.before_run;
  return eo;
}

}  // namespace

Row RunOne(const Campaign& c, long run, const RunOptions& o) {
  return eval::RunOne(c.entries, eval::ScenariosOf(c.scenarios), run, Options(o));
}

bool RunCampaign(const Campaign& c, long first, const RunOptions& o, const std::function<void(const Row&)>& sink) {
  eval::EvaluateOptions eo = Options(o);
  eo.first = first;
  eo.keep = false;
  eo.sink = sink;
  return eval::Evaluate(c.entries, eval::ScenariosOf(c.scenarios), eo).received;
}

std::vector<std::string> ScenarioParameterNames() {
  return {"current_speed", "current_beta_deg", "nominal_factor", "x0", "y0", "z0"};
}

std::vector<double> ScenarioParameters(const Scenario& s) {
  return {s.current.speed,
          s.current.beta_deg,
          s.nominal.explicit_vehicle ? std::numeric_limits<double>::quiet_NaN() : s.nominal.factor,
          s.initial.position.x(),
          s.initial.position.y(),
          s.initial.position.z()};
}

namespace {

std::string Header() {
  std::string h = "run,scenario,entry,outcome,t_end";
  for (const std::string& p : ScenarioParameterNames()) h += "," + p;
  for (const MetricInfo& m : MetricTable()) h += "," + std::string(m.name);
  return h;
}

}  // namespace

std::string RowsPreamble(const Campaign& c) {
  return "# auvtune campaign " + c.name + " " + io::Fnv1aHex(c.text) + "\n" + Header() + "\n";
}

std::string FormatRow(const Campaign& c, const Row& r) {
  std::string s = std::to_string(r.run) + "," + std::to_string(r.scenario_index) + "," +
                  c.entries[static_cast<std::size_t>(r.entry)].label + "," + OutcomeName(r.outcome) + "," +
                  FormatNumber(r.t_end);
  for (double p : ScenarioParameters(c.scenarios[static_cast<std::size_t>(r.scenario_index)].scenario)) {
    s += "," + FormatNumber(p);
  }
  for (const MetricInfo& m : MetricTable()) s += "," + FormatNumber(m.Of(r.metrics));
  return s + "\n";
}

std::vector<Row> ReadRows(const Campaign& c, const std::string& path, std::size_t* valid_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open the rows file to resume");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseRows(c, ss.str(), path, valid_bytes);
}

std::vector<Row> ParseRows(const Campaign& c,
                           const std::string& text,
                           const std::string& path,
                           std::size_t* valid_bytes) {
  const std::string preamble = RowsPreamble(c);
  if (text.compare(0, preamble.size(), preamble) != 0) {
    throw ConfigError(path,
                      "line 1",
                      text.substr(0, std::min<std::size_t>(text.find('\n'), 80)),
                      "is not the rows file of this campaign (its name, text hash and columns differ): remove it "
                      "or run without --resume");
  }
  std::vector<Row> rows;
  std::size_t pos = preamble.size();
  const std::size_t n_cols = 5 + ScenarioParameterNames().size() + MetricTable().size();
  while (true) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // a line cut short: not a row
    const std::string line = text.substr(pos, end - pos);
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    const std::string where = "line " + std::to_string(rows.size() + 3);
    const long run = static_cast<long>(rows.size());
    if (cells.size() != n_cols || cells[0] != std::to_string(run) || run >= c.runs()) {
      throw ConfigError(path, where, line.substr(0, 80), "must be row " + std::to_string(run) + " of this campaign");
    }
    Row r = Indices(c, run);
    const bool known = ParseOutcome(cells[3], &r.outcome);
    char* stop = nullptr;
    r.t_end = std::strtod(cells[4].c_str(), &stop);
    bool numbers = known && stop && *stop == '\0';
    std::size_t k = 5 + ScenarioParameterNames().size();
    for (const MetricInfo& m : MetricTable()) {
      r.metrics.*m.member = std::strtod(cells[k].c_str(), &stop);
      numbers = numbers && stop && *stop == '\0' && !cells[k].empty();
      ++k;
    }
    if (!numbers || cells[2] != c.entries[static_cast<std::size_t>(r.entry)].label ||
        cells[1] != std::to_string(r.scenario_index)) {
      throw ConfigError(path, where, line.substr(0, 80), "must be row " + std::to_string(run) + " of this campaign");
    }
    rows.push_back(r);
    pos = end + 1;
  }
  *valid_bytes = pos;
  return rows;
}

}  // namespace auv::campaign
