// `ringtire bench`: throughput of the sweep engine on a representative transfer-function sweep
// (bohm preset, N = 100 modes, all H and Case I/II/III functions), compared in the same run with
// a straightforward single-threaded implementation (the literal assembly sum of Eq. 6.10 with
// dense inverses, solver/include/ringtire/transfer.h transfer_by_assembly), with the parallel efficiency on the
// available threads, the fraction of the machine's double-precision peak and the peak memory.
#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <omp.h>
#include <sstream>
#include <sys/resource.h>
#include <thread>

#include "cli/command.h"
#include "cli/common.h"
#include <ringtire/frf_functions.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>
#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

using namespace ringtire::sweeps;
using Clock = std::chrono::steady_clock;

// Floating-point operations of the inner loop of the in-extensible n-series (evaluate_transfer,
// one order n >= 2 at one frequency), counted from the source: the modal receptance t11, t12
// (23, one of them a division) and the accumulation of S11, S12, S22 (27).
constexpr double kFlopsPerMode = 50.0;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long peak_rss_kb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

/// Double-precision flops per cycle and core from the instruction-set flags, and the clock.
struct Machine {
  double ghz = 0.0;
  double flops_per_cycle = 4.0;
  std::string isa = "SSE2";
  std::string model;
};
Machine detect_machine() {
  Machine m;
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  bool avx2 = false, fma = false, avx512 = false;
  while (std::getline(in, line)) {
    if (m.model.empty() && line.rfind("model name", 0) == 0) m.model = line.substr(line.find(':') + 2);
    if (m.ghz == 0.0 && line.rfind("cpu MHz", 0) == 0) m.ghz = std::stod(line.substr(line.find(':') + 1)) / 1e3;
    if (line.rfind("flags", 0) == 0) {
      std::istringstream ss(line);
      std::string f;
      while (ss >> f) {
        avx2 = avx2 || f == "avx2";
        fma = fma || f == "fma";
        avx512 = avx512 || f == "avx512f";
      }
      break;
    }
  }
  // Two FMA pipes of 256 bits (Zen 2-4, Haswell and later; AVX-512 on Zen 4 is double-pumped
  // 256-bit): 2 x 4 x 2 = 16 flop/cycle.
  if (avx2 && fma) {
    m.flops_per_cycle = 16.0;
    m.isa = avx512 ? "AVX-512/FMA (2 x 256-bit FMA pipes assumed)" : "AVX2/FMA";
  }
  return m;
}

std::string bench_spec(std::size_t params, std::size_t freqs) {
  std::ostringstream os;
  os << "[model]\nmodes = 100\nOmega = 0.0\n"
     << "[[axis]]\nparam = \"kw\"\nlin = { from = 5e5, to = 1.5e6, count = " << params << " }\n"
     << "[frequency]\nunit = \"Hz\"\nlin = { from = 1, to = 400, count = " << freqs << " }\n"
     << "[[quantity]]\nkind = \"frf\"\nfunctions = [\"H11\", \"H12\", \"H13\", \"H14\", \"H21\", "
        "\"H22\", \"H25\", \"H31\", \"H33\", \"H41\", \"H44\", \"H52\", \"H55\", \"Ha1\", \"Ha2\", "
        "\"Hb1\", \"Hb2\", \"Hb3\", \"Hg1\", \"Hg2\", \"Hg3\"]\n";
  return os.str();
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/// Throughput of the engine over all chunks (compute only), per wall-clock second and per
/// CPU second actually obtained (the machine may be shared).
struct Rate {
  double wall = 0.0;  ///< frequency-parameter points per second
  double cpu = 0.0;   ///< frequency-parameter points per CPU second (all threads)
};
Rate engine_rate(const Plan& plan, int threads, double& checksum) {
  ChunkEvaluator eval(plan, threads);
  ChunkData data;
  const double c0 = cpu_seconds();
  const auto t0 = Clock::now();
  for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
    eval.compute(c, data);
    checksum += data.values[0][0];
  }
  const double s = seconds_since(t0);
  const double cpu = cpu_seconds() - c0;
  const double n = static_cast<double>(plan.design().size()) * plan.spec().frequencies_rad_s.size();
  return {n / s, n / cpu};
}

