#pragma once
// The sweep engine: a plan (design x quantities, cut into checkpoint chunks), the parallel
// evaluation of one chunk, and the checkpointed run over all chunks of a shard.
//
// Work decomposition. The points of the design are cut into chunks of chunk_points consecutive
// points; the chunk size depends on the spec only (never on the thread count or the shard), so
// every run cuts the same chunks. A shard K/N owns the contiguous chunk range
// [K*C/N, (K+1)*C/N). Inside a chunk the work items are (point, quantity, block of entries);
// each item writes its own slice of the chunk buffers, and the per-point status is the maximum of
// its items' statuses (order-independent). No floating-point value is ever combined across items,
// so the results are bitwise identical for any thread count and any shard split.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <ringtire/sweep/design.h>
#include <ringtire/sweep/quantity.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {

struct Shard {
  std::size_t index = 0;  ///< K in --shard K/N (0-based)
  std::size_t count = 1;  ///< N
};
/// Parses "K/N" (0 <= K < N); InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);
/// The shard of a Slurm job-array task, read through getenv (a parameter, so that tests need not
/// change the process environment):
/// - count == 0 (--shard slurm): K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN and
///   N = SLURM_ARRAY_TASK_MAX - MIN + 1, the array being the whole range; an array with gaps
///   (SLURM_ARRAY_TASK_COUNT != MAX - MIN + 1, e.g. --array=0,4,7) is refused, since its tasks
///   would not cover the chunks;
/// - count == N (--shard slurm:N): K = SLURM_ARRAY_TASK_ID in [0, N), so that any subset of the
///   N tasks can be submitted again (sbatch --array=3,5).
/// InputError naming the missing or malformed variable, or an ID out of range.
Shard shard_from_slurm(const std::function<const char*(const char*)>& getenv,
                       std::size_t count = 0);
/// "slurm" or "slurm:N" of --shard -> the count for shard_from_slurm (0 for "slurm"); InputError
/// for "slurm:" with anything but an integer N >= 1.
std::size_t parse_slurm_shard(const std::string& text);
/// The file of shard K/N of the output OUT.h5 under --shard slurm: OUT.shard-K-of-N.h5, K padded
/// with zeros to the width of N - 1 so that the shard files list in order.
std::string shard_file_path(const std::string& output, Shard shard);

/// Default checkpoint chunk: at most about this many stored doubles (~2 MB) and this much
/// estimated work (~1 s on one core), at least one point.
inline constexpr std::size_t kTargetChunkDoubles = 1 << 18;
inline constexpr double kTargetChunkFlops = 2e9;
/// Largest checkpoint chunk held in memory [bytes].
inline constexpr double kMaxChunkBytes = 2e9;

class Plan {
 public:
  /// Builds the design and the quantities and validates every point (before any work starts).
  /// `code_version` enters the fingerprint: a checkpoint of another build is not resumed.
  Plan(const SweepSpec& spec, Shard shard, const std::string& code_version);

  const SweepSpec& spec() const { return *spec_; }
  const Design& design() const { return design_; }
  const QuantityList& quantities() const { return quantities_; }
  Shard shard() const { return shard_; }

  std::size_t chunk_points() const { return chunk_points_; }
  std::size_t total_chunks() const { return total_chunks_; }
  std::size_t chunk_begin() const { return chunk_begin_; }  ///< first chunk of the shard
  std::size_t chunk_end() const { return chunk_end_; }      ///< one past the last
  std::size_t point_begin() const { return chunk_first_point(chunk_begin_); }
  std::size_t point_end() const { return chunk_first_point(chunk_end_); }
  std::size_t chunk_first_point(std::size_t chunk) const;
  std::size_t chunk_size(std::size_t chunk) const;

  /// Stored doubles per point over all quantities.
  std::size_t doubles_per_point() const;
  /// Entries (values) per point, complex counted once: the "frequency-parameter points".
  std::size_t entries_per_point() const;
  /// Estimated floating-point operations per point.
  double flops_per_point() const;
  /// Hash of the spec text, the resolved base parameters and the code version (not the shard).
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  const SweepSpec* spec_;
  Design design_;
  QuantityList quantities_;
  Shard shard_;
  std::size_t chunk_points_ = 1;
  std::size_t total_chunks_ = 0;
  std::size_t chunk_begin_ = 0;
  std::size_t chunk_end_ = 0;
  std::uint64_t fingerprint_ = 0;
};

