#include <ringtire/sweep/engine.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <omp.h>
#include <stdexcept>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace ringtire::sweeps {
namespace {

constexpr char kJournalMagic[8] = {'R', 'T', 'S', 'W', 'J', 'R', 'N', '1'};
constexpr std::uint64_t kRecordMagic = 0x4b4e484357535452ULL;  // "RTSWCHNK"
constexpr std::size_t kHeaderBytes = 64;

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ULL;
    }
  }
  void add(const std::string& s) {
    add(s.data(), s.size());
    add("\0", 1);
  }
  void add_u64(std::uint64_t v) { add(&v, sizeof v); }
};

/// Checksum of a record payload: 64-bit words mixed with a multiply-xorshift (fast enough to
/// hash the journal at disk speed; detects torn and stale records, not adversarial edits).
std::uint64_t payload_checksum(const unsigned char* p, std::size_t n, std::uint64_t chunk) {
  std::uint64_t h = 0x243f6a8885a308d3ULL ^ (chunk * 0x9e3779b97f4a7c15ULL) ^ n;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 0xff51afd7ed558ccdULL;
    h ^= h >> 32;
  }
  for (; i < n; ++i) h = (h ^ p[i]) * 0xc4ceb9fe1a85ec53ULL;
  return h ^ (h >> 29);
}

[[noreturn]] void io_fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}

void write_all(int fd, const void* data, std::size_t n, const std::string& path) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      io_fail("writing the checkpoint", path);
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

bool read_at(int fd, void* data, std::size_t n, std::int64_t offset) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::pread(fd, p, n, offset);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
    offset += r;
  }
  return true;
}

std::size_t payload_bytes(const Plan& plan, std::size_t points, JournalMode mode) {
  if (mode == JournalMode::digests) return 8;
  std::size_t bytes = 0;
  for (const auto& q : plan.quantities()) bytes += points * (q->stored_size() * 8 + 1);
  return bytes;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto num = [&](std::string_view t, std::size_t& v) {
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
  };
  if (slash == std::string::npos || !num(std::string_view(text).substr(0, slash), s.index) ||
      !num(std::string_view(text).substr(slash + 1), s.count) || s.count == 0 ||
      s.index >= s.count) {
    throw InputError("--shard '" + text + "' must be K/N with 0 <= K < N, e.g. 0/4");
  }
  return s;
}

std::size_t parse_slurm_shard(const std::string& text) {
  if (text == "slurm") return 0;
  std::size_t n = 0;
  const std::string_view t = std::string_view(text).substr(std::min<std::size_t>(6, text.size()));
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
  if (text.rfind("slurm:", 0) != 0 || t.empty() || ec != std::errc() ||
      ptr != t.data() + t.size() || n == 0) {
    throw InputError("--shard '" + text +
                     "' must be K/N, slurm (the whole job array) or slurm:N (N tasks, "
                     "K = SLURM_ARRAY_TASK_ID in [0, N)), e.g. slurm:8");
  }
  return n;
}

Shard shard_from_slurm(const std::function<const char*(const char*)>& getenv, std::size_t count) {
  auto number = [&](const char* name, bool required, std::size_t& v) {
    const char* text = getenv(name);
    if (text == nullptr || *text == '\0') {
      if (!required) return false;
      throw InputError(std::string("--shard slurm: the environment variable ") + name +
                       " is not set: run it as a task of a Slurm job array (sbatch --array=0-N), "
                       "or give --shard K/N");
    }
    const std::string_view t(text);
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size()) {
      throw InputError(std::string("--shard slurm: ") + name + " = '" + text +
                       "' is not a non-negative integer");
    }
    return true;
  };
  std::size_t id = 0, lo = 0, hi = 0, tasks = 0;
  number("SLURM_ARRAY_TASK_ID", true, id);
  if (count > 0) {
    if (id >= count) {
      throw InputError("--shard slurm:" + std::to_string(count) +
                       ": SLURM_ARRAY_TASK_ID = " + std::to_string(id) +
                       " is out of range: allowed [0, " + std::to_string(count - 1) + "]");
    }
    return Shard{id, count};
  }
  number("SLURM_ARRAY_TASK_MIN", true, lo);
  number("SLURM_ARRAY_TASK_MAX", true, hi);
  if (hi < lo || id < lo || id > hi) {
    throw InputError("--shard slurm: SLURM_ARRAY_TASK_ID = " + std::to_string(id) +
                     " is out of range: allowed [SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_MAX] = [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (number("SLURM_ARRAY_TASK_COUNT", false, tasks) && tasks != hi - lo + 1) {
    throw InputError("--shard slurm: the array has " + std::to_string(tasks) + " tasks on [" +
                     std::to_string(lo) + ", " + std::to_string(hi) +
                     "] (SLURM_ARRAY_TASK_COUNT, _MIN, _MAX): an array with gaps would leave "
                     "shards uncomputed; submit a contiguous range such as --array=0-" +
                     std::to_string(tasks - 1) + ", or give --shard slurm:N");
  }
  return Shard{id - lo, hi - lo + 1};
}

