// `ringtire bench`: the sweep path a DOE user runs, measured against what the user would run
// instead, in one run on this machine:
//   - `ringtire sweep` of a speed sweep (bohm, S speeds 0..200 rad/s x F log frequencies 1..3000
//     rad/s, 15 functions, N = 100) to its HDF5 file, on 1 and on all threads: wall and CPU time,
//     points/s and the parallel efficiency;
//   - bench/numpy_frf.py, the same 15 functions in vectorised NumPy, to its .npz file: at equal N
//     (100, no tail) and at equal accuracy (1e-6 of each function's maximum: NumPy without a tail
//     needs N = 2000, the sweep with the tail the N that --tol 1e-6 picks at 200 rad/s, ~50;
//     docs/transfer-functions.md);
//   - what the disk takes to write and sync the same number of bytes, and the sweep with
//     [output] precision = "float32" (half the bytes);
//   - the batched kernel alone on each instruction-set path this processor runs, in GFLOP/s
//     against that path's peak;
//   - the direct solver's factorization and solve per frequency, KLU (its default) against
//     UMFPACK, at M = 360, 1440 and 5760 grid points;
//   - the peak memory of the engine for 1x, 4x and 16x the points.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <omp.h>
#include <sstream>

#include "cli/command.h"
#include "cli/common.h"
#include "solver/frf_kernel.h"
#include "sweeps/files.h"
#include <fcntl.h>
#include <ringtire/detail/sparse_lu.h>
#include <ringtire/direct.h>
#include <ringtire/frf_functions.h>
#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

using namespace ringtire::sweeps;
using Clock = std::chrono::steady_clock;

constexpr const char* kFunctions =
    "\"H11\", \"H12\", \"H22\", \"H14\", \"H25\", \"H33\", \"H44\", \"Ha1\", \"Ha2\", \"Hb1\", "
    "\"Hb2\", \"Hb3\", \"Hg1\", \"Hg2\", \"Hg3\"";
constexpr int kFunctionCount = 15;
constexpr int kModes = 100;
/// N of a plain n-series (no tail) with the accuracy of N = 100 with the tail
/// (docs/transfer-functions.md: 1e-6 of each function's maximum).
constexpr int kModesEqualAccuracy = 2000;

/// The accuracy of the equal-accuracy comparison: of each function's maximum over the grid.
constexpr double kTolEqualAccuracy = 1e-6;

std::string sweep_spec(long long speeds, long long freqs, int modes = kModes) {
  std::ostringstream os;
  os << "[base]\npreset = \"bohm\"\n[model]\nmodes = " << modes << "\n"
     << "[[axis]]\nparam = \"Omega\"\nlin = { from = 0, to = 200, count = " << speeds << " }\n"
     << "[frequency]\nunit = \"rad/s\"\nlog = { from = 1, to = 3000, count = " << freqs << " }\n"
     << "[[quantity]]\nkind = \"frf\"\nfunctions = [" << kFunctions << "]\n";
  return os.str();
}

/// A finished child process: wall seconds, CPU seconds (user + system), peak memory, status.
struct ChildRun {
  double wall = 0.0, cpu = 0.0;
  long peak_kb = 0;
  int status = -1;
};

/// Runs argv with extra environment entries, its output thrown away.
ChildRun run_child(const std::vector<std::string>& argv, const std::vector<std::string>& env) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
    std::FILE* null = std::fopen("/dev/null", "w");
    if (null != nullptr) {
      ::dup2(::fileno(null), 1);
      ::dup2(::fileno(null), 2);
    }
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  rusage ru{};
  ::wait4(pid, &status, 0, &ru);
  ChildRun r;
  r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  r.cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.peak_kb = ru.ru_maxrss;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The median run of `reps` by wall time.
ChildRun median_run(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                    int reps, const std::function<void()>& before) {
  std::vector<ChildRun> runs;
  for (int i = 0; i < reps; ++i) {
    if (before) before();
    runs.push_back(run_child(argv, env));
    if (runs.back().status != 0) return runs.back();
  }
  std::sort(runs.begin(), runs.end(),
            [](const ChildRun& a, const ChildRun& b) { return a.wall < b.wall; });
  return runs[runs.size() / 2];
}

