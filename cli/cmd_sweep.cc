// `ringtire sweep SPEC.toml --output OUT.h5|OUT.csv`: parameter sweeps and designs of experiments
// (sweeps/), checkpointed so that an interrupted or killed run resumes where it stopped.
//
//   ringtire sweep sweeps/examples/natural_frequencies_vs_EA.toml --output ea.h5
//   ringtire sweep SPEC.toml --output out.h5 --resume          after Ctrl-C or kill -9
//   ringtire sweep SPEC.toml --output part0.h5 --shard 0/4     one of four machines
//   ringtire sweep SPEC.toml --output out.h5 --dry-run         size and work only
//   ringtire sweep SPEC.toml --output out.uff      [output] format = "uff58": frf as UFF 58
//   mpirun -n 4 ringtire sweep SPEC.toml --output out.h5 --threads 2   rank 0 writes, 1..3 compute
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <iostream>
#include <omp.h>
#include <sstream>
#include <unistd.h>

#include "cli/analyze.h"
#include "cli/command.h"
#include "cli/common.h"
#include "cli/mpi_run.h"
#include "ringtire/version.h"
#include <ringtire/sweep/engine.h>
#include "sweeps/files.h"
#include <ringtire/sweep/analysis.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

using namespace ringtire::sweeps;

/// CSV is for small sweeps; larger ones go to HDF5.
constexpr std::size_t kMaxCsvRows = 1000000;

std::atomic<bool> g_stop{false};
/// Rank 0 of an MPI job: written by the signal handler itself, since mpirun, which stops every
/// rank with SIGTERM when one of them dies, kills rank 0 soon after and may stop forwarding its
/// output before an orderly message would come out.
std::string g_mpi_stop_note;
extern "C" void on_signal(int) {
  if (!g_stop.exchange(true) && !g_mpi_stop_note.empty()) {
    [[maybe_unused]] const ssize_t n =
        ::write(STDERR_FILENO, g_mpi_stop_note.data(), g_mpi_stop_note.size());
  }
}

/// Progress bar with rate and ETA on a terminal, a line every 10 s (and at the end) in a log.
class ProgressPrinter {
 public:
  ProgressPrinter(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}
  void operator()(const Progress& p) {
    if (quiet_) return;
    const double frac =
        p.points_total == 0 ? 1.0 : static_cast<double>(p.points_done) / p.points_total;
    const double rate = p.elapsed_s > 0 ? p.points_this_run / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? (p.points_total - p.points_done) / rate : INFINITY;
    const auto now = std::chrono::steady_clock::now();
    const bool done = p.points_done == p.points_total;
    if (tty_) {
      if (now - last_ < std::chrono::milliseconds(100) && !done) return;
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(frac * kWidth);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      std::fprintf(stderr, "\r[%s] %5.1f%%  %zu/%zu points  %.4g points/s  ETA %s   ",
                   bar.c_str(), 100.0 * frac, p.points_done, p.points_total, rate,
                   human_seconds(eta).c_str());
      if (done) std::fprintf(stderr, "\n");
    } else {
      if (now - last_ < std::chrono::seconds(10) && !done && p.points_this_run != 0) return;
      std::fprintf(stderr, "sweep: %.1f%% (%zu/%zu points, chunk %zu/%zu), %.4g points/s, ETA %s\n",
                   100.0 * frac, p.points_done, p.points_total, p.chunks_done, p.chunks_total,
                   rate, human_seconds(eta).c_str());
    }
    last_ = now;
  }

 private:
  bool quiet_;
  bool tty_;
  std::chrono::steady_clock::time_point last_{};
};

enum class OutKind { hdf5, csv, uff };

OutKind output_kind(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".h5" || ext == ".hdf5") return OutKind::hdf5;
  if (ext == ".csv") return OutKind::csv;
  if (ext == ".uff" || ext == ".unv") return OutKind::uff;
  throw InputError("--output '" + path +
                   "' must end in .h5 or .hdf5 (HDF5), .csv (CSV) or .uff/.unv (Universal File "
                   "Format 58, with [output] format = \"uff58\")");
}

