// `mpirun -n K ringtire sweep`: the coordinator (rank 0) and the workers (ranks 1..K-1). See
// cli/mpi_run.h and docs/cluster.md ("MPI").
#include "cli/mpi_run.h"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>

#include "cli/common.h"

#ifdef RINGTIRE_WITH_MPI
// The C API only: without the deprecated C++ bindings of Open MPI and MPICH.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace ringtire::cli::mpi {

namespace {

/// A positive integer of the environment; InputError naming the variable otherwise.
long env_integer(const char* name, long min, long max, long fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  if (*end != '\0' || x < min || x > max) {
    throw InputError(std::string(name) + "='" + v + "' is not an integer in [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return x;
}

}  // namespace

int world_size_from_env() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* v = std::getenv(name); v != nullptr && *v != '\0') {
      return static_cast<int>(env_integer(name, 1, 1 << 24, 1));
    }
  }
  return 1;
}

#ifdef RINGTIRE_WITH_MPI

bool built_with_mpi() { return true; }

namespace {

enum Tag : int {
  kTagReady = 1,   ///< worker -> 0: the plan's fingerprint; the first request for work
  kTagResult = 2,  ///< worker -> 0: a computed chunk; also the next request for work
  kTagAssign = 3,  ///< 0 -> worker: the chunk to compute, -1: stop
};

/// Waiting ranks poll at this interval instead of blocking in MPI_Recv, which Open MPI turns into
/// a busy loop that takes a core from the computing ranks; small against a chunk (~1 s).
constexpr std::chrono::microseconds kPollInterval{200};

// The result message: [chunk, point_begin, points, quantities] (uint64), the compute time
// (double), then per quantity its values (doubles), statuses (bytes) and per point its notes
// (count, then length + bytes each).
class Packer {
 public:
  explicit Packer(std::vector<unsigned char>& buf) : buf_(buf) { buf_.clear(); }
  void put(const void* p, std::size_t n) {
    if (n == 0) return;  // p may be null (an empty vector)
    const auto* c = static_cast<const unsigned char*>(p);
    buf_.insert(buf_.end(), c, c + n);
  }
  void u64(std::uint64_t x) { put(&x, 8); }

 private:
  std::vector<unsigned char>& buf_;
};

class Unpacker {
 public:
  Unpacker(const std::vector<unsigned char>& buf, int rank) : buf_(buf), rank_(rank) {}
  void get(void* p, std::size_t n) {
    if (n == 0) return;  // p may be null (an empty vector)
    if (n > buf_.size() - pos_) {
      throw std::runtime_error("the result message of rank " + std::to_string(rank_) +
                               " is truncated (" + std::to_string(buf_.size()) + " bytes)");
    }
    std::memcpy(p, buf_.data() + pos_, n);
    pos_ += n;
  }
  std::uint64_t u64() {
    std::uint64_t x = 0;
    get(&x, 8);
    return x;
  }
  bool at_end() const { return pos_ == buf_.size(); }

 private:
  const std::vector<unsigned char>& buf_;
  int rank_;
  std::size_t pos_ = 0;
};

void pack_chunk(const sweeps::ChunkData& d, double compute_s, std::vector<unsigned char>& buf) {
  Packer p(buf);
  p.u64(d.chunk);
  p.u64(d.point_begin);
  p.u64(d.points);
  p.u64(d.values.size());
  p.put(&compute_s, 8);
  for (std::size_t q = 0; q < d.values.size(); ++q) {
    p.u64(d.values[q].size());
    p.put(d.values[q].data(), d.values[q].size() * 8);
    p.u64(d.status[q].size());
    p.put(d.status[q].data(), d.status[q].size());
    for (const auto& notes : d.notes[q]) {
      p.u64(notes.size());
      for (const auto& n : notes) {
        p.u64(n.size());
        p.put(n.data(), n.size());
      }
    }
  }
}

/// Unpacks a result into `d`, checking its layout against the plan.
double unpack_chunk(const std::vector<unsigned char>& buf, int rank, const sweeps::Plan& plan,
                    sweeps::ChunkData& d) {
  Unpacker u(buf, rank);
  d.chunk = u.u64();
  d.point_begin = u.u64();
  d.points = u.u64();
  const std::uint64_t nq = u.u64();
  double compute_s = 0.0;
  u.get(&compute_s, 8);
  const auto& qs = plan.quantities();
  const auto bad = [&](const std::string& what) {
    return std::runtime_error("rank " + std::to_string(rank) + " sent chunk " +
                              std::to_string(d.chunk) + " with " + what);
  };
  if (d.chunk >= plan.total_chunks() || d.points != plan.chunk_size(d.chunk) ||
      d.point_begin != plan.chunk_first_point(d.chunk) || nq != qs.size()) {
    throw bad("a layout that is not the plan's");
  }
  d.values.resize(nq);
  d.status.resize(nq);
  d.notes.resize(nq);
  for (std::size_t q = 0; q < nq; ++q) {
    if (u.u64() != d.points * qs[q]->stored_size()) throw bad("a wrong number of values");
    d.values[q].resize(d.points * qs[q]->stored_size());
    u.get(d.values[q].data(), d.values[q].size() * 8);
    if (u.u64() != d.points) throw bad("a wrong number of statuses");
    d.status[q].resize(d.points);
    u.get(d.status[q].data(), d.points);
    d.notes[q].assign(d.points, {});
    for (auto& notes : d.notes[q]) {
      notes.resize(u.u64());
      for (auto& n : notes) {
        n.resize(u.u64());
        u.get(n.data(), n.size());
      }
    }
  }
  if (!u.at_end()) throw bad("trailing bytes");
  return compute_s;
}

/// Sends the chunk number (or -1: stop) to a worker.
void send_assign(int rank, long long chunk) {
  MPI_Send(&chunk, 1, MPI_LONG_LONG, rank, kTagAssign, MPI_COMM_WORLD);
}

}  // namespace

