#pragma once
/// @file campaign_report.hpp
/// What `auvtune campaign` writes from a finished campaign: the summary report (kind "campaign"),
/// its Markdown, and the figures: the empirical distribution (ECDF) of each summarised metric per
/// entry, and each metric against the scenario parameters that vary.

#include <string>

#include "auv/campaign/summary.hpp"
#include "auv/io/json.hpp"
#include "auv/report/figures.hpp"

namespace auv::report {

io::Json CampaignJson(const campaign::Campaign& c, const campaign::CampaignSummary& s, double wall_time_s, int workers);
std::string CampaignMarkdown(const campaign::Campaign& c, const campaign::CampaignSummary& s);
FigureSet CampaignFigures(const campaign::Campaign& c,
                          const std::vector<campaign::Row>& rows,
                          const FigureOptions& options);

}  // namespace auv::report
