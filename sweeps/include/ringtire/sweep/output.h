#pragma once
// Sweep outputs, written chunk by chunk (memory bounded by a chunk): the HDF5 file while the run
// computes (Hdf5Writer), the CSV file from the finished checkpoint:
//
// HDF5 (readable with h5py; docs/sweeps.md has the snippet):
//   /                       attributes: format = "ringtire-sweep", format_version, complete = 1,
//                           spec (the spec text), spec_file, design, n_points, ringtire_version,
//                           ringtire_commit, command_line, start_time, end_time, fingerprint;
//                           a shard file also shard_index, shard_count, point_begin, point_end
//   /axes/frequency         [F] rad/s, /axes/frequency_hz [F] Hz (when a grid is given)
//   /axes/PARAM             the values of each free axis (lin/log ranges of a range design:
//                           from, to); /axes attributes: the design's structure (design,
//                           design_k, design_parameters, design_spacing, design_from,
//                           design_to, design_samples, design_trajectories, design_levels,
//                           design_seed, design_scramble) for `ringtire analyze`
//   /points/PARAM           [points] the value of every swept parameter at each point (the
//                           parameter table of a DOE design)
//   /quantities/NAME        [points, entries] float64, or complex (compound r, i: numpy
//   complex128);
//                           float32 / complex64 with [output] precision = "float32"
//                           attributes unit, quantity, kind, dims, columns (entry labels)
//   /status/NAME            [points] uint8, attribute legend (sweeps::Status)
//   /base_parameters/KEY    the base point (scalar, attribute unit); model switches as attributes
// Datasets are chunked by the run's chunks; [output] compression = "deflate" adds shuffle and
// deflate. The file is written under another name (OUT.partial.data, or a temporary name when
// compressed) and renamed when complete.
//
// CSV (small sweeps): one row per point, or per point and frequency when a quantity is on the
// frequency grid; '#' provenance lines above the header.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ringtire/sweep/engine.h>

namespace ringtire::sweeps {

struct Provenance {
  std::string version;
  std::string commit;
  std::string command;
  std::string start_time;  ///< ISO 8601 UTC
  std::string end_time;
};

/// "2026-12-13T17:40:00Z"
std::string iso_time_utc(std::int64_t unix_seconds);

/// The HDF5 output written while the run computes: every chunk of the shard in order, then the
/// provenance and the completion marker (finish()), which makes the file durable and renames it
/// onto `path`. Two modes:
///  - stream (write()): under a temporary name, beside a journal that keeps a copy of every
///    chunk (a compressed output, whose chunk index changes with every chunk). Destroyed without
///    finish() (a stopped or failed run), it removes its temporary file.
///  - store (store(), stored_digest()): the run's data store, at store_path(path), each chunk
///    written once and made durable; the journal (digests mode) records each chunk's digest.
///    Its datasets are preallocated, so a chunk changes raw data only and the flushed file stays
///    readable after a kill. Destroyed without finish() it stays for --resume, which reopens it
///    (`resume`) and recomputes only the chunks whose digests differ.
/// runtime_error "writing 'PATH' failed: REASON" for a failed write.
class Hdf5Writer final : public ChunkSink, public ChunkStore {
 public:
  enum class Mode { stream, store };
  Hdf5Writer(const Plan& plan, const std::string& path, Mode mode = Mode::stream,
             bool resume = false);
  ~Hdf5Writer() override;
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;
  void write(const ChunkData& data) override;
  std::uint64_t store(const ChunkData& data) override;
  std::uint64_t stored_digest(std::size_t chunk) override;
  void sync() override;
  void finish(const Provenance& provenance);
  /// Store mode with `resume`: whether an existing store was reopened (false: made afresh).
  bool reopened() const;
  /// The data store of the output `path` while its run is unfinished: "PATH.partial.data".
  static std::string store_path(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  /// Leaves the file without closing it through HDF5 (after a failure).
  void abandon();
};

/// Whether an Hdf5Writer abandoned its file after a failed write (a full disk): libhdf5's teardown
/// at exit can crash on such a file, so a program should then end with std::_Exit (after
/// flushing its streams), as the ringtire command does.
bool hdf5_files_abandoned();

/// Writes the HDF5 file of a finished journal (every chunk of the shard present).
void write_hdf5(const Plan& plan, const Journal& journal, const std::string& path,
                const Provenance& provenance);
/// Writes the CSV file of a finished journal.
void write_csv(const Plan& plan, const Journal& journal, const std::string& path,
               const Provenance& provenance);
/// Writes the Universal File Format file of a finished journal (output.format = "uff58", every
/// quantity of kind "frf"): for each design point in order, each function one dataset 58 (58b
/// when `binary`), load case = the point index, the point's axis values in ID line 4.
void write_uff58(const Plan& plan, const Journal& journal, const std::string& path,
                 const Provenance& provenance, bool binary);
/// A small HDF5 file of named series and scalars (a command's result, e.g. `ringtire cleat
/// --history FILE.h5`), written by write_hdf5_record. Layout:
///   /                 text attributes (provenance: ringtire_version, command_line, ...)
///   /GROUP            text attributes of the group
///   /GROUP/NAME       float64 dataset, [n] (a series) or scalar, attributes unit, quantity
struct RecordDataset {
  std::string name;
  std::string unit;      ///< "s", "N", "-" (dimensionless)
  std::string quantity;  ///< what it is, in words
  std::vector<double> values;
  bool scalar = false;  ///< a scalar dataset (values[0], one value) instead of a series
};
struct RecordGroup {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<RecordDataset> datasets;
};
struct Hdf5Record {
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<RecordGroup> groups;
};
/// Writes the record to `path` under a temporary name beside it, made durable and renamed onto
/// `path` when complete (a failed write leaves no file). runtime_error "writing 'PATH' failed:
/// REASON" for a failed write.
void write_hdf5_record(const std::string& path, const Hdf5Record& record);

/// Number of CSV data rows the plan would produce.
std::size_t csv_rows(const Plan& plan);

/// Combines the HDF5 files of all shards K/N of one sweep into one file equal to an unsharded
/// run (same datasets and attributes except the command line and times). InputError when the
/// files are not the complete set of shards of one sweep.
void merge_hdf5(const std::vector<std::string>& shard_paths, const std::string& path,
                const std::string& command);

// ---- reading (tests, merge) ---------------------------------------------------------------------

struct DatasetValues {
  std::vector<unsigned long long> dims;
  std::vector<double> values;  ///< complex datasets as re, im pairs
  bool is_complex = false;
  std::size_t stored_bytes = 0;      ///< bytes per stored element (complex128: 16, float32: 4)
  std::vector<std::string> filters;  ///< the dataset's filters in order, e.g. shuffle, deflate
};
DatasetValues read_dataset(const std::string& path, const std::string& name);
std::vector<std::uint8_t> read_status(const std::string& path, const std::string& name);
/// A string attribute of an object ("/", a group or a dataset path); empty when missing.
std::string read_string_attribute(const std::string& path, const std::string& object,
                                  const std::string& attribute);
std::vector<std::string> read_string_list_attribute(const std::string& path,
                                                    const std::string& object,
                                                    const std::string& attribute);
double read_number_attribute(const std::string& path, const std::string& object,
                             const std::string& attribute);

}  // namespace ringtire::sweeps