Job::Job() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) {
      throw std::runtime_error(
          "the MPI library does not support MPI_THREAD_FUNNELED (OpenMP threads in an MPI "
          "rank)");
    }
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Job::~Job() = default;

void Job::finalize() {
  if (!finalized_) MPI_Finalize();
  finalized_ = true;
}

struct Coordinator::State {
  const sweeps::Plan& plan;
  int size;
  const std::atomic<bool>* stop;
  std::vector<std::size_t> to_compute;
  std::size_t next_assign = 0;  ///< index in to_compute of the next chunk to hand out
  std::size_t next_out = 0;     ///< index in to_compute of the next chunk next() returns
  bool begun = false, finishing = false;
  std::map<std::size_t, sweeps::ChunkData> done;  ///< received, not yet returned
  std::vector<long long> held;                    ///< per rank: its chunk, -1: none
  std::vector<bool> stopped;
  int stopped_count = 0;
  std::deque<int> idle;  ///< ranks waiting for a chunk, in the order they asked
  std::vector<unsigned char> buf;
  Stats stats;

  State(const sweeps::Plan& p, int n, const std::atomic<bool>* s)
      : plan(p),
        size(n),
        stop(s),
        held(static_cast<std::size_t>(n), -1),
        stopped(static_cast<std::size_t>(n), false) {}

  /// Hands out chunks to the idle ranks, at most kLookahead per worker past the oldest chunk not
  /// returned yet; once every chunk is handed out (or the run is finishing), an idle rank stops.
  void serve() {
    const std::size_t window = kLookahead * static_cast<std::size_t>(size - 1);
    while (!idle.empty()) {
      const int r = idle.front();
      if (begun && !finishing && next_assign < to_compute.size()) {
        if (next_assign >= next_out + window) return;
        held[r] = static_cast<long long>(to_compute[next_assign++]);
        send_assign(r, held[r]);
      } else if (begun || finishing) {
        send_assign(r, -1);
        stopped[r] = true;
        ++stopped_count;
      } else {
        return;  // the list of chunks comes with begin()
      }
      idle.pop_front();
    }
  }

  /// Receives one message if one is waiting; false when none is.
  bool poll() {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return false;
    const auto t0 = std::chrono::steady_clock::now();
    const int r = st.MPI_SOURCE;
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    buf.resize(static_cast<std::size_t>(count));
    MPI_Recv(buf.data(), count, MPI_BYTE, r, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == kTagReady) {
      std::uint64_t fp = 0;
      if (buf.size() == 8) std::memcpy(&fp, buf.data(), 8);
      if (buf.size() != 8 || fp != plan.fingerprint()) {
        throw std::runtime_error("rank " + std::to_string(r) +
                                 " runs another sweep (its plan's fingerprint differs from rank "
                                 "0's): every rank must run the same command and build");
      }
    } else if (st.MPI_TAG == kTagResult) {
      sweeps::ChunkData d;
      const double compute_s = unpack_chunk(buf, r, plan, d);
      if (held[r] != static_cast<long long>(d.chunk)) {
        throw std::runtime_error("rank " + std::to_string(r) + " sent chunk " +
                                 std::to_string(d.chunk) + ", which it was not given");
      }
      held[r] = -1;
      stats.chunks += 1;
      stats.compute_s += compute_s;
      stats.bytes += buf.size();
      if (!finishing) done.emplace(d.chunk, std::move(d));
    } else {
      throw std::runtime_error("rank " + std::to_string(r) + " sent a message of unknown tag " +
                               std::to_string(st.MPI_TAG));
    }
    idle.push_back(r);
    stats.receive_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return true;
  }

  /// The ranks and the chunks they hold, for the message of a stopped job.
  std::string under_way() const {
    std::string s;
    for (int r = 1; r < size; ++r) {
      if (held[r] < 0) continue;
      s += (s.empty() ? "" : ", ") + ("rank " + std::to_string(r)) + " (chunk " +
           std::to_string(held[r]) + ")";
    }
    return s.empty() ? "no rank held a chunk" : s + " held chunks";
  }

