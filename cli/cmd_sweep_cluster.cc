// Sweeps on a Slurm cluster, as job arrays: `ringtire sweep-plan` writes the array job (one task
// per shard, each `ringtire sweep SPEC --output OUT.h5 --shard slurm`), the merge job that runs
// after all tasks succeed (--dependency=afterok) and a submit script; `ringtire sweep-status`
// reports the shards' progress from their files and checkpoints while the job runs.
//
//   ringtire sweep-plan sweeps/examples/lhs_stiffness_doe.toml --tasks 8 --output run1
//   bash run1/submit.sh
//   ringtire sweep-status run1
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "cli/common.h"
#include "ringtire/version.h"
#include "sweeps/files.h"
#include <ringtire/sweep/engine.h>
#include <ringtire/table.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

namespace fs = std::filesystem;
using namespace ringtire::sweeps;

std::string fmt(double v) { return output::number_text(v, 4); }

constexpr const char* kPlanFormat = "ringtire-sweep-plan 1";
constexpr int kMaxTasks = 100000;
/// The time limit of a task: the calibrated estimate times the safety factor, plus the start-up
/// (reading the spec, building the plan, opening the HDF5 file), and at least kMinTaskTime_s.
constexpr double kStartupAllowance_s = 60.0;
constexpr double kMinTaskTime_s = 300.0;

/// "'it''s'": a word for a POSIX shell, in single quotes.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Slurm's --time D-HH:MM:SS, rounded up to whole minutes.
std::string slurm_time(double seconds) {
  const long long minutes = static_cast<long long>(std::ceil(seconds / 60.0));
  const long long d = minutes / 1440, h = (minutes / 60) % 24, m = minutes % 60;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld-%02lld:%02lld:00", d, h, m);
  return buf;
}

/// Points of shard k of n: the chunk range [k C/n, (k+1) C/n) of Plan's decomposition.
std::size_t shard_points(const Plan& any_shard, std::size_t k, std::size_t n) {
  const std::size_t c = any_shard.total_chunks();
  return any_shard.chunk_first_point((k + 1) * c / n) - any_shard.chunk_first_point(k * c / n);
}

SweepSpec read_spec(const std::string& path) {
  return parse_sweep_spec(read_text_file(path, "sweep specification"), path);
}

