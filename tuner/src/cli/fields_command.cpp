// `auvtune fields`: the reference of every configuration field, as Markdown.

#include <iostream>

#include "auv/config_io.hpp"
#include "cli/command.hpp"

namespace auv::cli {

Command AddFieldsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("fields", "Print the reference of every configuration field (Markdown)");
  return {cmd, [] {
            std::cout << FieldReferenceMarkdown();
            return 0;
          }};
}

}  // namespace auv::cli
