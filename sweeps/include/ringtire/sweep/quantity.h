#pragma once
// What a sweep evaluates at each parameter point: the Quantity interface.
//
// A quantity has a name (its dataset), a unit, a fixed number of entries per point (the frequency
// grid, or one entry per natural frequency, or a few derived scalars), real or complex values, and
// evaluate(point, workspace, entries [begin, end), out) -> Status. The engine splits the entries
// into blocks of block_size() and evaluates blocks of different points and quantities in
// parallel, each thread with its own workspace; evaluate() must therefore be a pure function of
// (point, begin, end): the workspace only holds scratch memory and caches (e.g. the model of the
// last point), never state that changes a result.
//
// Each solver plugs in through a small adapter (quantity_modes.cc, ...) that adds its kinds in an
// add_*_quantities() function called by quantity_registry() (an explicit list rather than static
// registrars, which the linker would drop from the static library).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <ringtire/modes.h>
#include <ringtire/sweep/design.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {

/// Outcome of one point of one quantity. Numeric failure is a value, not an abort: the entries of
/// a failed point are NaN and the sweep goes on.
enum class Status : std::uint8_t {
  ok = 0,
  singular = 1,  ///< a non-finite value (e.g. an undamped pole on a grid frequency)
  failed = 2,    ///< the solver could not produce the value (no convergence, missing root)
};
const char* to_string(Status s);
/// "0 = ok, 1 = singular ..." for file attributes.
std::string status_legend();

/// The typed key of one natural frequency entry: order, set and branch, and which of several
/// roots of the same order, set and branch (rank 0: the first in the solver's order, by value;
/// there are two pairs of n = 0 low roots when the free wheel has no rigid root, i.e. without
/// the follower pressure term). Its entry label (root_label) is the column name in the output
/// files: "n=2 low forward", "n=0 low forward #2" for rank 1.
struct RootKey {
  int n = 0;
  FrequencySet set = FrequencySet::low;
  Branch branch = Branch::forward;
  int rank = 0;
};
std::string root_label(const RootKey& key);

/// Per-thread scratch space of one quantity.
class QuantityWorkspace {
 public:
  virtual ~QuantityWorkspace() = default;
};

/// What a quantity builds once per point and shares among the work items of that point, on any
/// thread (e.g. the FRF model with its tail sums): see Quantity::prepare.
class PointState {
 public:
  virtual ~PointState() = default;
};

/// The point being evaluated: its index in the design (usable as a cache key) and parameters.
struct PointContext {
  std::size_t index = 0;
  const PointParams* point = nullptr;
  /// The quantity's prepare() result for this point (null when it prepares nothing).
  const PointState* state = nullptr;
  /// Where a quantity may leave notes on this point for the caller: why it failed, a warning
  /// of the solver. Kept by in-memory runs (ResultDataset::notes); may be null.
  std::vector<std::string>* notes = nullptr;
};

class Quantity {
 public:
  virtual ~Quantity() = default;

  std::string name;         ///< dataset name, unique within a sweep
  std::string kind;         ///< the spec's kind
  std::string unit;         ///< unit of the values, e.g. "rad/s", "m/N"
  std::string description;  ///< the `quantity` attribute, e.g. "natural frequency"
  bool is_complex = false;  ///< complex values are stored as (re, im) pairs
  bool on_frequency_grid = false;  ///< entries are the spec's frequency grid
  std::vector<std::string> columns;  ///< labels of the entries when not on the frequency grid
                                     ///< (of one part when there are parts)
  /// The numeric coordinate of each entry in `columns` where the entries sample a variable
  /// (mode shapes: the angle theta [rad]); empty otherwise.
  std::vector<double> coordinates;
  /// The root (n, set, branch) of each entry in `columns` for the natural-frequency quantities;
  /// empty otherwise.
  std::vector<RootKey> roots;
  /// One evaluation may fill several datasets (e.g. all FRF functions of one model at once):
  /// then the entries are interleaved, entry e belongs to part e % parts.size(), and each part is
  /// written as its own dataset. Empty: the quantity is one dataset (name, unit, description).
  struct Part {
    std::string name;
    std::string unit;
    std::string description;
  };
  std::vector<Part> parts;
  /// NaN marks a missing value (e.g. fewer peaks than asked for), not a numeric failure.
  bool nan_is_missing = false;