int run_sweep_plan(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  // clang-format off
  desc.add_options()
      ("help,h", "show this help")
      ("spec", po::value<std::string>(), "sweep specification (TOML, see docs/sweeps.md)")
      ("tasks", po::value<int>(), "number of array tasks N, one shard each, [1, 100000]")
      ("output,o", po::value<std::string>(), "folder for the job scripts, shards, logs and result")
      ("name", po::value<std::string>(), "name of the result NAME.h5 and of the jobs (default: the "
       "spec's file name)")
      ("threads", po::value<int>()->default_value(2), "OpenMP threads (CPUs) per task, [1, 1024]")
      ("time-factor", po::value<double>()->default_value(2.0), "the task time limit is the "
       "calibrated estimate times this factor [-], [1, 100]")
      ("partition", po::value<std::string>(), "Slurm partition (#SBATCH --partition)")
      ("account", po::value<std::string>(), "Slurm account (#SBATCH --account)")
      ("max-points", po::value<long long>(), "largest design accepted, as for ringtire sweep");
  // clang-format on
  po::positional_options_description pos;
  pos.add("spec", 1);
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm,
          "usage: ringtire sweep-plan SPEC.toml --tasks N --output DIR [--threads T] [--name NAME]",
          "Writes a Slurm job array for the sweep: DIR/array.sbatch (N tasks, each\n"
          "`ringtire sweep SPEC --output DIR/NAME.h5 --shard slurm`, resumable when requeued),\n"
          "DIR/merge.sbatch (sweep-merge into DIR/NAME.h5), DIR/submit.sh (submits both, the\n"
          "merge with --dependency=afterok on the array) and DIR/plan.json. The task time limit\n"
          "comes from a calibration run of the first chunk on one thread. Follow the job with\n"
          "`ringtire sweep-status DIR`.\n\n"
          "Examples:\n"
          "  ringtire sweep-plan sweeps/examples/lhs_stiffness_doe.toml --tasks 8 --output run1\n"
          "  bash run1/submit.sh && ringtire sweep-status run1\n",
          &pos)) {
    return 0;
  }
  if (!vm.count("spec")) throw InputError("the sweep specification SPEC.toml is missing");
  if (!vm.count("tasks")) throw InputError("--tasks N is required: the number of array tasks");
  if (!vm.count("output")) throw InputError("--output DIR is required: the folder of the job");
  const int tasks = vm["tasks"].as<int>();
  if (tasks < 1 || tasks > kMaxTasks) {
    throw InputError("--tasks " + std::to_string(tasks) + " is out of range: allowed [1, " +
                     std::to_string(kMaxTasks) + "] tasks");
  }
  const int threads = vm["threads"].as<int>();
  if (threads < 1 || threads > 1024) {
    throw InputError("--threads " + std::to_string(threads) +
                     " is out of range: allowed [1, 1024] threads per task");
  }
  const double factor = vm["time-factor"].as<double>();
  if (!(factor >= 1.0 && factor <= 100.0)) {
    throw InputError("--time-factor " + fmt(factor) + " is out of range: allowed [1, 100]");
  }
  const std::string spec_path = fs::absolute(vm["spec"].as<std::string>()).lexically_normal();
  SweepSpec spec = read_spec(spec_path);
  if (vm.count("max-points")) {
    const long long m = vm["max-points"].as<long long>();
    if (m < 1 || static_cast<unsigned long long>(m) > kMaxDesignPoints) {
      throw InputError("--max-points " + std::to_string(m) + " is out of range: allowed [1, " +
                       std::to_string(kMaxDesignPoints) + "] points");
    }
    spec.max_points = static_cast<std::size_t>(m);
  }
  if (spec.output.format == "uff58") {
    throw InputError(
        "'" + spec_path +
        "' writes UFF ([output] format = \"uff58\"): a sharded sweep writes HDF5 shards "
        "that sweep-merge combines");
  }
  const std::string name =
      vm.count("name") ? vm["name"].as<std::string>() : fs::path(spec_path).stem().string();
  if (name.empty() || name.find_first_of("/ \t\n'\"$`\\") != std::string::npos) {
    throw InputError("--name '" + name +
                     "' must be a plain file name (no slash, space, quote or backslash)");
  }
  const fs::path dir = fs::absolute(vm["output"].as<std::string>()).lexically_normal();
  if (fs::exists(dir / "plan.json")) {
    throw InputError("--output '" + dir.string() +
                     "' already holds a job (plan.json): follow it with ringtire sweep-status, or "
                     "choose a new folder");
  }
  fs::create_directories(dir / "logs");
  files::check_writable_location((dir / "plan.json").string(), "--output");

  const std::size_t n = static_cast<std::size_t>(tasks);
  const std::string version = std::string(kVersion) + " " + kGitCommit;
  {
    const Plan whole(spec, Shard{}, version);
    if (whole.total_chunks() < n) {
      throw InputError("--tasks " + std::to_string(tasks) + " is more than the sweep's " +
                       std::to_string(whole.total_chunks()) + " chunks (" +
                       std::to_string(whole.design().size()) + " points of " +
                       std::to_string(whole.chunk_points()) +
                       " per chunk): some tasks would be empty; allowed [1, " +
                       std::to_string(whole.total_chunks()) +
                       "] (or a smaller design.chunk_points)");
    }
  }
  const Plan plan(spec, Shard{0, n}, version);
  const std::string result = (dir / (name + ".h5")).string();
  std::vector<std::string> shard_files;
  std::size_t largest = 0;
  for (std::size_t k = 0; k < n; ++k) {
    shard_files.push_back(shard_file_path(result, Shard{k, n}));
    largest = std::max(largest, shard_points(plan, k, n));
  }
  std::cerr << "ringtire sweep-plan: calibrating on the first chunk (" << plan.chunk_size(0)
            << " points, 1 thread) ...\n";
  const double spp = measure_seconds_per_point(plan);
  const double estimate_s = spp * static_cast<double>(largest) / threads;
  const double limit_s = std::max(kMinTaskTime_s, factor * estimate_s + kStartupAllowance_s);
  const std::string exe = fs::read_symlink("/proc/self/exe").string();

  std::ostringstream head;
  head << "#!/bin/bash\n"
       << "# " << invocation() << "\n# ringtire " << kVersion << " (" << kGitCommit << ")\n";
  auto sbatch_common = [&](std::ostream& os) {
    if (vm.count("partition"))
      os << "#SBATCH --partition=" << vm["partition"].as<std::string>() << "\n";
    if (vm.count("account")) os << "#SBATCH --account=" << vm["account"].as<std::string>() << "\n";
  };
  std::ostringstream array;
  array << head.str() << "#SBATCH --job-name=" << name << "\n"
        << "#SBATCH --array=0-" << n - 1 << "\n"
        << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" << threads << "\n"
        << "#SBATCH --time=" << slurm_time(limit_s) << "\n"
        << "#SBATCH --output=" << (dir / "logs" / "task-%a.log").string() << "\n"
        << "#SBATCH --open-mode=append\n#SBATCH --requeue\n";
  sbatch_common(array);
  array << "# " << n << " shards of " << plan.design().size() << " points; the largest has "
        << largest << " points: " << fmt(estimate_s) << " s at the calibrated " << spp * 1e3
        << " ms per point and thread, limit x" << fmt(factor) << " + " << kStartupAllowance_s
        << " s\n"
        << "# A requeued or resubmitted task continues its shard from the checkpoint.\n"
        << "set -euo pipefail\n"
        << "exec " << shell_quote(exe) << " sweep " << shell_quote(spec_path) << " --output "
        << shell_quote(result) << " --shard slurm:" << n << " --threads " << threads
        << " --quiet\n";
  std::ostringstream merge;
  merge << head.str() << "#SBATCH --job-name=" << name << "-merge\n"
        << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --output=" << (dir / "logs" / "merge.log").string() << "\n";
  sbatch_common(merge);
  merge << "set -euo pipefail\nexec " << shell_quote(exe) << " sweep-merge --output "
        << shell_quote(result);
  for (const auto& f : shard_files) merge << " \\\n  " << shell_quote(f);
  merge << "\n";
  std::ostringstream submit;
  submit << head.str() << "# Submits the array and the merge that runs when every task succeeded.\n"
         << "set -euo pipefail\ncd " << shell_quote(dir.string()) << "\n"
         << "array=$(sbatch --parsable array.sbatch)\narray=${array%%;*}\n"
         << "merge=$(sbatch --parsable --dependency=afterok:\"$array\" merge.sbatch)\n"
         << "merge=${merge%%;*}\n"
         << "echo \"array job $array (" << n << " tasks), merge job $merge -> " << result << "\"\n"
         << "echo \"follow with: " << exe << " sweep-status " << dir.string() << "\"\n";

  nlohmann::json j;
  j["format"] = kPlanFormat;
  j["spec"] = spec_path;
  j["result"] = result;
  j["tasks"] = n;
  j["threads_per_task"] = threads;
  j["shards"] = shard_files;
  j["points"] = plan.design().size();
  j["chunks"] = plan.total_chunks();
  j["calibration"] = {{"seconds_per_point_one_thread", spp},
                      {"points", plan.chunk_size(0)},
                      {"largest_shard_points", largest},
                      {"estimated_task_s", estimate_s},
                      {"time_factor", factor},
                      {"task_time_limit_s", limit_s}};
  j["ringtire"] = {{"executable", exe}, {"version", kVersion}, {"commit", kGitCommit}};
  j["command"] = invocation();
  files::write_file_atomically((dir / "array.sbatch").string(), array.str(), "the array job");
  files::write_file_atomically((dir / "merge.sbatch").string(), merge.str(), "the merge job");
  files::write_file_atomically((dir / "submit.sh").string(), submit.str(), "the submit script");
  fs::permissions(dir / "submit.sh", fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add);
  // plan.json last: a folder with plan.json is a complete job
  files::write_file_atomically((dir / "plan.json").string(), j.dump(2) + "\n", "the job plan");
  std::cout << "sweep " << spec_path << ": " << plan.design().size() << " points in "
            << plan.total_chunks() << " chunks -> " << n << " array tasks of up to " << largest
            << " points\n"
            << "  calibration         " << spp * 1e3 << " ms per point (1 thread, "
            << plan.chunk_size(0) << " points)\n"
            << "  estimated per task  " << fmt(estimate_s) << " s on " << threads
            << " threads; time limit " << slurm_time(limit_s) << " (x" << fmt(factor) << " + "
            << kStartupAllowance_s << " s)\n"
            << "  job scripts         " << (dir / "array.sbatch").string() << ", "
            << (dir / "merge.sbatch").string() << "\n"
            << "  submit with         bash " << (dir / "submit.sh").string() << "\n"
            << "  result              " << result << "\n";
  return 0;
}

