// Subcommand registration for the aclight CLI. Each subcommand lives in its own file and
// registers itself with a static CommandRegistrar:
//
//   static aclight::cli::CommandRegistrar reg{"info", "container header, counts, tree depth",
//     [](CLI::App& app) -> aclight::cli::Runner {
//       auto path = std::make_shared<std::string>();
//       app.add_option("DAT", *path, "dat file")->required();
//       return [path] { ...; return 0; };
//     }};
//
// Exit codes: 0 success, 1 a runtime error (bad data, missing file), 2 bad usage.
// With --json a subcommand prints exactly one JSON object on stdout; errors go to stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "aclight/result.hpp"

// Each subcommand file keeps its own names (Args, run, reg, ...) in `inline namespace
// ACLIGHT_FILE_LOCAL`: the anonymous namespace, or in the unity build (tools/aclight/
// CMakeLists.txt) a namespace unique to the file, so that several files can share one
// translation unit (inline, so the file's later code sees the names as it would an anonymous
// namespace's). CLI11 is header-only and emits its code into every file that includes it;
// compiling the subcommands in a few batches instead of one by one saves most of the CLI's
// build time.
#ifdef ACLIGHT_UNITY_ID
#define ACLIGHT_FILE_LOCAL ACLIGHT_UNITY_ID
#else
#define ACLIGHT_FILE_LOCAL
#endif

namespace aclight::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct CommandSpec {
  std::string name;
  std::string help;
  Setup setup;
};

std::vector<CommandSpec>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string help, Setup setup) {
    command_registry().push_back({std::move(name), std::move(help), std::move(setup)});
  }
};

// Prints "aclight: <message>" to stderr and returns exit code 1.
int fail(const Error& error);
int fail(const std::string& message);

}  // namespace aclight::cli