std::string shard_file_path(const std::string& output, Shard shard) {
  const std::filesystem::path out(output);
  const std::string width = std::to_string(shard.count - 1);
  std::string k = std::to_string(shard.index);
  k.insert(0, width.size() - std::min(width.size(), k.size()), '0');
  std::filesystem::path p = out;
  p.replace_filename(out.stem().string() + ".shard-" + k + "-of-" + std::to_string(shard.count) +
                     out.extension().string());
  return p.string();
}

// ---- plan ---------------------------------------------------------------------------------------

Plan::Plan(const SweepSpec& spec, Shard shard, const std::string& code_version)
    : spec_(&spec), design_(spec), quantities_(build_quantities(spec)), shard_(shard) {
  design_.validate([this, &spec](const PointParams& pt) {
    for (std::size_t k = 0; k < quantities_.size(); ++k) {
      try {
        quantities_[k]->validate(pt);
      } catch (const InputError& e) {
        throw InputError("quantity '" + quantities_[k]->name + "' (" + spec.source_name + ":" +
                         std::to_string(spec.quantities[k].line) + "): " + e.what());
      }
    }
  });
  const std::size_t per_point = std::max<std::size_t>(1, doubles_per_point());
  if (spec.chunk_points != 0) {
    chunk_points_ = spec.chunk_points;
  } else {
    chunk_points_ = std::max<std::size_t>(1, kTargetChunkDoubles / per_point);
    const double flops = flops_per_point();
    if (flops > 0.0) {
      chunk_points_ = std::min(chunk_points_, std::max<std::size_t>(
                                                  1, static_cast<std::size_t>(kTargetChunkFlops / flops)));
    }
  }
  // A chunk is held in memory (and written as one checkpoint record): bound it.
  const double chunk_bytes = static_cast<double>(chunk_points_) * static_cast<double>(per_point) * 8.0;
  if (chunk_bytes > kMaxChunkBytes) {
    throw InputError(spec.source_name + ": design.chunk_points = " + std::to_string(chunk_points_) +
                     " makes a checkpoint chunk of " + std::to_string(chunk_bytes / 1e9) +
                     " GB (" + std::to_string(per_point) + " values per point); at most " +
                     std::to_string(kMaxChunkBytes / 1e9) + " GB: use a smaller chunk_points");
  }
  total_chunks_ = (design_.size() + chunk_points_ - 1) / chunk_points_;
  if (shard.count > total_chunks_ && total_chunks_ > 0) {
    throw InputError("--shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                     ": the sweep has only " + std::to_string(total_chunks_) +
                     " chunks; use at most that many shards (or a smaller design.chunk_points)");
  }
  chunk_begin_ = shard.index * total_chunks_ / shard.count;
  chunk_end_ = (shard.index + 1) * total_chunks_ / shard.count;

  Fnv f;
  f.add(spec.text);
  f.add(spec.preset_name);
  for (const auto& info : param_table()) {
    const double v = spec.base.*(info.field);
    f.add(&v, sizeof v);
  }
  f.add(code_version);
  f.add_u64(chunk_points_);
  f.add_u64(design_.size());
  fingerprint_ = f.h;
}

std::size_t Plan::chunk_first_point(std::size_t chunk) const {
  return std::min(chunk * chunk_points_, design_.size());
}
std::size_t Plan::chunk_size(std::size_t chunk) const {
  return chunk_first_point(chunk + 1) - chunk_first_point(chunk);
}

std::size_t Plan::doubles_per_point() const {
  std::size_t n = 0;
  for (const auto& q : quantities_) n += q->stored_size();
  return n;
}
std::size_t Plan::entries_per_point() const {
  std::size_t n = 0;
  for (const auto& q : quantities_) n += q->size();
  return n;
}
double Plan::flops_per_point() const {
  double f = 0.0;
  for (const auto& q : quantities_) f += q->flops_per_entry() * static_cast<double>(q->size());
  return f;
}

// ---- evaluation ---------------------------------------------------------------------------------

