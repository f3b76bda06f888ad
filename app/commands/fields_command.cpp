// `auvtune fields`: the reference of every configuration and job file field, as Markdown,
// generated from the field tables (configs/README.md holds it; a test checks they agree).

#include <iostream>

#include "auv/campaign/campaign_job.hpp"
#include "auv/config_io.hpp"
#include "auv/fitter/fit_io.hpp"
#include "auv/report/check.hpp"
#include "auv/tuner/checkpoint.hpp"
#include "auv/tuner/tune_job.hpp"
#include "commands/command.hpp"

namespace auv::app {

Command AddFieldsCommand(CLI::App& app) {
  Arguments args = AddSubcommand(app, "fields", "Print the reference of every configuration field (Markdown)");
  return {args.app(), [] {
            std::cout << FieldReferenceMarkdown() << tuner::FieldReferenceMarkdown()
                      << campaign::FieldReferenceMarkdown() << fitter::FieldReferenceMarkdown()
                      << report::ToleranceFieldReference() << tuner::CheckpointFieldReference();
            return 0;
          }};
}

}  // namespace auv::app