std::string self_exe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ringtire") : p.string();
}

/// The clock under load, measured: a chain of dependent integer additions retires one per
/// cycle on every x86-64 core, so their rate is the clock [GHz] (a virtual machine's
/// /proc/cpuinfo shows the nominal clock, not the boost).
double measured_ghz() {
  double best = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    std::uint64_t x = 0;
    constexpr int kLoops = 2000000;
    const auto t0 = Clock::now();
    for (int i = 0; i < kLoops; ++i) {
#define RINGTIRE_ADD10                                                         \
  asm volatile(                                                                \
      "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t" \
      "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"     \
      : "+r"(x));
      RINGTIRE_ADD10 RINGTIRE_ADD10 RINGTIRE_ADD10 RINGTIRE_ADD10 RINGTIRE_ADD10
#undef RINGTIRE_ADD10
    }
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    best = std::max(best, static_cast<double>(x) / s / 1e9);
  }
  return best;
}

/// Per-path peak [flop/cycle]: two FMA pipes of the path's width (Zen 4/5 and Intel server
/// cores; AVX-512 counted at its full 512 bits, as on Zen 5 and Intel, twice Zen 4's rate);
/// the generic SSE2 code has no FMA: two multiply and two add pipes of 2 doubles (Zen).
double flops_per_cycle(SimdPath p) {
  switch (p) {
    case SimdPath::avx512:
      return 8.0 * 2.0 * 2.0;
    case SimdPath::avx2:
      return 4.0 * 2.0 * 2.0;
    case SimdPath::generic:
      break;
  }
  return 2.0 * 4.0;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "an unknown processor";
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/// Frequency points per CPU second of evaluate_named_block on one path (best of three).
double kernel_rate(const FrfModel& model, SimdPath path, const std::vector<double>& grid,
                   const std::vector<const FunctionInfo*>& fns, double& sink) {
  FrfBlockWorkspace ws(model, path);
  std::vector<cdouble> out(grid.size() * fns.size());
  double best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const double c0 = cpu_seconds();
    int loops = 0;
    do {
      evaluate_named_block(model, ws, grid, fns, ringtire::Quantity::receptance, out);
      sink += out[5].real();
      ++loops;
    } while (cpu_seconds() - c0 < 0.3);
    best = std::max(best, loops * static_cast<double>(grid.size()) / (cpu_seconds() - c0));
  }
  return best;
}

long engine_peak_kb(const std::string& spec_text, int threads) {
  const SweepSpec spec = parse_sweep_spec(spec_text, "bench");
  const Plan plan(spec, Shard{}, "bench");
  ChunkEvaluator eval(plan, threads);
  ChunkData data;
  for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) eval.compute(c, data);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

/// Seconds to write `bytes` to a new file at `path` and make it durable, the way the sweep's
/// writer does (2 MB blocks, the disk's writeback started after each, fdatasync at the end);
/// the file is removed.
double disk_write_seconds(const std::string& path, double bytes) {
  std::vector<char> block(2u << 20, 1);
  const auto t0 = Clock::now();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("bench: cannot create '" + path + "'");
  for (double left = bytes; left > 0; left -= static_cast<double>(block.size())) {
    const auto n = static_cast<std::size_t>(std::min(left, static_cast<double>(block.size())));
    if (::write(fd, block.data(), n) != static_cast<ssize_t>(n)) {
      ::close(fd);
      throw std::runtime_error("bench: cannot write '" + path + "'");
    }
    (void)::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
  }
  const bool synced = ::fdatasync(fd) == 0;
  ::close(fd);
  const double t = std::chrono::duration<double>(Clock::now() - t0).count();
  std::filesystem::remove(path);
  if (!synced) throw std::runtime_error("bench: cannot sync '" + path + "'");
  return t;
}