ChunkEvaluator::ChunkEvaluator(const Plan& plan, int threads)
    : plan_(plan), threads_(std::max(1, threads)) {
  workspaces_.resize(static_cast<std::size_t>(threads_));
  for (auto& per_thread : workspaces_) {
    for (const auto& q : plan.quantities()) per_thread.push_back(q->make_workspace());
  }
}

void ChunkEvaluator::compute(std::size_t chunk, ChunkData& out, int threads) {
  const int team = threads > 0 ? std::min(threads, threads_) : threads_;
  const auto& qs = plan_.quantities();
  out.chunk = chunk;
  out.point_begin = plan_.chunk_first_point(chunk);
  out.points = plan_.chunk_size(chunk);
  out.values.resize(qs.size());
  out.status.resize(qs.size());
  out.notes.resize(qs.size());
  points_.resize(out.points);
  for (std::size_t p = 0; p < out.points; ++p) points_[p] = plan_.design().point(out.point_begin + p);

  // Items in (point, quantity, block) order: consecutive items of one thread usually share a
  // point, so a quantity can reuse the model it built for that point.
  items_.clear();
  for (std::size_t p = 0; p < out.points; ++p) {
    for (std::size_t q = 0; q < qs.size(); ++q) {
      const std::size_t n = qs[q]->size();
      const std::size_t block = std::max<std::size_t>(1, qs[q]->block_size());
      for (std::size_t b = 0; b < n; b += block) items_.push_back({p, q, b, std::min(n, b + block)});
    }
  }
  for (std::size_t q = 0; q < qs.size(); ++q) {
    out.values[q].assign(out.points * qs[q]->stored_size(), 0.0);
    out.status[q].assign(out.points, 0);
    out.notes[q].assign(out.points, {});
  }
  item_status_.assign(items_.size(), 0);
  item_notes_.assign(items_.size(), {});

  // Pass 1: each point's shared state (the FRF model), one (point, quantity) per iteration.
  const std::size_t nq = qs.size();
  states_.clear();
  states_.resize(out.points * nq);
  state_errors_.assign(out.points * nq, {});
  const auto n_states = static_cast<std::ptrdiff_t>(states_.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::ptrdiff_t i = 0; i < n_states; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::size_t p = k / nq;
    try {
      states_[k] = qs[k % nq]->prepare({out.point_begin + p, &points_[p], nullptr, nullptr});
    } catch (const std::exception& e) {
      state_errors_[k] = e.what();
      if (state_errors_[k].empty()) state_errors_[k] = "failed";
    } catch (...) {
      state_errors_[k] = "failed";
    }
  }

  // Pass 2: the blocks.
  const auto n_items = static_cast<std::ptrdiff_t>(items_.size());
  // schedule(dynamic): items differ in cost (a natural-frequency point vs an FRF block); the
  // assignment of items to threads varies from run to run, but each item's result depends on the
  // item alone, so the output does not.
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::ptrdiff_t it = 0; it < n_items; ++it) {
    const Item& item = items_[static_cast<std::size_t>(it)];
    const Quantity& q = *qs[item.quantity];
    const std::size_t width = q.is_complex ? 2 : 1;
    double* slot = out.values[item.quantity].data() + item.point * q.stored_size() +
                   item.begin * width;
    const std::span<double> dest(slot, (item.end - item.begin) * width);
    QuantityWorkspace& ws =
        *workspaces_[static_cast<std::size_t>(omp_get_thread_num())][item.quantity];
    Status s = Status::ok;
    auto& notes = item_notes_[static_cast<std::size_t>(it)];
    const std::size_t k = item.point * nq + item.quantity;
    try {
      if (!state_errors_[k].empty()) {
        if (item.begin == 0) notes.push_back(state_errors_[k]);  // once per point
        s = Status::failed;
      } else {
        s = q.evaluate(
            {out.point_begin + item.point, &points_[item.point], states_[k].get(), &notes}, ws,
            item.begin, item.end, dest);
      }
    } catch (const std::exception& e) {
      notes.emplace_back(e.what());
      s = Status::failed;
    } catch (...) {
      s = Status::failed;
    }
    if (s == Status::failed) {
      std::fill(dest.begin(), dest.end(), std::numeric_limits<double>::quiet_NaN());
    } else if (s == Status::ok && !q.nan_is_missing &&
               !std::all_of(dest.begin(), dest.end(), [](double v) { return std::isfinite(v); })) {
      s = Status::singular;
    }
    item_status_[static_cast<std::size_t>(it)] = static_cast<std::uint8_t>(s);
  }
  for (std::size_t i = 0; i < items_.size(); ++i) {
    auto& st = out.status[items_[i].quantity][items_[i].point];
    st = std::max(st, item_status_[i]);
    auto& notes = out.notes[items_[i].quantity][items_[i].point];
    notes.insert(notes.end(), item_notes_[i].begin(), item_notes_[i].end());
  }
}