nlohmann::json read_plan(const fs::path& dir) {
  const fs::path p = dir / "plan.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(p.string(), "job plan"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + p.string() + "' is not a job plan of ringtire sweep-plan: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kPlanFormat || !j.contains("spec") ||
      !j.contains("shards") || !j.contains("result")) {
    throw InputError("'" + p.string() + "' is not a job plan of ringtire sweep-plan (format '" +
                     std::string(kPlanFormat) + "')");
  }
  return j;
}

int run_sweep_status(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")("dir", po::value<std::string>(),
                                                 "the folder of ringtire sweep-plan --output DIR");
  po::positional_options_description pos;
  pos.add("dir", 1);
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm, "usage: ringtire sweep-status DIR",
          "Progress of a sweep job of ringtire sweep-plan, from its shard files and checkpoints:\n"
          "per task done / running / stopped (failed, cancelled or waiting to be requeued) /\n"
          "waiting, the points done and remaining, and an ETA from the running tasks' rates.\n"
          "Exit status 0 when the merged result exists, 4 while it does not.\n",
          &pos)) {
    return 0;
  }
  if (!vm.count("dir")) throw InputError("the job folder DIR is missing");
  const fs::path dir = vm["dir"].as<std::string>();
  const nlohmann::json j = read_plan(dir);
  const std::string spec_path = j["spec"].get<std::string>();
  const auto shards = j["shards"].get<std::vector<std::string>>();
  const std::string result = j["result"].get<std::string>();
  const double task_estimate_s = j["calibration"].value("estimated_task_s", NAN);
  const std::size_t n = shards.size();
  SweepSpec spec = read_spec(spec_path);
  spec.max_points = kMaxDesignPoints;
  const std::string version = std::string(kVersion) + " " + kGitCommit;
  const Plan plan0(spec, Shard{0, n}, version);
  const std::int64_t now = static_cast<std::int64_t>(std::time(nullptr));

  std::size_t done_points = 0, total_points = 0, done_tasks = 0, running = 0, waiting = 0;
  std::vector<std::size_t> stopped;
  double eta_s = 0.0;
  std::ostringstream table;
  table << "  task  state      points done / total\n";
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t pts = shard_points(plan0, k, n);
    total_points += pts;
    const std::string journal = shards[k] + ".partial";
    std::string state, note;
    std::size_t done = 0;
    if (fs::exists(journal)) {
      const Plan plan(spec, Shard{k, n}, version);
      const Journal::State st = Journal::inspect(journal, plan);
      if (!st.matches) {
        state = "stopped";
        note = "checkpoint " + journal + ": " + st.mismatch;
        stopped.push_back(k);
      } else {
        done = st.points_done;
        if (const long pid = Journal::lock_holder(journal)) {
          state = "running";
          ++running;
          const double elapsed =
              static_cast<double>(std::max<std::int64_t>(1, now - st.start_time_s));
          const double rate = static_cast<double>(done) / elapsed;
          const double left = rate > 0.0 ? static_cast<double>(pts - done) / rate : INFINITY;
          eta_s = std::max(eta_s, left);
          note = "pid " + std::to_string(pid) + ", " + fmt(rate) + " points/s, " +
                 human_seconds(left) + " left";
        } else {
          state = "stopped";
          note = "not running: failed, cancelled or waiting to be requeued; last change " +
                 iso_time_utc(st.modified_time_s);
          stopped.push_back(k);
        }
      }
    } else if (fs::exists(shards[k])) {
      state = "done";
      done = pts;
      ++done_tasks;
    } else {
      state = "waiting";
      ++waiting;
    }
    done_points += done;
    table << "  " << std::setw(4) << k << "  " << std::left << std::setw(9) << state << std::right
          << "  " << std::setw(10) << done << " / " << pts << (note.empty() ? "" : "  " + note)
          << "\n";
  }
  const bool merged = fs::exists(result) && !fs::exists(Hdf5Writer::store_path(result));
  std::cout << "sweep job " << fs::absolute(dir).lexically_normal().string() << ": " << spec_path
            << "\n"
            << table.str() << "  points              " << done_points << " done, "
            << total_points - done_points << " remaining of " << total_points << " ("
            << fmt(total_points ? 100.0 * done_points / total_points : 100.0) << " %)\n"
            << "  tasks               " << done_tasks << " done, " << running << " running, "
            << stopped.size() << " stopped, " << waiting << " waiting of " << n << "\n";
  if (!stopped.empty()) {
    std::cout << "  stopped tasks       ";
    for (std::size_t i = 0; i < stopped.size(); ++i) std::cout << (i ? "," : "") << stopped[i];
    std::cout << "\n  resubmit with       sbatch --array=";
    for (std::size_t i = 0; i < stopped.size(); ++i) std::cout << (i ? "," : "") << stopped[i];
    std::cout << " " << (dir / "array.sbatch").string()
              << " (each continues from its checkpoint; then the merge job, merge.sbatch)\n";
  }
  if (merged) {
    std::cout << "  result              " << result << " (merged)\n";
  } else if (done_tasks == n) {
    std::cout << "  result              not merged yet: the merge job runs sweep-merge into "
              << result << "\n";
  } else {
    std::cout << "  ETA                 ";
    if (running > 0) std::cout << human_seconds(eta_s) << " for the running tasks (their rates)";
    if (waiting > 0 || !stopped.empty()) {
      std::cout << (running > 0 ? "; " : "") << waiting + stopped.size()
                << " tasks not running, about " << fmt(task_estimate_s)
                << " s each once started (calibration)";
    }
    std::cout << "\n";
  }
  return merged ? 0 : 4;
}

const CommandRegistrar reg_plan{
    {"sweep-plan", "write a Slurm job array (and merge job) for a sweep", &run_sweep_plan}};
const CommandRegistrar reg_status{
    {"sweep-status", "progress of a sweep job of sweep-plan: shards done, running, failed, ETA",
     &run_sweep_status}};

}  // namespace
}  // namespace ringtire::cli