  void check_stop() const {
    if (stop != nullptr && stop->load()) {
      throw std::runtime_error(
          "the MPI job was stopped (a signal: mpirun stops every rank when one of them exits "
          "early or is killed, and names that rank in its message) while " +
          under_way());
    }
  }
};

Coordinator::Coordinator(const sweeps::Plan& plan, const Job& job, const std::atomic<bool>* stop)
    : s_(std::make_unique<State>(plan, job.size(), stop)) {}
Coordinator::~Coordinator() = default;
const Stats& Coordinator::stats() const { return s_->stats; }

void Coordinator::begin(const std::vector<std::size_t>& chunks) {
  s_->to_compute = chunks;
  s_->begun = true;
  s_->serve();
}

void Coordinator::next(sweeps::ChunkData& out) {
  State& s = *s_;
  if (s.next_out >= s.to_compute.size())
    throw std::logic_error("Coordinator::next past the last chunk");
  const std::size_t wanted = s.to_compute[s.next_out];
  for (;;) {
    s.serve();
    if (const auto it = s.done.find(wanted); it != s.done.end()) {
      out = std::move(it->second);
      s.done.erase(it);
      ++s.next_out;
      s.serve();
      return;
    }
    if (!s.poll()) {
      s.check_stop();
      std::this_thread::sleep_for(kPollInterval);
    }
  }
}

void Coordinator::finish() {
  State& s = *s_;
  s.finishing = true;
  s.done.clear();
  while (s.stopped_count < s.size - 1) {
    s.serve();
    if (s.stopped_count == s.size - 1) break;
    if (!s.poll()) {
      s.check_stop();
      std::this_thread::sleep_for(kPollInterval);
    }
  }
}

void work(const sweeps::Plan& plan, const Job& job, int threads) {
  // Test hook (docs/cluster.md): rank RINGTIRE_TEST_MPI_EXIT_RANK ends the process, as a crash
  // would, when it is handed its chunk after RINGTIRE_TEST_MPI_EXIT_AFTER_CHUNKS computed ones.
  const long exit_rank =
      env_integer("RINGTIRE_TEST_MPI_EXIT_RANK", 1, std::max(1, job.size() - 1), 0);
  const long exit_after = env_integer("RINGTIRE_TEST_MPI_EXIT_AFTER_CHUNKS", 0, 1L << 40, 0);
  const std::uint64_t fp = plan.fingerprint();
  MPI_Send(&fp, 8, MPI_BYTE, 0, kTagReady, MPI_COMM_WORLD);
  sweeps::ChunkEvaluator evaluator(plan, threads);
  sweeps::ChunkData data;
  std::vector<unsigned char> buf;
  long computed = 0;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    while (MPI_Iprobe(0, kTagAssign, MPI_COMM_WORLD, &flag, &st), !flag) {
      std::this_thread::sleep_for(kPollInterval);
    }
    long long chunk = -1;
    MPI_Recv(&chunk, 1, MPI_LONG_LONG, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (chunk < 0) return;
    if (exit_rank == job.rank() && computed == exit_after) {
      std::cerr << "ringtire sweep: rank " << job.rank() << " exits without computing chunk "
                << chunk << ", after " << computed
                << " chunks (test hook RINGTIRE_TEST_MPI_EXIT_RANK)" << std::endl;
      std::_Exit(1);
    }
    const auto t0 = std::chrono::steady_clock::now();
    evaluator.compute(static_cast<std::size_t>(chunk), data);
    const double compute_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pack_chunk(data, compute_s, buf);
    if (buf.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::runtime_error("chunk " + std::to_string(chunk) + " is " +
                               std::to_string(buf.size()) +
                               " bytes, more than one MPI message takes (2^31 - 1): set a "
                               "smaller [design] chunk_points");
    }
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
    ++computed;
  }
}

#else  // built without MPI

bool built_with_mpi() { return false; }

Job::Job() {
  throw InputError(
      "this ringtire was built without MPI (CMake option RINGTIRE_MPI=OFF, or no MPI found): "
      "under mpirun every rank would compute the whole sweep; run it without mpirun, or rebuild "
      "with libopenmpi-dev installed");
}
Job::~Job() = default;
void Job::finalize() {}

struct Coordinator::State {};
Coordinator::Coordinator(const sweeps::Plan&, const Job&, const std::atomic<bool>*) {}
Coordinator::~Coordinator() = default;
const Stats& Coordinator::stats() const {
  static const Stats none;
  return none;
}
void Coordinator::begin(const std::vector<std::size_t>&) {}
void Coordinator::next(sweeps::ChunkData&) {}
void Coordinator::finish() {}
void work(const sweeps::Plan&, const Job&, int) {}

#endif

}  // namespace ringtire::cli::mpi