// ---- journal ------------------------------------------------------------------------------------

namespace {

/// Takes the advisory write lock of the whole checkpoint (fcntl, released when the process ends,
/// however it ends). InputError naming the running process when another run holds it.
void lock_checkpoint(int fd, const std::string& path) {
  struct flock lk {};
  lk.l_type = F_WRLCK;
  lk.l_whence = SEEK_SET;
  if (::fcntl(fd, F_SETLK, &lk) == 0) return;
  const int err = errno;
  struct flock probe {};
  probe.l_type = F_WRLCK;
  probe.l_whence = SEEK_SET;
  if ((err == EACCES || err == EAGAIN) && ::fcntl(fd, F_GETLK, &probe) == 0 &&
      probe.l_type != F_UNLCK) {
    ::close(fd);
    throw InputError("the checkpoint '" + path + "' is in use by another ringtire run (pid " +
                     std::to_string(probe.l_pid) +
                     "): wait for it to finish, or stop it, before starting or resuming this "
                     "output");
  }
  ::close(fd);
  errno = err;
  io_fail("cannot lock the checkpoint", path);
}

}  // namespace

long Journal::lock_holder(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  struct flock probe {};
  probe.l_type = F_WRLCK;
  probe.l_whence = SEEK_SET;
  const bool held = ::fcntl(fd, F_GETLK, &probe) == 0 && probe.l_type != F_UNLCK;
  ::close(fd);
  return held ? static_cast<long>(probe.l_pid) : 0;
}

Journal Journal::create(const std::string& path, const Plan& plan, std::int64_t start_time_s,
                        JournalMode mode) {
  Journal j;
  j.path_ = path;
  j.plan_ = &plan;
  j.mode_ = mode;
  j.start_time_s_ = start_time_s;
  j.offset_.assign(plan.chunk_end() - plan.chunk_begin(), -1);
  j.digest_.assign(j.offset_.size(), 0);
  // Opened once, locked, then emptied: a second run started at the same instant finds the lock
  // and is refused before it can truncate the first run's records.
  j.fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (j.fd_ < 0) io_fail("cannot create the checkpoint", path);
  lock_checkpoint(j.fd_, path);
  if (::ftruncate(j.fd_, 0) != 0) io_fail("cannot create the checkpoint", path);
  unsigned char header[kHeaderBytes] = {};
  std::memcpy(header, kJournalMagic, 8);
  const std::uint64_t fields[6] = {plan.fingerprint(),
                                   plan.total_chunks(),
                                   plan.shard().index,
                                   plan.shard().count,
                                   static_cast<std::uint64_t>(start_time_s),
                                   static_cast<std::uint64_t>(mode)};
  std::memcpy(header + 8, fields, sizeof fields);
  write_all(j.fd_, header, sizeof header, path);
  if (::fdatasync(j.fd_) != 0) io_fail("cannot flush the checkpoint", path);
  j.remember_identity();
  return j;
}

namespace {

/// Walks the intact records of a checkpoint from its header on and calls on_record(chunk, offset
/// of the payload, payload) for each; returns the end of the last intact record (a torn or
/// foreign tail starts there).
template <class F>
std::int64_t scan_records(int fd, std::int64_t size, const Plan& plan, JournalMode mode,
                          F&& on_record) {
  std::int64_t pos = kHeaderBytes;
  std::vector<unsigned char> buf;
  while (true) {
    std::uint64_t head[3];
    if (pos + static_cast<std::int64_t>(sizeof head) > size ||
        !read_at(fd, head, sizeof head, pos) || head[0] != kRecordMagic) {
      break;
    }
    const std::uint64_t chunk = head[1];
    const std::uint64_t length = head[2];
    if (chunk < plan.chunk_begin() || chunk >= plan.chunk_end() ||
        length != payload_bytes(plan, plan.chunk_size(chunk), mode) ||
        pos + static_cast<std::int64_t>(sizeof head + length + 8) > size) {
      break;
    }
    buf.resize(length + 8);
    if (!read_at(fd, buf.data(), buf.size(), pos + static_cast<std::int64_t>(sizeof head))) break;
    std::uint64_t sum;
    std::memcpy(&sum, buf.data() + length, 8);
    if (sum != payload_checksum(buf.data(), length, chunk)) break;
    on_record(chunk, pos + static_cast<std::int64_t>(sizeof head), buf.data());
    pos += static_cast<std::int64_t>(sizeof head + length + 8);
  }
  return pos;
}

}  // namespace