int run_sweep(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")("spec", po::value<std::string>(),
                                                 "sweep specification (TOML, see docs/sweeps.md)")(
      "output,o", po::value<std::string>(),
      "output file: .h5/.hdf5 (HDF5), .csv, or .uff with [output] format = \"uff58\"")(
      "threads", po::value<int>(),
      "OpenMP threads (default: all cores; under mpirun: of each rank)")(
      "resume", "continue an interrupted run from its checkpoint OUTPUT.partial")(
      "shard", po::value<std::string>(),
      "compute only shard K/N of the chunks (0 <= K < N); 'slurm': the shard of this Slurm "
      "job-array task, K = SLURM_ARRAY_TASK_ID - _MIN of N = _MAX - _MIN + 1 tasks; 'slurm:N': "
      "K = SLURM_ARRAY_TASK_ID of N. Written to OUT.shard-K-of-N.h5, and resumed from its "
      "checkpoint when the task is started again")(
      "dry-run", "print the number of points, the estimated work and output size; compute nothing")(
      "quiet,q", "no progress output")(
      "max-points", po::value<long long>(),
      ("largest design accepted, in parameter points (default " +
       std::to_string(kDefaultMaxDesignPoints) + ", at most " + std::to_string(kMaxDesignPoints) +
       "); a larger design is refused before any work")
          .c_str())("stop-after-chunks", po::value<long long>(),
                    "testing aid: stop (resumably) after computing this many chunks (>= 1)");
  po::positional_options_description pos;
  pos.add("spec", 1);
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm,
                          "usage: ringtire sweep SPEC.toml --output OUT.h5 [--threads N] "
                          "[--resume] [--shard K/N] [--dry-run] [--quiet]",
                          "The checkpoint OUT.partial records every finished chunk (an HDF5 "
                          "output keeps their values in OUT.partial.data, the file that becomes "
                          "the output); after Ctrl-C or a kill, run the same command with "
                          "--resume.\nThe output file appears only when the sweep is complete."
                          "\nUnder mpirun -n K (K >= 2) rank 0 hands out the chunks to ranks "
                          "1..K-1, which compute them with --threads threads each, and writes "
                          "the output (the same bytes as one process); a killed job resumes "
                          "with --resume on any number of ranks (docs/cluster.md).",
                          &pos)) {
    return 0;
  }
  if (!vm.count("spec")) throw InputError("the sweep specification SPEC.toml is missing");
  if (!vm.count("output")) throw InputError("--output OUT.h5 (or OUT.csv) is required");
  const std::string spec_path = vm["spec"].as<std::string>();
  const std::string out_arg = vm["output"].as<std::string>();
  const OutKind kind = output_kind(out_arg);
  // The file that is written (a symbolic link is followed); a folder, device or FIFO is refused.
  const std::string shard_arg = vm.count("shard") ? vm["shard"].as<std::string>() : "";
  const bool slurm = shard_arg.rfind("slurm", 0) == 0;
  const Shard shard = shard_arg.empty() ? Shard{}
                      : slurm ? shard_from_slurm(&std::getenv, parse_slurm_shard(shard_arg))
                              : parse_shard(shard_arg);
  if (slurm && kind != OutKind::hdf5) {
    throw InputError(
        "--shard slurm needs HDF5 output (sweep-merge combines HDF5 shards): --output '" + out_arg +
        "'");
  }
  // Under --shard slurm every task of the array runs the same command: each writes its own file.
  const std::string out_path =
      files::resolve_output(slurm ? shard_file_path(out_arg, shard) : out_arg, "--output", false)
          .path;
  int threads = omp_get_max_threads();
  if (vm.count("threads")) {
    threads = vm["threads"].as<int>();
    if (threads < 1 || threads > 1024) {
      throw InputError("--threads " + std::to_string(threads) + " is out of range: allowed [1, 1024]");
    }
  }
  if (kind != OutKind::hdf5 && shard.count > 1) {
    throw InputError("--shard needs HDF5 output (sweep-merge combines HDF5 shards)");
  }
  const bool quiet = vm.count("quiet") != 0;
  std::size_t max_points = kDefaultMaxDesignPoints;
  if (vm.count("max-points")) {
    const long long m = vm["max-points"].as<long long>();
    if (m < 1 || static_cast<unsigned long long>(m) > kMaxDesignPoints) {
      throw InputError("--max-points " + std::to_string(m) + " is out of range: allowed [1, " +
                       std::to_string(kMaxDesignPoints) + "] points");
    }
    max_points = static_cast<std::size_t>(m);
  }
  std::size_t stop_after_chunks = 0;
  if (vm.count("stop-after-chunks")) {
    const long long c = vm["stop-after-chunks"].as<long long>();
    if (c < 1) {
      throw InputError("--stop-after-chunks " + std::to_string(c) +
                       " is out of range: allowed [1, inf) chunks");
    }
    stop_after_chunks = static_cast<std::size_t>(c);
  }

  SweepSpec spec = parse_sweep_spec(read_text_file(spec_path, "sweep specification"), spec_path);
  spec.max_points = max_points;
  if ((kind == OutKind::uff) != (spec.output.format == "uff58")) {
    throw InputError(kind == OutKind::uff
                         ? "--output '" + out_arg +
                               "' is a UFF file: the sweep file needs [output] "
                               "format = \"uff58\""
                         : "--output '" + out_arg + "': [output] format = \"uff58\" of '" +
                               spec_path + "' writes a UFF file: name it .uff (or .unv)");
  }
  if (spec.analysis.enabled && kind != OutKind::hdf5) {
    throw InputError("--output '" + out_arg + "': the [analysis] of '" + spec_path +
                     "' reads the sweep's HDF5 file; name the output .h5 (or .hdf5)");
  }
  const std::string journal_path = out_path + ".partial";
  const std::vector<std::pair<std::string, std::string>> inputs = {
      {"sweep specification", spec_path}, {"parameter file of [base]", spec.params_file}};
  files::require_not_an_input(out_path, "--output", inputs);
  files::require_not_an_input(journal_path, "the checkpoint of --output", inputs);
  files::resolve_output(journal_path, "the checkpoint of --output", false);
  const Plan plan(spec, shard, std::string(kVersion) + " " + kGitCommit);
  // Under mpirun -n K >= 2 (the launcher's environment says so) rank 0 coordinates and writes,
  // ranks 1..K-1 compute; with -n 1, or without mpirun, the run is the serial one.
  std::optional<mpi::Job> job;
  if (mpi::world_size_from_env() > 1) job.emplace();
  if (job && job->rank() > 0) {
    if (!vm.count("dry-run")) mpi::work(plan, *job, threads);
    job->finalize();
    return 0;
  }
  const std::size_t points = plan.point_end() - plan.point_begin();
  if (kind == OutKind::csv && csv_rows(plan) > kMaxCsvRows) {
    throw InputError("--output '" + out_path + "': the sweep has " + std::to_string(csv_rows(plan)) +
                     " CSV rows (more than " + std::to_string(kMaxCsvRows) + "); use .h5");
  }
  const double value_bytes =
      kind == OutKind::hdf5 && spec.output.precision == "float32" ? 4.0 : 8.0;
  const double out_bytes = static_cast<double>(points) * (value_bytes * plan.doubles_per_point() +
                                                          plan.quantities().size() * 1.0);

  if (vm.count("dry-run")) {
    const double spp = measure_seconds_per_point(plan);
    std::cout << "sweep " << spec_path << ": " << to_string(spec.design) << " design\n"
              << "  parameter points      " << points;
    if (shard.count > 1) {
      std::cout << " (shard " << shard.index << "/" << shard.count << " of "
                << plan.design().size() << ")";
    }
    std::cout << "\n  frequency grid        " << spec.frequencies_rad_s.size() << " frequencies\n"
              << "  entries per point     " << plan.entries_per_point() << " (";
    for (std::size_t q = 0; q < plan.quantities().size(); ++q) {
      const auto& qu = *plan.quantities()[q];
      std::cout << (q ? ", " : "") << qu.name << " " << qu.size();
    }
    std::cout << ")\n"
              << "  frequency-parameter   "
              << static_cast<double>(points) * std::max<std::size_t>(1, spec.frequencies_rad_s.size())
              << " points\n"
              << "  values                " << static_cast<double>(points) * plan.entries_per_point()
              << "\n"
              << "  estimated work        " << plan.flops_per_point() * points << " flop\n"
              << "  measured              " << spp * 1e3 << " ms per point (1 thread)\n"
              << "  estimated time        " << human_seconds(spp * points / threads) << " on "
              << threads << " threads\n"
              << "  chunks                " << plan.chunk_end() - plan.chunk_begin() << " of "
              << plan.chunk_points() << " points\n"
              << "  output size           " << human_bytes(out_bytes) << " (" << out_path << ")\n";
    if (job) job->finalize();  // the workers skip the dry run
    return 0;
  }
  // Rank 0 of an MPI job: the workers wait for its word from here on. Every way out without an
  // exception tells them to stop and ends the job cleanly (a complete output found at a restart
  // too); on an exception rank 0 exits non-zero and mpirun stops the others.
  std::optional<mpi::Coordinator> coordinator;
  if (job) coordinator.emplace(plan, *job, &g_stop);
  struct EndJob {
    std::optional<mpi::Coordinator>& coordinator;
    std::optional<mpi::Job>& job;
    ~EndJob() {
      if (!job || std::uncaught_exceptions() > 0) return;
      try {
        coordinator->finish();
        job->finalize();
      } catch (const std::exception& e) {
        std::cerr << "ringtire sweep: " << e.what() << "\n";
      }
    }
  } end_job{coordinator, job};

  // Before any work: the output's folder must take a new file (read-only, missing, no permission).
  files::check_writable_location(out_path, "--output");
  // An uncompressed HDF5 output is the run's data store, each chunk written once (the journal
  // holds digests); a CSV or compressed output is written from (or beside) a journal that keeps
  // a copy of every chunk.
  const bool store = kind == OutKind::hdf5 && spec.output.compression == "none";
  const JournalMode journal_mode = store ? JournalMode::digests : JournalMode::payload;
  std::optional<Journal> journal;
  // A Slurm task that is started again (requeued after a node failure or preemption, or the
  // array resubmitted) continues its shard, or finds it finished.
  bool resume = vm.count("resume") > 0;
  if (slurm && !resume) {
    if (std::filesystem::exists(journal_path)) {
      resume = true;
      if (!quiet) {
        std::cerr << "ringtire sweep: shard " << shard.index << "/" << shard.count
                  << " continues from its checkpoint '" << journal_path << "'\n";
      }
    } else if (std::filesystem::exists(out_path)) {
      if (!quiet) {
        std::cerr << "ringtire sweep: shard " << shard.index << "/" << shard.count
                  << " is complete: '" << out_path << "'\n";
      }
      return 0;
    }
  }
  if (resume) {
    if (!std::filesystem::exists(journal_path) && std::filesystem::exists(out_path)) {
      throw InputError("--resume: '" + out_path + "' is already complete (no checkpoint '" +
                       journal_path + "')");
    }
    journal.emplace(Journal::open_for_resume(journal_path, plan, journal_mode));
    if (store && journal->chunks_done() == plan.chunk_end() - plan.chunk_begin() &&
        !std::filesystem::exists(Hdf5Writer::store_path(out_path)) &&
        std::filesystem::exists(out_path)) {
      // Killed after the finished file was renamed into place, before its checkpoint was removed.
      std::filesystem::remove(journal_path);
      if (!quiet) {
        std::cerr << "ringtire sweep: '" << out_path << "' is complete; removed its checkpoint '"
                  << journal_path << "', left by a run stopped right after it finished\n";
      }
      return 0;
    }
  } else {
    if (std::filesystem::exists(journal_path)) {
      if (const long pid = Journal::lock_holder(journal_path)) {
        throw InputError("the checkpoint '" + journal_path +
                         "' is in use by another ringtire run (pid " + std::to_string(pid) +
                         "): wait for it to finish, or stop it, before starting this output");
      }
      throw InputError("an unfinished run of '" + out_path + "' exists (checkpoint '" +
                       journal_path + "'): add --resume to continue it, or delete it");
    }
    journal.emplace(Journal::create(journal_path, plan,
                                    static_cast<std::int64_t>(std::time(nullptr)), journal_mode));
  }

  // This run holds the checkpoint's lock: temporary outputs of earlier runs that were killed while
  // writing are stale.
  files::remove_stale_temps(out_path);

  if (job) {
    g_mpi_stop_note =
        "\nringtire sweep: rank 0 of the MPI job got a signal to stop (mpirun stops "
        "every rank when one of them exits early or is killed, and names it); the "
        "checkpoint '" +
        journal_path +
        "' keeps the finished chunks: run the same "
        "command with --resume, on any number of ranks, to continue\n";
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ProgressPrinter printer(quiet);
  RunOptions options;
  options.threads = threads;
  options.stop = &g_stop;
  options.stop_after_chunks = stop_after_chunks;
  options.progress = [&](const Progress& p) { printer(p); };
  // Where the finished chunks are, for the messages of a failed run.
  const std::string kept =
      store ? "'" + Hdf5Writer::store_path(out_path) + "' (checkpoint '" + journal_path + "')"
            : "the checkpoint '" + journal_path + "'";
  // The HDF5 file is written while the chunks are computed; CSV from the finished checkpoint.
  std::optional<Hdf5Writer> hdf5;
  if (coordinator) options.source = &*coordinator;
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome outcome;
  try {
    if (kind == OutKind::hdf5) {
      hdf5.emplace(plan, out_path, store ? Hdf5Writer::Mode::store : Hdf5Writer::Mode::stream,
                   resume);
      if (store) {
        options.store = &*hdf5;
      } else {
        options.sink = &*hdf5;
      }
    }
    outcome = run_chunks(plan, *journal, options);
    if (coordinator) coordinator->finish();
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; the chunks finished so far are kept in " +
                             kept + ": fix the cause and run the same command with --resume to " +
                             "continue");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (outcome.chunks_redone > 0) {
    std::cerr << "ringtire sweep: " << outcome.chunks_redone << " chunk"
              << (outcome.chunks_redone == 1 ? "" : "s")
              << " of the checkpoint were not intact in '" << Hdf5Writer::store_path(out_path)
              << "' and were computed again\n";
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  // Every rank has been told to stop: the job ends cleanly whatever follows.
  if (job) job->finalize();
  if (!outcome.complete) {
    if (!quiet) std::fprintf(stderr, "\n");
    std::cerr << "ringtire sweep: stopped after " << journal->chunks_done() << " of "
              << plan.chunk_end() - plan.chunk_begin() << " chunks; the checkpoint '"
              << journal_path << "' is intact. Continue with:\n  " << invocation()
              << " --resume\n";
    return g_stop.load() ? 130 : 3;
  }

  Provenance prov{kVersion, kGitCommit, invocation(), iso_time_utc(journal->start_time_s()),
                  iso_time_utc(static_cast<std::int64_t>(std::time(nullptr)))};
  try {
    if (kind == OutKind::hdf5) {
      hdf5->finish(prov);
    } else if (kind == OutKind::uff) {
      write_uff58(plan, *journal, out_path, prov, spec.output.uff_binary);
    } else {
      write_csv(plan, *journal, out_path, prov);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + "; every computed chunk is kept in " + kept +
                             ": fix the cause and run the same command with --resume to write " +
                             "the output without recomputing");
  }
  std::filesystem::remove(journal_path);
  if (!quiet) {
    std::cerr << "ringtire sweep: " << points << " points (" << outcome.chunks_computed
              << " chunks computed, " << outcome.chunks_reused << " from the checkpoint) in "
              << human_seconds(seconds) << " on "
              << (job ? std::to_string(job->size() - 1) +
                            (job->size() == 2 ? " MPI worker rank of " : " MPI worker ranks of ")
                      : "")
              << threads << " threads -> " << out_path << "\n";
    if (coordinator && coordinator->stats().chunks > 0) {
      // The claim of docs/cluster.md: rank 0's work per chunk is small against a chunk's compute.
      const mpi::Stats& st = coordinator->stats();
      const double n = static_cast<double>(st.chunks);
      const double computed =
          static_cast<double>(std::max<std::size_t>(1, outcome.chunks_computed));
      char line[256];
      std::snprintf(line, sizeof line,
                    "ringtire sweep: per chunk: compute %.4g ms on a worker rank; on rank 0: "
                    "receive %.4g ms (%s), write %.4g ms\n",
                    1e3 * st.compute_s / n, 1e3 * st.receive_s / n,
                    human_bytes(static_cast<double>(st.bytes) / n).c_str(),
                    1e3 * outcome.writer_s / computed);
      std::cerr << line;
    }
  }
  if (spec.analysis.enabled) {
    if (shard.count > 1) {
      if (!quiet) {
        std::cerr << "ringtire sweep: [analysis] skipped for a shard: run ringtire analyze on "
                     "the file of ringtire sweep-merge\n";
      }
    } else {
      AnalysisOptions opt;
      opt.method = spec.analysis.method;
      opt.response = spec.analysis.response;
      opt.bootstrap = {spec.analysis.bootstrap, spec.analysis.confidence, spec.analysis.seed};
      analyze_and_print(out_path, opt, nullptr, "ringtire sweep");
    }
  }
  return 0;
}

const CommandRegistrar reg{
    {"sweep", "parameter sweeps and designs of experiments (HDF5/CSV/UFF)", &run_sweep}};

}  // namespace
}  // namespace ringtire::cli