/// The direct solver's numeric factorization and solve per frequency [s] with `backend`, as the
/// solver runs them (one analysis, then factorize + solve at each of `count` frequencies; best
/// of three passes): free system of bohm at Omega = 100 rad/s on M grid points.
double lu_seconds_per_frequency(int M, LuBackend backend, int count) {
  DirectOptions opt;
  opt.grid = M;
  opt.Omega_rad_s = 100.0;
  const DirectModel model(preset("bohm"), opt);
  const int n = model.dofs().size();
  const std::vector<int> cp(model.col_ptr.begin(), model.col_ptr.end());
  const std::vector<int> ri(model.row_idx.begin(), model.row_idx.end());
  std::vector<double> re(ri.size()), im(ri.size());
  std::vector<double> b_re(static_cast<std::size_t>(n), 0.0), b_im(b_re), x_re(b_re), x_im(b_re);
  b_re[static_cast<std::size_t>(model.dofs().w(0))] = 1.0;  // a unit radial force at node 0
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    SparseLu lu(n, cp, ri, backend);
    const auto t0 = Clock::now();
    for (int i = 0; i < count; ++i) {
      const double w = 50.0 + 900.0 * i / std::max(1, count - 1) + 0.123;
      for (std::size_t k = 0; k < ri.size(); ++k) {
        const std::complex<double> v = model.a0[k] + w * model.a1[k] + w * w * model.a2[k];
        re[k] = v.real();
        im[k] = v.imag();
      }
      if (lu.factorize(re, im, 1e-14) != FactorStatus::ok) {
        throw std::runtime_error("bench: the direct model is singular at " + std::to_string(w) +
                                 " rad/s");
      }
      lu.solve(b_re.data(), b_im.data(), x_re.data(), x_im.data());
    }
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count() / count);
  }
  return best;
}