Journal::State Journal::inspect(const std::string& path, const Plan& plan) {
  State out;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    out.mismatch = std::string("cannot open it (") + std::strerror(errno) + ")";
    return out;
  }
  struct stat st {};
  unsigned char header[kHeaderBytes];
  std::uint64_t fields[6];
  if (::fstat(fd, &st) != 0 || !read_at(fd, header, sizeof header, 0) ||
      std::memcmp(header, kJournalMagic, 8) != 0) {
    ::close(fd);
    out.mismatch = "not a ringtire sweep checkpoint";
    return out;
  }
  std::memcpy(fields, header + 8, sizeof fields);
  out.modified_time_s = static_cast<std::int64_t>(st.st_mtime);
  out.start_time_s = static_cast<std::int64_t>(fields[4]);
  if (fields[0] != plan.fingerprint() || fields[1] != plan.total_chunks()) {
    out.mismatch = "written for a different spec, base parameters or ringtire build";
  } else if (fields[2] != plan.shard().index || fields[3] != plan.shard().count) {
    out.mismatch =
        "belongs to shard " + std::to_string(fields[2]) + "/" + std::to_string(fields[3]);
  } else if (fields[5] > static_cast<std::uint64_t>(JournalMode::digests)) {
    out.mismatch = "an unknown checkpoint mode";
  } else {
    out.matches = true;
    std::vector<bool> done(plan.chunk_end() - plan.chunk_begin(), false);
    scan_records(fd, st.st_size, plan, static_cast<JournalMode>(fields[5]),
                 [&](std::uint64_t chunk, std::int64_t, const unsigned char*) {
                   done[chunk - plan.chunk_begin()] = true;
                 });
    for (std::size_t c = 0; c < done.size(); ++c) {
      if (!done[c]) continue;
      ++out.chunks_done;
      out.points_done += plan.chunk_size(plan.chunk_begin() + c);
    }
  }
  ::close(fd);
  return out;
}

Journal Journal::open_for_resume(const std::string& path, const Plan& plan, JournalMode mode) {
  Journal j;
  j.path_ = path;
  j.plan_ = &plan;
  j.mode_ = mode;
  j.offset_.assign(plan.chunk_end() - plan.chunk_begin(), -1);
  j.digest_.assign(j.offset_.size(), 0);
  j.fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (j.fd_ < 0) {
    throw InputError("--resume: no checkpoint '" + path + "' to resume (" + std::strerror(errno) +
                     ")");
  }
  lock_checkpoint(j.fd_, path);
  j.remember_identity();
  unsigned char header[kHeaderBytes];
  std::uint64_t fields[6];
  if (!read_at(j.fd_, header, sizeof header, 0) || std::memcmp(header, kJournalMagic, 8) != 0) {
    throw InputError("--resume: '" + path + "' is not a ringtire sweep checkpoint");
  }
  std::memcpy(fields, header + 8, sizeof fields);
  if (fields[0] != plan.fingerprint() || fields[1] != plan.total_chunks()) {
    throw InputError("--resume: the checkpoint '" + path +
                     "' was written for a different spec, base parameters or ringtire build; "
                     "delete it to start afresh");
  }
  if (fields[2] != plan.shard().index || fields[3] != plan.shard().count) {
    throw InputError("--resume: the checkpoint '" + path + "' belongs to shard " +
                     std::to_string(fields[2]) + "/" + std::to_string(fields[3]));
  }
  j.start_time_s_ = static_cast<std::int64_t>(fields[4]);
  if (fields[5] != static_cast<std::uint64_t>(mode)) {
    throw InputError("--resume: the checkpoint '" + path + "' was written " +
                     (fields[5] == static_cast<std::uint64_t>(JournalMode::digests)
                          ? "beside an uncompressed HDF5 output"
                          : "with a copy of every chunk (a CSV or compressed HDF5 output)") +
                     ", not for this output; delete it to start afresh");
  }

  struct stat st {};
  if (::fstat(j.fd_, &st) != 0) io_fail("cannot inspect the checkpoint", path);
  const std::int64_t pos =
      scan_records(j.fd_, st.st_size, plan, mode,
                   [&](std::uint64_t chunk, std::int64_t payload, const unsigned char* data) {
                     j.offset_[chunk - plan.chunk_begin()] = payload;
                     if (mode == JournalMode::digests)
                       std::memcpy(&j.digest_[chunk - plan.chunk_begin()], data, 8);
                   });
  if (pos < st.st_size) {
    // A record torn by a kill during its write: cut it off so appends continue cleanly.
    if (::ftruncate(j.fd_, pos) != 0 || ::fdatasync(j.fd_) != 0) {
      io_fail("cannot repair the checkpoint", path);
    }
  }
  return j;
}

