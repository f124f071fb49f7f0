#pragma once
// Subcommand registry of the ringtire executable. Each cmd_*.cc defines its command and registers
// it with a file-scope `const CommandRegistrar reg{...};`, so main.cc never lists commands.

#include <string>
#include <vector>

namespace ringtire::cli {

struct Command {
  const char* name;     ///< e.g. "modes"
  const char* summary;  ///< one line for `ringtire --help`
  /// Runs the command on its arguments (argv after the command name). Returns the exit code;
  /// throws InputError or boost::program_options::error for bad input (exit code 2).
  int (*run)(const std::vector<std::string>& args);
};

std::vector<Command>& command_registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command c) { command_registry().push_back(c); }
};

/// The full command line as typed, for provenance.
const std::string& invocation();
void set_invocation(std::string s);

}  // namespace ringtire::cli