int run_bench(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")(
      "frequencies", po::value<long long>()->default_value(12500),
      "frequencies per parameter point (8 parameter points)");
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm, "usage: ringtire bench [--frequencies F]")) return 0;
  const long long freqs_given = vm["frequencies"].as<long long>();
  if (freqs_given < 100 || freqs_given > 10000000) {
    throw InputError("--frequencies " + std::to_string(freqs_given) +
                     " is out of range: allowed [100, 1e7]");
  }
  const auto freqs = static_cast<std::size_t>(freqs_given);
  constexpr std::size_t kParams = 8;
  const int threads = std::max(1, omp_get_max_threads());
  const SweepSpec spec = parse_sweep_spec(bench_spec(kParams, freqs), "bench");
  const Plan plan(spec, Shard{}, "bench");
  const double points = static_cast<double>(kParams) * freqs;
  std::printf("ringtire bench: bohm preset, in-extensible ring, N = 100 modes, 21 functions "
              "(13 H + 8 Case I/II/III)\n  %zu parameter points x %zu frequencies = %.3g "
              "frequency-parameter points, %zu chunks\n\n",
              kParams, freqs, points, plan.total_chunks());

  // Baseline: the literal assembly sum with dense inverses, one thread, on a sample of points.
  FrfOptions fo;
  fo.modes = 100;
  fo.tail = false;
  const std::size_t n_base = std::max<std::size_t>(50, freqs / 100);
  double sink = 0.0;
  auto t0 = Clock::now();
  for (std::size_t i = 0; i < n_base; ++i) {
    const double w = spec.frequencies_rad_s[i * (freqs / n_base)];
    const TransferMatrix T = transfer_by_assembly(spec.base, fo, w);
    const CaseValues cv = case_functions_closed_form(T.T);
    sink += std::abs(T.T(1, 1)) + std::abs(cv.Hg1);
  }
  const double base_rate = static_cast<double>(n_base) / seconds_since(t0);

  // The kernel alone: one model, all functions at every frequency, no engine around it.
  double kernel_cpu_rate = 0.0;
  {
    FrfOptions ko;
    ko.modes = 100;
    const FrfModel model(spec.base, ko);
    FrfWorkspace ws(model);
    const auto& q = *plan.quantities().front();
    std::vector<std::string> names;
    for (const auto& part : q.parts) names.push_back(part.name);
    const auto fns = resolve_functions(names, ko);
    std::vector<std::complex<double>> out(fns.size());
    for (int rep = 0; rep < 3; ++rep) {
      const double c0 = cpu_seconds();
      for (double w : spec.frequencies_rad_s) {
        evaluate_named(model, ws, w, fns, ringtire::Quantity::receptance, out);
        sink += out[5].real();
      }
      kernel_cpu_rate = std::max(kernel_cpu_rate, spec.frequencies_rad_s.size() / (cpu_seconds() - c0));
    }
  }

  // Best of three runs each: the machine may be shared, and the best run is the least disturbed.
  double checksum = 0.0;
  double rate1 = 0.0, rateN = 0.0, cpu1 = 0.0, cpuN = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const Rate r1 = engine_rate(plan, 1, checksum);
    const Rate rN = engine_rate(plan, threads, checksum);
    rate1 = std::max(rate1, r1.wall);
    cpu1 = std::max(cpu1, r1.cpu);
    rateN = std::max(rateN, rN.wall);
    cpuN = std::max(cpuN, rN.cpu);
  }
  const long rss_small = peak_rss_kb();
  const double efficiency = rateN / (threads * rate1);

  // The same sweep with 4 and 16 times the parameter points: the peak memory must not grow.
  const SweepSpec big_spec = parse_sweep_spec(bench_spec(4 * kParams, freqs), "bench");
  const Plan big(big_spec, Shard{}, "bench");
  engine_rate(big, threads, checksum);
  const long rss_big = peak_rss_kb();
  const SweepSpec huge_spec = parse_sweep_spec(bench_spec(16 * kParams, freqs), "bench");
  const Plan huge(huge_spec, Shard{}, "bench");
  engine_rate(huge, threads, checksum);
  const long rss_huge = peak_rss_kb();

  const Machine m = detect_machine();
  const double peak = threads * m.ghz * 1e9 * m.flops_per_cycle;
  const double flops_per_point = kFlopsPerMode * (fo.modes - 1);  // orders n = 2..N
  const double achieved = rateN * flops_per_point;

  std::printf("  baseline (assembly sum, dense inverses, 1 thread)  %12.4g points/s\n", base_rate);
  std::printf("  engine, 1 thread                                    %12.4g points/s  (x%.1f baseline)\n",
              rate1, rate1 / base_rate);
  std::printf("  engine, %d threads                                   %12.4g points/s  (x%.1f baseline)\n",
              threads, rateN, rateN / base_rate);
  std::printf("  parallel efficiency on %d threads                    %11.1f %%\n", threads,
              100.0 * efficiency);
  std::printf("  CPU-time efficiency on %d threads (CPU s per point, 1 vs %d) %5.1f %%\n",
              threads, threads, 100.0 * cpuN / cpu1);
  std::printf("  engine, 1 thread, per CPU second obtained           %12.4g points/s  (CPU share "
              "%.0f %% of a core)\n", cpu1, 100.0 * rate1 / cpu1);
  std::printf("  kernel alone (evaluate_named), per CPU second       %12.4g points/s  (engine "
              "overhead %.1f %%)\n", kernel_cpu_rate, 100.0 * (kernel_cpu_rate / cpu1 - 1.0));
  std::printf("  kernel arithmetic: %.0f flop per mode and point (1 division), %.3g per point\n",
              kFlopsPerMode, flops_per_point);
  std::printf("  achieved %.3g GFLOP/s of a peak %.3g GFLOP/s (%d threads x %.2f GHz x %.0f "
              "flop/cycle, %s): %.1f %% of peak\n",
              achieved / 1e9, peak / 1e9, threads, m.ghz, m.flops_per_cycle, m.isa.c_str(),
              100.0 * achieved / peak);
  const double core_peak = m.ghz * 1e9 * m.flops_per_cycle;
  std::printf("  per CPU second obtained: %.3g GFLOP/s of a core's %.3g GFLOP/s: %.1f %% of peak\n",
              cpu1 * flops_per_point / 1e9, core_peak / 1e9,
              100.0 * cpu1 * flops_per_point / core_peak);
  std::printf("  peak memory (RSS): %.1f MB after %.3g points, %.1f MB after %.3g, %.1f MB after "
              "%.3g\n", rss_small / 1024.0, points, rss_big / 1024.0, 4 * points,
              rss_huge / 1024.0, 16 * points);
  double load[1] = {0.0};
  if (getloadavg(load, 1) == 1 && load[0] > threads) {
    std::printf("  note: load average %.1f on %d threads: the machine is shared, rates and "
                "efficiency are lower bounds\n", load[0], threads);
  }
  std::printf("  (checksums %.6g %.6g)\n", sink, checksum);
  return 0;
}

const CommandRegistrar reg{{"bench", "throughput of the sweep engine against a baseline",
                            &run_bench}};

}  // namespace
}  // namespace ringtire::cli