Journal::Journal(Journal&& o) noexcept
    : path_(std::move(o.path_)),
      fd_(o.fd_),
      plan_(o.plan_),
      mode_(o.mode_),
      start_time_s_(o.start_time_s_),
      offset_(std::move(o.offset_)),
      digest_(std::move(o.digest_)),
      dev_(o.dev_),
      ino_(o.ino_) {
  o.fd_ = -1;
}
Journal& Journal::operator=(Journal&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(o.path_);
    fd_ = o.fd_;
    plan_ = o.plan_;
    mode_ = o.mode_;
    start_time_s_ = o.start_time_s_;
    offset_ = std::move(o.offset_);
    digest_ = std::move(o.digest_);
    dev_ = o.dev_;
    ino_ = o.ino_;
    o.fd_ = -1;
  }
  return *this;
}
Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::remember_identity() {
  struct stat st {};
  if (::fstat(fd_, &st) != 0) io_fail("cannot inspect the checkpoint", path_);
  dev_ = static_cast<std::uint64_t>(st.st_dev);
  ino_ = static_cast<std::uint64_t>(st.st_ino);
}

void Journal::check_identity() const {
  struct stat st {};
  const bool same = ::stat(path_.c_str(), &st) == 0 &&
                    static_cast<std::uint64_t>(st.st_dev) == dev_ &&
                    static_cast<std::uint64_t>(st.st_ino) == ino_;
  if (!same) {
    throw std::runtime_error(
        "the checkpoint '" + path_ +
        "' was deleted or replaced while this run was writing it, so the run can no longer be "
        "resumed or protected from a second run; stopped without writing the output");
  }
}

bool Journal::has(std::size_t chunk) const {
  return chunk >= plan_->chunk_begin() && chunk < plan_->chunk_end() &&
         offset_[chunk - plan_->chunk_begin()] >= 0;
}
std::size_t Journal::chunks_done() const {
  return static_cast<std::size_t>(
      std::count_if(offset_.begin(), offset_.end(), [](std::int64_t o) { return o >= 0; }));
}

void Journal::append(const ChunkData& data) {
  if (mode_ != JournalMode::payload) throw std::logic_error("Journal::append in digests mode");
  const std::size_t length = payload_bytes(*plan_, data.points, mode_);
  record_.resize(24 + length + 8);
  std::size_t pos = 24;
  for (std::size_t q = 0; q < data.values.size(); ++q) {
    std::memcpy(record_.data() + pos, data.values[q].data(), data.values[q].size() * 8);
    pos += data.values[q].size() * 8;
    std::memcpy(record_.data() + pos, data.status[q].data(), data.status[q].size());
    pos += data.status[q].size();
  }
  write_record(data.chunk, length);
}

void Journal::append_digest(std::size_t chunk, std::uint64_t digest) {
  if (mode_ != JournalMode::digests)
    throw std::logic_error("Journal::append_digest in payload mode");
  record_.resize(24 + 8 + 8);
  std::memcpy(record_.data() + 24, &digest, 8);
  write_record(chunk, 8);
  digest_[chunk - plan_->chunk_begin()] = digest;
}

/// Frames the payload in record_[24, 24 + length) and appends the record (durable at sync()).
void Journal::write_record(std::size_t chunk, std::size_t length) {
  std::vector<unsigned char>& rec = record_;
  const std::uint64_t head[3] = {kRecordMagic, chunk, length};
  std::memcpy(rec.data(), head, sizeof head);
  const std::uint64_t sum = payload_checksum(rec.data() + 24, length, chunk);
  std::memcpy(rec.data() + 24 + length, &sum, 8);
  check_identity();
  struct stat st {};
  if (::fstat(fd_, &st) != 0) io_fail("cannot inspect the checkpoint", path_);
  write_all(fd_, rec.data(), rec.size(), path_);
  offset_[chunk - plan_->chunk_begin()] = st.st_size + 24;
}

void Journal::sync() {
  if (::fdatasync(fd_) != 0) io_fail("cannot flush the checkpoint", path_);
}

std::uint64_t Journal::digest(std::size_t chunk) const {
  if (!has(chunk) || mode_ != JournalMode::digests) {
    throw std::logic_error("chunk " + std::to_string(chunk) + " has no digest in the checkpoint");
  }
  return digest_[chunk - plan_->chunk_begin()];
}

void Journal::forget(std::size_t chunk) {
  if (has(chunk)) offset_[chunk - plan_->chunk_begin()] = -1;
}

