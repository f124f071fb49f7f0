// `ringtire sweep-merge --output OUT.h5 SHARD0.h5 SHARD1.h5 ...`: combines the HDF5 files of
// `ringtire sweep --shard K/N` into one file with the same datasets as an unsharded run.
#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "cli/common.h"
#include "sweeps/files.h"
#include <ringtire/sweep/output.h>

namespace ringtire::cli {
namespace {

int run_sweep_merge(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  desc.add_options()
      ("help,h", "show this help")
      ("output,o", po::value<std::string>(), "merged HDF5 file")
      ("shards", po::value<std::vector<std::string>>(), "the shard files (any order)");
  po::positional_options_description pos;
  pos.add("shards", -1);
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm,
                          "usage: ringtire sweep-merge --output OUT.h5 SHARD.h5...", "", &pos)) {
    return 0;
  }
  if (!vm.count("output")) throw InputError("--output OUT.h5 is required");
  if (!vm.count("shards")) throw InputError("no shard files given");
  const auto shards = vm["shards"].as<std::vector<std::string>>();
  const std::string out_arg = vm["output"].as<std::string>();
  const std::string ext = std::filesystem::path(out_arg).extension().string();
  if (ext != ".h5" && ext != ".hdf5") {
    throw InputError("--output '" + out_arg + "' must end in .h5 or .hdf5: sweep-merge writes HDF5");
  }
  const std::string out = files::resolve_output(out_arg, "--output", false).path;
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const auto& s : shards) inputs.emplace_back("shard file", s);
  files::require_not_an_input(out, "--output", inputs);
  files::check_writable_location(out, "--output");
  sweeps::merge_hdf5(shards, out, invocation());
  std::cerr << "ringtire sweep-merge: " << shards.size() << " shards -> " << out << "\n";
  return 0;
}

const CommandRegistrar reg{{"sweep-merge", "combine the HDF5 shards of a sweep into one file",
                            &run_sweep_merge}};

}  // namespace
}  // namespace ringtire::cli
