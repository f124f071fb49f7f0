#pragma once
// `mpirun -n K ringtire sweep SPEC --output OUT.h5`: rank 0 hands out chunk numbers to ranks
// 1..K-1 as they ask for work, receives each chunk's values and returns them to run_chunks in
// chunk order, which journals and writes them as a run on one process does. The only translation
// unit that calls MPI (built with it when RINGTIRE_MPI is on); the libraries stay free of it.
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <ringtire/sweep/engine.h>

namespace ringtire::cli::mpi {

/// Whether this ringtire was built with MPI (CMake option RINGTIRE_MPI).
bool built_with_mpi();

/// The number of ranks of the MPI job this process was started in, read from the launcher's
/// environment without an MPI call (OMPI_COMM_WORLD_SIZE of Open MPI's mpirun, else PMI_SIZE of
/// MPICH's and Slurm's launchers); 1 outside a job. InputError for a malformed value.
int world_size_from_env();

/// What rank 0 measured over a run [s].
struct Stats {
  std::size_t chunks = 0;  ///< chunks received
  double compute_s = 0.0;  ///< the workers' compute time, summed over the chunks
  double receive_s = 0.0;  ///< rank 0's time in receiving and unpacking them
  std::size_t bytes = 0;   ///< received payload
};

/// The MPI job of this process: MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread calls
/// MPI; OpenMP threads compute) on construction, MPI_Finalize in finalize(). A process that ends
/// without finalize() (an error) leaves it to mpirun to stop the other ranks.
class Job {
 public:
  /// InputError when built without MPI.
  Job();
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  void finalize();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool finalized_ = false;
};

/// Rank 0's chunk source: ranks 1..size-1 ask for a chunk, compute it, send it back and ask again,
/// so that chunks of uneven cost balance; at most kLookahead chunks per worker are handed out
/// beyond the oldest one not yet returned, which bounds the chunks held here. Stops the run with
/// a runtime_error (naming the ranks and chunks under way) when *stop is set (mpirun stopping
/// the job), or when a rank runs another plan.
class Coordinator final : public sweeps::ChunkSource {
 public:
  Coordinator(const sweeps::Plan& plan, const Job& job, const std::atomic<bool>* stop);
  ~Coordinator() override;
  void begin(const std::vector<std::size_t>& chunks) override;
  void next(sweeps::ChunkData& out) override;
  /// Receives the chunks still under way (discarded) and tells every rank to stop: call before
  /// Job::finalize().
  void finish();
  const Stats& stats() const;
  static constexpr std::size_t kLookahead = 2;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// Ranks 1..size-1: computes the chunks that rank 0 hands out with `threads` OpenMP threads until
/// it says stop. The test hook of an early exit (RINGTIRE_TEST_MPI_EXIT_RANK and
/// RINGTIRE_TEST_MPI_EXIT_AFTER_CHUNKS, docs/cluster.md) is read here and only here.
void work(const sweeps::Plan& plan, const Job& job, int threads);

}  // namespace ringtire::cli::mpi