void Journal::read(std::size_t chunk, ChunkData& out) const {
  if (mode_ != JournalMode::payload) throw std::logic_error("Journal::read in digests mode");
  if (!has(chunk)) throw std::logic_error("chunk " + std::to_string(chunk) + " not in checkpoint");
  const auto& qs = plan_->quantities();
  out.chunk = chunk;
  out.point_begin = plan_->chunk_first_point(chunk);
  out.points = plan_->chunk_size(chunk);
  out.values.resize(qs.size());
  out.status.resize(qs.size());
  out.notes.resize(qs.size());
  std::int64_t pos = offset_[chunk - plan_->chunk_begin()];
  for (std::size_t q = 0; q < qs.size(); ++q) {
    out.values[q].resize(out.points * qs[q]->stored_size());
    out.status[q].resize(out.points);
    out.notes[q].assign(out.points, {});  // notes are not journaled
    if (!read_at(fd_, out.values[q].data(), out.values[q].size() * 8, pos)) {
      io_fail("cannot read the checkpoint", path_);
    }
    pos += static_cast<std::int64_t>(out.values[q].size() * 8);
    if (!read_at(fd_, out.status[q].data(), out.status[q].size(), pos)) {
      io_fail("cannot read the checkpoint", path_);
    }
    pos += static_cast<std::int64_t>(out.status[q].size());
  }
}

// ---- run ----------------------------------------------------------------------------------------

namespace {

/// The run's writer thread: appends each computed chunk to the journal and hands every chunk to
/// the sink (or stores it and journals its digest), in the order submitted, while the caller
/// computes the next one. One chunk waits at
/// most; the three buffers (the caller's, the waiting one, the one being written) are recycled.
class ChunkWriter {
 public:
  ChunkWriter(Journal& journal, ChunkSink* sink, ChunkStore* store)
      : journal_(journal), sink_(sink), store_(store), thread_([this] { loop(); }) {}
  ~ChunkWriter() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  ChunkWriter(const ChunkWriter&) = delete;
  ChunkWriter& operator=(const ChunkWriter&) = delete;

  /// Hands over a computed chunk (computed = true) or the number of a chunk to copy from the
  /// journal to the sink; `data` comes back as an empty buffer to fill next. Rethrows the error
  /// of an earlier write.
  void submit(ChunkData& data, bool computed) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return !pending_ || error_; });
    if (error_) std::rethrow_exception(error_);
    // the slot holds the buffer the writer finished with last: it comes back to the caller
    std::swap(slot_, data);
    pending_ = true;
    pending_computed_ = computed;
    cv_.notify_all();
  }
  /// The writer's time on the last computed chunk it wrote [s].
  double last_busy_s() {
    std::lock_guard lock(mutex_);
    return last_busy_s_;
  }
  /// The writer's time on all computed chunks it wrote [s].
  double total_busy_s() {
    std::lock_guard lock(mutex_);
    return total_busy_s_;
  }
  /// Waits until every submitted chunk is written and durable; rethrows a write error.
  void drain() {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return (!pending_ && !busy_) || error_; });
    if (error_) std::rethrow_exception(error_);
    sync_if_due(true);
  }

 private:
  /// Makes the chunks written so far durable (the store's data first, then the journal's records
  /// that refer to it), at most every kSyncInterval: a disk sync per chunk would bound the run
  /// by the disk's latency. A kill loses nothing (the records are in the page cache); a crash of
  /// the machine loses at most the chunks of the last interval, which resume computes again
  /// (torn records are cut off, stored chunks are checked against their digests).
  void sync_if_due(bool now) {
    const auto t = std::chrono::steady_clock::now();
    if (!now && t - last_sync_ < kSyncInterval) return;
    if (store_ != nullptr) store_->sync();
    journal_.sync();
    last_sync_ = t;
  }
  static constexpr std::chrono::milliseconds kSyncInterval{1000};
  std::chrono::steady_clock::time_point last_sync_ = std::chrono::steady_clock::now();

  void loop() {
    ChunkData work;
    for (;;) {
      bool computed = false;
      {
        std::unique_lock lock(mutex_);
        cv_.wait(lock, [this] { return pending_ || closing_; });
        if (!pending_) return;
        std::swap(work, slot_);
        computed = pending_computed_;
        pending_ = false;
        busy_ = true;
        cv_.notify_all();
      }
      const auto t0 = std::chrono::steady_clock::now();
      try {
        if (!error_) {
          if (store_ != nullptr) {
            // written once, into the store; the journal records its digest
            journal_.append_digest(work.chunk, store_->store(work));
          } else {
            if (computed) {
              journal_.append(work);
            } else {
              journal_.read(work.chunk, work);
            }
            if (sink_ != nullptr) sink_->write(work);
          }
          if (computed) sync_if_due(false);
        }
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
      }
      const double busy =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard lock(mutex_);
      if (computed) {
        last_busy_s_ = busy;
        total_busy_s_ += busy;
      }
      busy_ = false;
      cv_.notify_all();
    }
  }

  Journal& journal_;
  ChunkSink* sink_;
  ChunkStore* store_;
  std::mutex mutex_;
  std::condition_variable cv_;
  ChunkData slot_;
  bool pending_ = false, pending_computed_ = false, busy_ = false, closing_ = false;
  double last_busy_s_ = 0.0, total_busy_s_ = 0.0;
  std::exception_ptr error_;
  std::thread thread_;  // last: started when everything above exists
};

}  // namespace

