// `ringtire version`: version and commit, for scripts that record provenance.
#include <iostream>

#include "cli/command.h"
#include "ringtire/version.h"
#include <ringtire/params.h>

namespace ringtire::cli {
namespace {
int run_version(const std::vector<std::string>& args) {
  if (!args.empty()) {
    throw InputError("unexpected argument '" + args.front() + "' (version takes no arguments)");
  }
  std::cout << "ringtire " << kVersion << " (" << kGitCommit << ")\n";
  return 0;
}
const CommandRegistrar reg{{"version", "print the version and commit", &run_version}};
}  // namespace
}  // namespace ringtire::cli
