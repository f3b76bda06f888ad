#include "auv/campaign/campaign_job.hpp"

#include <filesystem>
#include <set>

#include "auv/config_io.hpp"
#include "auv/io/field_io.hpp"
#include "auv/io/files.hpp"
#include "auv/io/json.hpp"

namespace auv::campaign {

namespace fs = std::filesystem;
using io::Location;

Campaign ParseCampaign(const std::string& text, const std::string& display_name, const std::string& base_dir_in) {
  const std::string base_dir = base_dir_in.empty() ? "." : base_dir_in;
  const io::Json doc = io::ParseJson(text, display_name);
  CampaignFile file;
  io::ReadStruct(doc, {display_name, ""}, &file);
  const Location root{display_name, ""};
  Campaign c;
  c.source = display_name;
  c.text = text;
  c.name = file.name;
  eval::CheckOutputStem(root.At("name"), c.name);
  c.description = file.description;
  c.scenarios = eval::ResolveScenarioSet(file.scenarios, root.At("scenarios"), base_dir);
  if (c.scenarios.empty()) throw root.At("scenarios").Error("{}", "is an empty scenario set");
  if (file.entries.empty()) throw root.At("entries").Error("[]", "must hold at least one entry");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < file.entries.size(); ++i) {
    const EntrySpec& e = file.entries[i];
    const Location at = root.At("entries").At(i);
    if (e.label.empty() || e.label.find_first_of(",\"\n\r ") != std::string::npos) {
      throw at.At("label").Error("\"" + e.label + "\"", "must be a non-empty name without commas, quotes or spaces");
    }
    if (!labels.insert(e.label).second) throw at.At("label").Error("\"" + e.label + "\"", "is used twice");
    Entry entry;
    entry.label = e.label;
    try {
      entry.controller = &FindControllerType(e.controller, "/controller");
    } catch (const ConfigError& err) {
      throw err.Within(display_name, at.path);
    }
    const std::string gains_path = e.gains.empty() ? "" : eval::ResolveReference(base_dir, e.gains);
    entry.gains_source = gains_path.empty() ? "defaults" : gains_path;
    try {
      std::unique_ptr<Gains> g = LoadGains(*entry.controller, gains_path);
      entry.gains = std::shared_ptr<const Gains>(std::move(g));
      MakeController(*entry.controller, entry.gains, c.scenarios.front().scenario);
    } catch (const ConfigError& err) {
      throw at.At("gains").Error("\"" + e.gains + "\"", std::string("cannot be loaded: ") + err.what());
    }
    c.entries.push_back(entry);
  }
  if (file.metrics.empty()) throw root.At("metrics").Error("[]", "must name at least one metric");
  for (std::size_t i = 0; i < file.metrics.size(); ++i) {
    const MetricInfo* m = FindMetric(file.metrics[i]);
    if (!m) throw root.At("metrics").At(i).Error("\"" + file.metrics[i] + "\"", "must be one of " + MetricNames());
    c.metrics.push_back(m);
  }
  c.bootstrap = file.statistics.Options();
  c.file = std::move(file);
  return c;
}

Campaign LoadCampaign(const std::string& path) {
  return ParseCampaign(io::ReadTextFile(path, "the campaign"), path, fs::path(path).parent_path().string());
}

std::string FieldReferenceMarkdown() {
  return io::FieldDocs("Campaigns (`auvtune campaign CAMPAIGN.json`, `configs/campaigns/*.json`)",
                       "Every entry (a labelled controller with its gains) runs on every scenario of the set. Paths "
                       "are relative to the campaign file.",
                       CampaignFile{});
}

}  // namespace auv::campaign