RunOutcome run_chunks(const Plan& plan, Journal& journal, const RunOptions& options) {
  RunOutcome outcome;
  const bool digests = journal.mode() == JournalMode::digests;
  if (digests != (options.store != nullptr)) {
    throw std::logic_error("run_chunks: a journal in digests mode needs a store, and only it");
  }
  if (digests) {
    // Each journaled chunk must be in the store as it was recorded: a chunk that a kill tore, or
    // a store that was replaced or lost, is computed again rather than trusted.
    for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
      if (journal.has(c) && options.store->stored_digest(c) != journal.digest(c)) {
        journal.forget(c);
        ++outcome.chunks_redone;
      }
    }
  }
  // A run whose chunks are computed elsewhere needs no workspaces here.
  std::optional<ChunkEvaluator> evaluator;
  if (options.source == nullptr) evaluator.emplace(plan, options.threads);
  ChunkData data;
  Progress progress;
  progress.chunks_total = plan.chunk_end() - plan.chunk_begin();
  progress.points_total = plan.point_end() - plan.point_begin();
  for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
    if (journal.has(c)) {
      ++outcome.chunks_reused;
      ++progress.chunks_done;
      progress.points_done += plan.chunk_size(c);
    }
  }
  if (options.source != nullptr) {
    std::vector<std::size_t> to_compute;
    for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
      if (!journal.has(c)) to_compute.push_back(c);
    }
    options.source->begin(to_compute);
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (options.progress) options.progress(progress);
  ChunkWriter writer(journal, options.sink, options.store);
  // The writer thread needs a core of its own when writing a chunk takes about as long as
  // computing it: with every core computing, the OpenMP threads (which spin while they wait at
  // the end of each loop) and the writer take turns, and the run is slower than on one core
  // fewer. So when the run uses every core and the writer's time per chunk is at least the
  // compute time per chunk on all of them, the next chunk is computed on one core fewer: the run
  // is bound by its writer either way (the results do not depend on the number of threads).
  const int threads = std::max(1, options.threads);
  const bool writer_shares_cores = options.source == nullptr && threads >= 2 &&
                                   threads >= omp_get_num_procs() &&
                                   (options.sink != nullptr || options.store != nullptr);
  int active = threads;
  double compute_cpu_s = 0.0;  // of the last chunk: wall time x threads
  for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
    if (journal.has(c)) {
      if (options.sink != nullptr && !digests) {
        data.chunk = c;
        writer.submit(data, false);
      }
      continue;
    }
    if ((options.stop != nullptr && options.stop->load()) ||
        (options.stop_after_chunks != 0 && outcome.chunks_computed >= options.stop_after_chunks)) {
      writer.drain();
      outcome.writer_s = writer.total_busy_s();
      return outcome;
    }
    const auto tc = std::chrono::steady_clock::now();
    if (options.source != nullptr) {
      options.source->next(data);
      if (data.chunk != c) {
        throw std::logic_error("run_chunks: the chunk source returned chunk " +
                               std::to_string(data.chunk) + " for chunk " + std::to_string(c));
      }
    } else {
      evaluator->compute(c, data, active);
    }
    compute_cpu_s =
        active * std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
    const std::size_t points = data.points;
    writer.submit(data, true);
    if (writer_shares_cores) {
      active = writer.last_busy_s() * threads >= compute_cpu_s ? threads - 1 : threads;
    }
    ++outcome.chunks_computed;
    ++progress.chunks_done;
    progress.points_done += points;
    progress.points_this_run += points;
    progress.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.progress) options.progress(progress);
  }
  writer.drain();
  outcome.complete = true;
  outcome.writer_s = writer.total_busy_s();
  return outcome;
}

}  // namespace ringtire::sweeps