/// The results of one chunk: per quantity, points x stored_size doubles and points statuses.
struct ChunkData {
  std::size_t chunk = 0;
  std::size_t point_begin = 0;
  std::size_t points = 0;
  std::vector<std::vector<double>> values;
  std::vector<std::vector<std::uint8_t>> status;
  /// Per quantity and point: the notes of the evaluation (PointContext::notes; the message of
  /// an exception that failed it), in entry order. Not journaled.
  std::vector<std::vector<std::vector<std::string>>> notes;
};

/// Evaluates chunks with `threads` OpenMP threads, one workspace per thread and quantity.
class ChunkEvaluator {
 public:
  ChunkEvaluator(const Plan& plan, int threads);
  /// Computes a chunk on `threads` threads (0: all of the evaluator's).
  void compute(std::size_t chunk, ChunkData& out, int threads = 0);
  int threads() const { return threads_; }

 private:
  struct Item {
    std::size_t point;     ///< index in the chunk
    std::size_t quantity;
    std::size_t begin, end;  ///< entries
  };
  const Plan& plan_;
  int threads_;
  std::vector<std::vector<std::unique_ptr<QuantityWorkspace>>> workspaces_;  ///< [thread][q]
  std::vector<Item> items_;
  /// [point * quantities + q]: the prepared state and, when prepare() threw, its message
  std::vector<std::unique_ptr<PointState>> states_;
  std::vector<std::string> state_errors_;
  std::vector<std::uint8_t> item_status_;
  std::vector<std::vector<std::string>> item_notes_;
  std::vector<PointParams> points_;
};

// ---- checkpoint journal -------------------------------------------------------------------------

/// What a checkpoint record holds.
enum class JournalMode : std::uint8_t {
  payload = 0,  ///< the chunk's values and statuses (the checkpoint is the data store)
  digests = 1,  ///< the 64-bit digest of the chunk as a ChunkStore keeps it (the output file
                ///< under construction is the data store; the chunk is written once)
};

/// The checkpoint of a run: an append-only file of finished chunks, each record
/// [magic, chunk, length, payload, checksum], made durable (fdatasync) by sync(). After a kill at
/// any moment the file holds a prefix of complete records, possibly followed by a torn one that
/// open_for_resume() cuts off. A run holds an advisory lock on it
/// (fcntl) for its whole life: a second run on the same output is refused with the first one's
/// pid. A checkpoint deleted or replaced during the run stops the run at the next chunk.
class Journal {
 public:
  /// The pid of the process holding the lock of the checkpoint at `path`, 0 when none.
  static long lock_holder(const std::string& path);
  /// Creates (truncates) the journal for this plan, after taking its lock.
  static Journal create(const std::string& path, const Plan& plan, std::int64_t start_time_s,
                        JournalMode mode = JournalMode::payload);
  /// Opens and locks an existing journal; InputError when another run holds it or it belongs to
  /// another plan, code version, shard or mode. A torn last record is removed.
  static Journal open_for_resume(const std::string& path, const Plan& plan,
                                 JournalMode mode = JournalMode::payload);

  /// What a checkpoint holds, read without taking its lock or changing it (for a status report
  /// while its run goes on): the finished chunks of its prefix of intact records.
  struct State {
    bool matches = false;  ///< a checkpoint of this plan, shard and code version
    std::string mismatch;  ///< why not, when !matches
    std::size_t chunks_done = 0;
    std::size_t points_done = 0;
    std::int64_t start_time_s = 0;     ///< the first run's start (UTC seconds)
    std::int64_t modified_time_s = 0;  ///< the file's last change (UTC seconds)
  };
  static State inspect(const std::string& path, const Plan& plan);

  Journal(Journal&&) noexcept;
  Journal& operator=(Journal&&) noexcept;
  Journal(const Journal&) = delete;
  ~Journal();

  JournalMode mode() const { return mode_; }
  bool has(std::size_t chunk) const;
  std::size_t chunks_done() const;
  std::int64_t start_time_s() const { return start_time_s_; }
  /// Appends a chunk (payload mode); durable after the next sync().
  void append(const ChunkData& data);
  /// Reads a finished chunk back (payload mode; layout of the plan).
  void read(std::size_t chunk, ChunkData& out) const;
  /// Appends the digest of a chunk that its store wrote (digests mode); durable after the next
  /// sync().
  void append_digest(std::size_t chunk, std::uint64_t digest);
  /// Makes the records appended so far durable (fdatasync).
  void sync();
  /// The recorded digest of a finished chunk (digests mode).
  std::uint64_t digest(std::size_t chunk) const;
  /// Marks a finished chunk as not done (its store no longer holds it): it is computed again,
  /// and its new record supersedes the old one.
  void forget(std::size_t chunk);
  const std::string& path() const { return path_; }

