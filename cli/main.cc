// ringtire: in-plane dynamics of tires with the flexible-ring model of Gong (1993).
//
//   ringtire modes --speed 0,50,100 --n-max 4     natural frequencies (Ch. 3)
//   ringtire estimate --measured "0:69,5:186,6:216" --preset pirelli-heavy   (Ch. 8)
//   ringtire COMMAND --help                       options of one command, with units

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <boost/program_options/errors.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/common.h"
#include "ringtire/version.h"
#include <ringtire/params.h>
#include <ringtire/sweep/output.h>
#include "sweeps/files.h"

namespace ringtire::cli {

std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}

namespace {
std::string& invocation_storage() {
  static std::string s;
  return s;
}

void print_usage(std::ostream& os) {
  os << "ringtire " << kVersion << " (" << kGitCommit << ")\n"
     << "In-plane dynamics of tires: the flexible-ring model of S. Gong, \"A Study of In-Plane\n"
     << "Dynamics of Tires\", TU Delft, 1993. SI units; frequencies in rad/s and Hz.\n\n"
     << "usage: ringtire COMMAND [options]     (ringtire COMMAND --help for its options)\n\n"
     << "commands:\n";
  auto cmds = command_registry();
  std::sort(cmds.begin(), cmds.end(),
            [](const Command& a, const Command& b) { return std::string(a.name) < b.name; });
  for (const auto& c : cmds) {
    std::string name = c.name;
    name.resize(std::max<std::size_t>(name.size() + 2, 14), ' ');
    os << "  " << name << c.summary << "\n";
  }
}
}  // namespace

const std::string& invocation() { return invocation_storage(); }
void set_invocation(std::string s) { invocation_storage() = std::move(s); }

}  // namespace ringtire::cli

namespace {
int run_main(int argc, char** argv) {
  using namespace ringtire::cli;
  std::string line = "ringtire";
  for (int i = 1; i < argc; ++i) {
    line += ' ';
    line += argv[i];
  }
  set_invocation(line);
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk,
  // instead of killing the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);

  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "help") {
    // Without a command the usage is an error message (standard error, exit 2); asked for, it is
    // the output (standard output, exit 0).
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  if (name == "--version") {
    std::cout << "ringtire " << ringtire::kVersion << " (" << ringtire::kGitCommit << ")\n";
    return std::fflush(stdout) == 0 ? 0 : 1;
  }
  const auto& cmds = command_registry();
  const auto it = std::find_if(cmds.begin(), cmds.end(),
                               [&](const Command& c) { return name == c.name; });
  if (it == cmds.end()) {
    std::cerr << "ringtire: unknown command '" << name << "'\n\n";
    print_usage(std::cerr);
    return 2;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    const int code = it->run(args);
    ringtire::files::flush_stdout();  // a full disk or a closed pipe is a failure, not exit 0
    return code;
  } catch (const ringtire::InputError& e) {
    std::cerr << "ringtire " << name << ": error: " << cli_error_text(e) << "\n";
    return 2;
  } catch (const boost::program_options::error& e) {
    std::cerr << "ringtire " << name << ": error: " << e.what() << " (see ringtire " << name
              << " --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ringtire " << name << ": failed: " << e.what() << "\n";
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  const int code = run_main(argc, argv);
  if (ringtire::sweeps::hdf5_files_abandoned()) {
    // An HDF5 file abandoned after a failed write (a full disk) would crash libhdf5's teardown at
    // exit: end without it, once the standard streams are out.
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(code);
  }
  return code;
}
