// The aclight command-line program: one binary, one file per subcommand (docs/architecture.md
// "Areas"). Uses only the public API.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>

#include "command.hpp"

namespace aclight::cli {

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

int fail(const Error& error) {
  std::cerr << "aclight: " << error.message << "\n";
  return 1;
}

int fail(const std::string& message) {
  std::cerr << "aclight: " << message << "\n";
  return 1;
}

}  // namespace aclight::cli

int main(int argc, char** argv) {
  using namespace aclight::cli;
  CLI::App app{"aclight: the retail Asheron's Call sky, time of day, fog and lighting, exactly"};
  app.require_subcommand(1);
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, Runner>> commands;
  for (auto& spec : registry) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.help);
    commands.emplace_back(sub, spec.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    return fail(std::string(e.what()));
  }
  return 2;
}