 private:
  Journal() = default;
  std::string path_;
  int fd_ = -1;
  const Plan* plan_ = nullptr;
  JournalMode mode_ = JournalMode::payload;
  std::int64_t start_time_s_ = 0;
  std::vector<std::int64_t> offset_;  ///< payload offset per shard chunk, -1: not done
  std::vector<std::uint64_t> digest_;  ///< digests mode: per shard chunk
  std::uint64_t dev_ = 0, ino_ = 0;   ///< the file the path named when it was opened
  std::vector<unsigned char> record_;  ///< append()'s record buffer, reused
  void remember_identity();
  /// runtime_error when the path no longer names the file this run writes.
  void check_identity() const;
  void write_record(std::size_t chunk, std::size_t length);
};

// ---- running ------------------------------------------------------------------------------------

struct Progress {
  std::size_t chunks_done = 0;   ///< finished chunks of the shard (including earlier runs)
  std::size_t chunks_total = 0;
  std::size_t points_done = 0;
  std::size_t points_total = 0;
  std::size_t points_this_run = 0;  ///< computed in this run (for the rate)
  double elapsed_s = 0.0;           ///< of this run
};

/// Receives every chunk of the shard in chunk order, those found in the journal included, on the
/// run's writer thread, after the chunk is durable in the journal. An exception stops the run.
class ChunkSink {
 public:
  virtual ~ChunkSink() = default;
  virtual void write(const ChunkData& data) = 0;
};

/// An output that is also the run's data store (the journal in digests mode then records only
/// each chunk's digest): every chunk is written once, into the file that becomes the output.
/// Called on the run's writer thread; an exception stops the run.
class ChunkStore {
 public:
  virtual ~ChunkStore() = default;
  /// Writes a computed chunk so that a kill of the process cannot lose it (in the operating
  /// system's cache); returns the digest of the bytes as stored.
  virtual std::uint64_t store(const ChunkData& data) = 0;
  /// Makes the chunks stored so far durable on disk (before the journal records them as such).
  virtual void sync() = 0;
  /// Reads a chunk back and returns the digest of its stored bytes: on resume, a chunk whose
  /// digest differs from its record (torn by a kill, a store that was replaced) is recomputed.
  virtual std::uint64_t stored_digest(std::size_t chunk) = 0;
};

/// Computes the chunks of a run elsewhere (the ranks of an MPI job, cli/mpi_run.cc) instead of
/// on this process's threads: it may compute them in any order and on any number of workers, but
/// returns them in the order of begin()'s list, so that the journal and the output are written
/// exactly as by a run on one process. Called on the run's thread; an exception stops the run.
class ChunkSource {
 public:
  virtual ~ChunkSource() = default;
  /// Called once before next(): the chunks to compute (those not in the journal), in order.
  virtual void begin(const std::vector<std::size_t>& chunks) = 0;
  /// The next chunk of begin()'s list, computed (waits until it is).
  virtual void next(ChunkData& out) = 0;
};

struct RunOptions {
  int threads = 1;
  /// Computes the chunks instead of this process (null: its own threads compute them).
  ChunkSource* source = nullptr;
  /// Where the chunks go besides the journal (the output file); may be null.
  ChunkSink* sink = nullptr;
  /// The data store of a journal in digests mode (required then; null otherwise).
  ChunkStore* store = nullptr;
  /// Checked before each chunk: set by a SIGINT handler to stop with a resumable journal.
  const std::atomic<bool>* stop = nullptr;
  /// Testing aid: stop after computing this many chunks in this run (0: never).
  std::size_t stop_after_chunks = 0;
  std::function<void(const Progress&)> progress;
};

struct RunOutcome {
  bool complete = false;
  std::size_t chunks_computed = 0;  ///< in this run
  std::size_t chunks_reused = 0;    ///< found finished in the journal
  /// digests mode: journaled chunks that their store did not hold intact, computed again
  std::size_t chunks_redone = 0;
  /// The writer thread's time on the computed chunks of this run (journal, store or sink) [s].
  double writer_s = 0.0;
};

/// Computes every chunk of the shard that the journal does not hold yet, in order. A writer
/// thread appends each computed chunk to the journal and hands every chunk to the sink while the
/// next one is computed. In digests mode the writer thread stores each chunk (options.store) and
/// journals its digest; a journaled chunk whose stored digest differs is computed again.
RunOutcome run_chunks(const Plan& plan, Journal& journal, const RunOptions& options);

}  // namespace ringtire::sweeps