int run_bench(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  // clang-format off
  desc.add_options()
      ("help,h", "show this help")
      ("speeds", po::value<long long>()->default_value(500),
       "speeds Omega 0..200 rad/s of the sweep")
      ("frequencies", po::value<long long>()->default_value(2000),
       "log frequencies 1..3000 rad/s per speed")
      ("repeats", po::value<int>()->default_value(3), "runs of each command (the median is shown)")
      ("numpy-script", po::value<std::string>()->default_value(RINGTIRE_BENCH_DIR "/numpy_frf.py"),
       "the NumPy baseline (bench/numpy_frf.py of the source tree)")
      ("python", po::value<std::string>()->default_value("python3"), "the Python with NumPy")
      ("dir", po::value<std::string>()->default_value(""),
       "folder for the output files (default: a new folder under the system's temporary folder)");
  // clang-format on
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm, "usage: ringtire bench [options]")) return 0;
  const long long speeds = vm["speeds"].as<long long>();
  const long long freqs = vm["frequencies"].as<long long>();
  const int reps = vm["repeats"].as<int>();
  if (speeds < 2 || speeds > 100000) {
    throw InputError("--speeds " + std::to_string(speeds) + " is out of range: allowed [2, 1e5]");
  }
  if (freqs < 10 || freqs > 1000000) {
    throw InputError("--frequencies " + std::to_string(freqs) +
                     " is out of range: allowed [10, 1e6]");
  }
  if (reps < 1 || reps > 20) {
    throw InputError("--repeats " + std::to_string(reps) + " is out of range: allowed [1, 20]");
  }
  std::string dir = vm["dir"].as<std::string>();
  if (dir.empty()) {
    dir =
        (std::filesystem::temp_directory_path() / ("ringtire-bench-" + std::to_string(::getpid())))
            .string();
  }
  std::filesystem::create_directories(dir);
  const std::string spec_path = dir + "/spec.toml";
  files::write_file_atomically(spec_path, sweep_spec(speeds, freqs), "bench spec");
  const int threads = std::max(1, omp_get_num_procs());
  const double points = static_cast<double>(speeds) * static_cast<double>(freqs);
  const double ghz = measured_ghz();
  std::printf(
      "ringtire bench on %s (%d cores, %.2f GHz measured under load)\n"
      "  sweep: bohm, %lld speeds 0..200 rad/s x %lld log frequencies 1..3000 rad/s = "
      "%.3g points, %d functions, N = %d (+ tail), to HDF5 in %s\n\n",
      cpu_model().c_str(), threads, ghz, speeds, freqs, points, kFunctionCount, kModes,
      dir.c_str());

  // ---- the user path: the command to its output file, against NumPy --------------------------
  const std::string out = dir + "/sweep.h5";
  const auto clean = [&] {
    std::error_code ec;
    std::filesystem::remove(out, ec);
    std::filesystem::remove(out + ".partial", ec);
    std::filesystem::remove(out + ".partial.data", ec);
  };
  const std::vector<std::string> sweep_cmd = {self_exe(), "sweep", spec_path,
                                              "--output", out,     "-q"};
  const ChildRun one = median_run(sweep_cmd, {"OMP_NUM_THREADS=1"}, reps, clean);
  const ChildRun all =
      median_run(sweep_cmd, {"OMP_NUM_THREADS=" + std::to_string(threads)}, reps, clean);
  if (one.status != 0 || all.status != 0) {
    throw std::runtime_error("bench: `ringtire sweep` failed (exit " +
                             std::to_string(one.status != 0 ? one.status : all.status) + ")");
  }
  const double bytes = static_cast<double>(std::filesystem::file_size(out));
  std::printf("  ringtire sweep, 1 thread          %8.3f s wall %8.3f s CPU  %10.4g points/s\n",
              one.wall, one.cpu, points / one.wall);
  std::printf("  ringtire sweep, %d threads         %8.3f s wall %8.3f s CPU  %10.4g points/s\n",
              threads, all.wall, all.cpu, points / all.wall);
  std::printf(
      "  parallel efficiency on %d threads: wall %.1f %%, CPU time %.1f %% (CPU s per "
      "point, 1 thread / %d threads)\n",
      threads, 100.0 * one.wall / (threads * all.wall), 100.0 * one.cpu / all.cpu, threads);
  std::printf("  output %.1f MB; peak memory %.1f MB (1 thread), %.1f MB (%d threads)\n",
              bytes / 1e6, one.peak_kb / 1024.0, all.peak_kb / 1024.0, threads);
  // What bounds the run: the disk's time for the same bytes, and the run with half of them.
  const double disk = disk_write_seconds(dir + "/disk.bin", bytes);
  std::printf(
      "  the disk writes and syncs %.1f MB in %.3f s (%.2f GB/s): %.0f %% of the run's wall "
      "time on %d threads\n",
      bytes / 1e6, disk, bytes / disk / 1e9, 100.0 * disk / all.wall, threads);
  // The same sweep at the N that reaches 1e-6 with the tail: what --tol picks at the sweep's
  // fastest speed (the hardest; it then serves every speed), on every tenth frequency and the
  // last (where the tail converges slowest).
  std::vector<double> tol_grid;
  for (long long k = 0; k < freqs; k += 10) {
    tol_grid.push_back(std::pow(3000.0, static_cast<double>(k) / static_cast<double>(freqs - 1)));
  }
  tol_grid.push_back(3000.0);
  FrfOptions tol_opt;
  tol_opt.Omega_rad_s = 200.0;
  const int n_tol = choose_modes(preset("bohm"), tol_opt, tol_grid, kTolEqualAccuracy);
  const std::string spec_tol_path = dir + "/spec-tol.toml";
  files::write_file_atomically(spec_tol_path, sweep_spec(speeds, freqs, n_tol), "bench spec");
  std::vector<std::string> sweep_tol_cmd = sweep_cmd;
  sweep_tol_cmd[2] = spec_tol_path;
  const ChildRun tol_one = median_run(sweep_tol_cmd, {"OMP_NUM_THREADS=1"}, reps, clean);
  const ChildRun tol_all =
      median_run(sweep_tol_cmd, {"OMP_NUM_THREADS=" + std::to_string(threads)}, reps, clean);
  if (tol_one.status != 0 || tol_all.status != 0) {
    throw std::runtime_error("bench: `ringtire sweep` (N = " + std::to_string(n_tol) + ") failed");
  }
  std::printf(
      "  ringtire sweep, N = %d (--tol %.0e at 200 rad/s): %6.3f s wall (1 thread), %6.3f s "
      "(%d threads)\n",
      n_tol, kTolEqualAccuracy, tol_one.wall, tol_all.wall, threads);
  const std::string spec32_path = dir + "/spec-float32.toml";
  files::write_file_atomically(
      spec32_path, sweep_spec(speeds, freqs) + "[output]\nprecision = \"float32\"\n", "bench spec");
  std::vector<std::string> sweep32_cmd = sweep_cmd;
  sweep32_cmd[2] = spec32_path;
  const ChildRun f32 =
      median_run(sweep32_cmd, {"OMP_NUM_THREADS=" + std::to_string(threads)}, reps, clean);
  if (f32.status != 0) throw std::runtime_error("bench: `ringtire sweep` (float32) failed");
  const double bytes32 = static_cast<double>(std::filesystem::file_size(out));
  std::printf(
      "  ringtire sweep, float32 output, %d threads %6.3f s wall %8.3f s CPU  %10.4g points/s "
      "(%.1f MB)\n",
      threads, f32.wall, f32.cpu, points / f32.wall, bytes32 / 1e6);

  const std::string script = vm["numpy-script"].as<std::string>();
  const std::string python = vm["python"].as<std::string>();
  if (!std::filesystem::exists(script)) {
    std::printf("\n  NumPy baseline skipped: no script '%s' (give --numpy-script)\n",
                script.c_str());
  } else {
    const std::string npz = dir + "/numpy.npz";
    const std::vector<std::string> np_cmd = {python,          script,
                                             "--speeds",      std::to_string(speeds),
                                             "--frequencies", std::to_string(freqs),
                                             "--modes",       std::to_string(kModes),
                                             "--output",      npz};
    const ChildRun np = median_run(np_cmd, {"OMP_NUM_THREADS=1"}, reps, nullptr);
    if (np.status != 0) {
      std::printf("\n  NumPy baseline failed (exit %d): is NumPy installed for '%s'?\n", np.status,
                  python.c_str());
    } else {
      // At equal accuracy NumPy needs N = 2000: run on a twentieth of the speeds and scale.
      const long long sub = std::max(2LL, speeds / 20);
      std::vector<std::string> acc_cmd = np_cmd;
      acc_cmd[3] = std::to_string(sub);
      acc_cmd[7] = std::to_string(kModesEqualAccuracy);
      const ChildRun acc = median_run(acc_cmd, {"OMP_NUM_THREADS=1"}, 1, nullptr);
      const double acc_wall = acc.wall * static_cast<double>(speeds) / static_cast<double>(sub);
      std::printf(
          "\n  NumPy script, N = %d (no tail)    %8.3f s wall %8.3f s CPU  %10.4g "
          "points/s, peak %.1f MB\n",
          kModes, np.wall, np.cpu, points / np.wall, np.peak_kb / 1024.0);
      std::printf("  NumPy script, N = %d (no tail)   %8.3f s wall (%lld speeds, scaled to %lld)\n",
                  kModesEqualAccuracy, acc_wall, sub, speeds);
      std::printf(
          "  ringtire sweep vs NumPy at equal N:        x%.1f (1 thread), x%.1f (%d "
          "threads)\n",
          np.wall / one.wall, np.wall / all.wall, threads);
      std::printf(
          "  ringtire sweep vs NumPy at equal accuracy: x%.0f (1 thread), x%.0f (%d "
          "threads) at N = %d; x%.0f, x%.0f at N = %d\n",
          acc_wall / tol_one.wall, acc_wall / tol_all.wall, threads, n_tol, acc_wall / one.wall,
          acc_wall / all.wall, kModes);
    }
  }

  // ---- the kernel alone, per instruction-set path ---------------------------------------------
  double sink = 0.0;
  FrfOptions ko;
  ko.modes = kModes;
  ko.Omega_rad_s = 100.0;
  const FrfModel model(preset("bohm"), ko);
  std::vector<double> grid(static_cast<std::size_t>(freqs));
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = std::pow(3000.0, static_cast<double>(k) / static_cast<double>(grid.size() - 1));
  }
  std::vector<std::string> names = {"H11", "H12", "H22", "H14", "H25", "H33", "H44", "Ha1",
                                    "Ha2", "Hb1", "Hb2", "Hb3", "Hg1", "Hg2", "Hg3"};
  const auto fns = resolve_functions(names, ko);
  const double flops = kernel::kFlopsPerModeContact * (kModes - 1);
  std::printf(
      "\n  kernel (evaluate_named_block, one model, 15 functions), counting the n-series "
      "only: %.0f flop per order and frequency (one division), %.0f per frequency\n",
      kernel::kFlopsPerModeContact, flops);
  // Per path: the rate, GFLOP/s and the share of the path's peak (with the peak's make-up when
  // `explain`).
  auto print_rates = [&](const FrfModel& m, const std::vector<const FunctionInfo*>& f, double fl,
                         bool explain) {
    for (SimdPath path : supported_simd_paths()) {
      const double rate = kernel_rate(m, path, grid, f, sink);
      const double peak = ghz * 1e9 * flops_per_cycle(path);
      char how[64] = "";
      if (explain) {
        std::snprintf(how, sizeof how, " (%.0f flop/cycle x %.2f GHz)", flops_per_cycle(path), ghz);
      }
      std::printf(
          "    %-8s %10.4g frequencies/s per core: %6.2f GFLOP/s of a peak %6.1f%s: %5.1f %%\n",
          to_string(path), rate, rate * fl / 1e9, peak / 1e9, how, 100.0 * rate * fl / peak);
    }
  };
  print_rates(model, fns, flops, true);
  // The extensible ring's kernel: its orders |n| >= 2 (2 N - 2 of them), H22 only, so that the
  // per-frequency rest (the orders n = -1, 0, 1 and T) is as small as it gets.
  FrfOptions eo = ko;
  eo.ring = RingType::extensible;
  const FrfModel emodel(preset("bohm"), eo);
  const auto efns = resolve_functions({"H22"}, eo);
  const double eflops = kernel::kFlopsPerExtensibleOrder * 2.0 * (kModes - 1);
  std::printf(
      "  extensible ring (H22): %.0f flop per order |n| >= 2 and frequency (one division), %.0f "
      "per frequency, the orders n = -1, 0, 1 per frequency included in the time\n",
      kernel::kFlopsPerExtensibleOrder, eflops);
  print_rates(emodel, efns, eflops, false);

  // ---- peak memory of the engine, flat in the number of points --------------------------------
  const long rss1 = engine_peak_kb(sweep_spec(std::max(2LL, speeds / 16), freqs), threads);
  const long rss4 = engine_peak_kb(sweep_spec(std::max(2LL, speeds / 4), freqs), threads);
  const long rss16 = engine_peak_kb(sweep_spec(speeds, freqs), threads);
  std::printf("\n  engine peak memory (RSS) after %lld, %lld, %lld speeds: %.1f, %.1f, %.1f MB\n",
              std::max(2LL, speeds / 16), std::max(2LL, speeds / 4), speeds, rss1 / 1024.0,
              rss4 / 1024.0, rss16 / 1024.0);

  // ---- the direct solver: KLU against UMFPACK ---------------------------------------------------
  std::printf(
      "\n  direct solver (bohm, free system, Omega = 100 rad/s), factorization + solve per "
      "frequency, 50..950 rad/s:\n");
  for (const auto& [M, count] : {std::pair{360, 40}, std::pair{1440, 20}, std::pair{5760, 6}}) {
    const double klu = lu_seconds_per_frequency(M, LuBackend::klu, count);
    const double umf = lu_seconds_per_frequency(M, LuBackend::umfpack, count);
    std::printf("    M = %4d: KLU %8.3f ms, UMFPACK %8.3f ms: KLU x%.1f faster (%d frequencies)\n",
                M, 1e3 * klu, 1e3 * umf, umf / klu, count);
  }
  double load[1] = {0.0};
  if (getloadavg(load, 1) == 1 && load[0] > threads) {
    std::printf(
        "  note: load average %.1f on %d cores: the machine is shared, the figures are "
        "lower bounds\n",
        load[0], threads);
  }
  std::printf("  (checksum %.6g; files in %s)\n", sink, dir.c_str());
  return 0;
}

const CommandRegistrar reg{
    {"bench", "the sweep path against a NumPy script, and the kernel", &run_bench}};

}  // namespace
}  // namespace ringtire::cli
