// The aclight command-line program: one binary, one file per subcommand (docs/architecture.md
// "Areas"). Uses only the public API. Exit codes (command.hpp, docs/cli.md): 0 success, 1 bad
// data, 2 bad usage.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aclight/spelling.hpp"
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

namespace {

// The candidate nearest to `word` when it is within a third of the word's length (at least 1).
std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& names) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const std::string& n : names) {
    const std::size_t d = aclight::edit_distance(word, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best;
}

// The options a (sub)command takes: its own and those of its option groups.
void option_names(const CLI::App& app, std::vector<std::string>& out) {
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& l : o->get_lnames()) out.push_back("--" + l);
    for (const std::string& s : o->get_snames()) out.push_back("-" + s);
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (dynamic_cast<const CLI::Option_group*>(sub) != nullptr) option_names(*sub, out);
  }
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> out;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (dynamic_cast<const CLI::Option_group*>(sub) == nullptr) out.push_back(sub->get_name());
  }
  return out;
}

// Looks like an option to CLI11: "--x..." or "-x..." where x is not a digit (a negative number is
// a value, as CLI11 reads it).
bool is_option_token(const std::string& t) {
  if (t.size() < 2 || t[0] != '-') return false;
  if (t[1] == '-') return t.size() > 2;
  return !(t[1] >= '0' && t[1] <= '9') && t[1] != '.';
}

// Names what CLI11 would report vaguely ("A subcommand is required", a missing required option
// instead of the mistyped one): an unknown subcommand, or an option the chosen (sub)command does
// not take, with the nearest valid name. Empty when the command line is fine so far.
std::string unknown_word(CLI::App& app, int argc, char** argv) {
  CLI::App* cur = &app;
  std::string where = "aclight";
  for (int i = 1; i < argc; ++i) {
    const std::string tok = argv[i];
    if (tok == "--") break;
    if (is_option_token(tok)) {
      const std::string name = tok.substr(0, tok.find('='));
      std::vector<std::string> names;
      option_names(*cur, names);
      const bool known = std::find(names.begin(), names.end(), name) != names.end() ||
                         (name.size() > 2 && name[1] != '-' &&  // "-oFILE": short -o + value
                          std::find(names.begin(), names.end(), name.substr(0, 2)) != names.end());
      if (known) continue;
      std::string msg = where + ": unknown option '" + name + "'";
      std::vector<std::string> longs;
      for (const std::string& n : names) {
        if (n.rfind("--", 0) == 0) longs.push_back(n);
      }
      if (auto n = nearest(name, longs)) msg += " (did you mean " + *n + "?)";
      return msg + "; run '" + where + " --help' for the options";
    }
    const std::vector<std::string> subs = subcommand_names(*cur);
    if (std::find(subs.begin(), subs.end(), tok) != subs.end()) {
      cur = cur->get_subcommand(tok);
      where += " " + tok;
      continue;
    }
    if (cur == &app) {
      std::string msg = "aclight: unknown subcommand '" + tok + "'";
      if (auto n = nearest(tok, subs)) msg += " (did you mean '" + *n + "'?)";
      msg += "; the subcommands are:";
      for (const std::string& s : subs) msg += " " + s;
      return msg;
    }
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace aclight::cli;
  CLI::App app{"aclight: the retail Asheron's Call sky, time of day, fog and lighting, exactly"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("aclight ") + ACLIGHT_VERSION_STRING,
                       "print the aclight version and exit");
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, Runner>> commands;
  for (auto& spec : registry) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.help);
    commands.emplace_back(sub, spec.setup(*sub));
  }
  if (const std::string unknown = unknown_word(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown << "\n";
    return 2;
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