  /// Entries per point.
  virtual std::size_t size() const = 0;
  /// Entries evaluated together (a divisor-free hint: the last block may be shorter).
  virtual std::size_t block_size() const { return size(); }
  /// Rough cost of one entry in floating-point operations, for --dry-run estimates.
  virtual double flops_per_entry() const { return 0.0; }
  virtual std::unique_ptr<QuantityWorkspace> make_workspace() const = 0;
  /// Builds the state that every block of the point reads (PointContext::state), once per point
  /// and chunk, before its blocks are evaluated. Thread-safe; the default prepares nothing. An
  /// exception fails every entry of the point, with its message as the point's note.
  virtual std::unique_ptr<PointState> prepare(const PointContext& /*pt*/) const { return nullptr; }
  /// Writes entries [begin, end) of the point into out (end - begin values, or twice that for
  /// complex values as re, im pairs). Must not throw for a numeric failure: return the status.
  virtual Status evaluate(const PointContext& pt, QuantityWorkspace& ws, std::size_t begin,
                          std::size_t end, std::span<double> out) const = 0;

  /// The quantity's own rules on a point (e.g. a contact deflection below R + tau), checked on the
  /// design's extreme points before any work (Design::validate); InputError naming the option,
  /// value, unit and range. Default: none.
  virtual void validate(const PointParams& /*point*/) const {}

  /// Doubles per point in storage.
  std::size_t stored_size() const { return size() * (is_complex ? 2 : 1); }
  /// Number of datasets (1, or the number of parts).
  std::size_t datasets() const { return parts.empty() ? 1 : parts.size(); }
};

using QuantityList = std::vector<std::unique_ptr<Quantity>>;
/// The datasets a quantity writes (its name, or its parts' names).
std::vector<std::string> dataset_names(const Quantity& q);

// ---- the registry of quantity kinds -------------------------------------------------------------

/// Reads a quantity's options with errors naming key and line; build() fails on unused keys.
class QuantityOptions {
 public:
  QuantityOptions(const QuantitySpec& q, const SweepSpec& spec) : q_(q), spec_(spec) {}
  const SweepSpec& spec() const { return spec_; }
  const QuantitySpec& quantity() const { return q_; }
  bool has(const std::string& key) const { return q_.options.count(key) != 0; }
  std::string text(const std::string& key, const std::string& fallback);
  /// One of `allowed`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  int integer(const std::string& key, int fallback, int lo, int hi);
  /// "1,2,3" or a single integer, each in [lo, hi].
  std::vector<int> integer_list(const std::string& key, const std::vector<int>& fallback, int lo,
                                int hi);
  /// InputError "FILE:LINE: quantity 'NAME' (kind K): MESSAGE".
  [[noreturn]] void fail(const std::string& message) const;
  /// Fails for an option that no reader consumed, listing `valid` (every key of the kind).
  void check_all_used(const std::string& valid) const;

 private:
  const QuantitySpec& q_;
  const SweepSpec& spec_;
  std::vector<std::string> used_;
};

struct QuantityKind {
  const char* kind;     ///< e.g. "natural_frequencies"
  const char* summary;  ///< one line for the docs and error messages
  std::function<std::unique_ptr<Quantity>(QuantityOptions&)> build;
  /// Every option key of the kind besides kind and name, for the message of an unknown key.
  const char* options = "";
};
const std::vector<QuantityKind>& quantity_registry();
/// The adapters (one per solver).
void add_mode_quantities(std::vector<QuantityKind>& registry);
void add_frf_quantities(std::vector<QuantityKind>& registry);
void add_contact_quantities(std::vector<QuantityKind>& registry);
void add_patch_quantities(std::vector<QuantityKind>& registry);  ///< quantity_patch.cc
/// "natural_frequencies, lowest_high_set, ..." for messages.
std::string quantity_kinds_list();

/// Builds every quantity of the spec (InputError naming the line of a bad one).
QuantityList build_quantities(const SweepSpec& spec);

}  // namespace ringtire::sweeps
