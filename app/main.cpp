// auvtune: tune, compare and benchmark trajectory-tracking controllers for torpedo AUVs.
//
// Each subcommand lives in commands/<name>_command.cpp; this file only registers them and maps
// exceptions to exit codes (see commands/command.hpp).

#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "auv/fields.hpp"
#include "auv/io/files.hpp"
#include "auv/version.hpp"
#include "cluster.hpp"
#include "commands/command.hpp"

int main(int argc, char** argv) {
  using namespace auv::app;
  const ClusterSession cluster_session(&argc, &argv);  // MPI, when mpirun launched this process
  const bool root = ThisCluster().root();
  CLI::App app{
      "auvtune: tune, compare and benchmark trajectory-tracking controllers for underactuated "
      "torpedo AUVs (Zhang et al., JMSE 2024, 12, 1643)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("auvtune ") + AUVTUNE_VERSION);

  const std::vector<Command> commands = {
      AddRunCommand(app),
      AddCompareCommand(app),
      AddTuneCommand(app),
      AddPlotCommand(app),
      AddFieldsCommand(app),
      AddExciteCommand(app),
      AddFitCommand(app),
      AddCheckCommand(app),
      AddBenchCommand(app),
      AddRescaleCommand(app),
      AddCampaignCommand(app),
      AddEvaluateCommand(app),
  };

  // an unknown subcommand says so (CLI11 would call it an unexpected argument)
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const Command& c : commands) {
      known = known || c.app->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      std::cerr << "auvtune: error: unknown subcommand \"" << argv[1] << "\" (the subcommands: " << names << ")\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // one line naming the flag, like every other bad input
    std::cerr << "auvtune: error: " << e.what() << " (auvtune " << (argc > 1 ? argv[1] : "")
              << " --help lists the options)\n";
    return kExitBadInput;
  }

  // an interrupted command removes its temporary files (outputs not yet renamed into place)
  auv::io::RemoveTemporariesOnSignal();
  // every rank of an MPI job reads the same inputs: only rank 0 reports what is wrong with them
  try {
    for (const Command& c : commands) {
      if (!Selected(c.app)) continue;
      const bool spreads = c.app->get_name() == "campaign" || c.app->get_name() == "tune";
      if (ThisCluster().size > 1 && !spreads) {
        // the other commands run on rank 0 alone
        if (!root) return 0;
        std::cerr << "auvtune: warning: " << c.app->get_name() << " runs on rank 0 alone (of " << ThisCluster().size
                  << "); only campaign and tune spread over the ranks\n";
      }
      return c.run();
    }
  } catch (const auv::ConfigError& e) {
    if (root) std::cerr << "auvtune: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    if (root) std::cerr << "auvtune: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return 0;
}
