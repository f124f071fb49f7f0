#include <ringtire/sweep/output.h>
#include <ringtire/table.h>

#include <H5Cpp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sweeps/files.h"

namespace ringtire::sweeps {
namespace {

const H5::StrType& string_type() {
  static const H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  return t;
}

/// A complex number as the compound {r, i} of two `part`s (numpy's complex128 / complex64).
H5::CompType complex_of(const H5::PredType& part, std::size_t bytes) {
  H5::CompType t(2 * bytes);
  t.insertMember("r", 0, part);
  t.insertMember("i", bytes, part);
  return t;
}
H5::CompType complex_type() { return complex_of(H5::PredType::NATIVE_DOUBLE, sizeof(double)); }

void attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  H5::Attribute a = obj.createAttribute(name, string_type(), H5::DataSpace(H5S_SCALAR));
  a.write(string_type(), value);
}
void attr(H5::H5Object& obj, const std::string& name, const char* value) {
  attr(obj, name, std::string(value));
}
void attr(H5::H5Object& obj, const std::string& name, double value) {
  H5::Attribute a =
      obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}
void attr_int(H5::H5Object& obj, const std::string& name, long long value) {
  H5::Attribute a =
      obj.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_LLONG, &value);
}
void attr(H5::H5Object& obj, const std::string& name, const std::vector<std::string>& values) {
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  const hsize_t n = values.size();
  H5::Attribute a = obj.createAttribute(name, string_type(), H5::DataSpace(1, &n));
  a.write(string_type(), ptrs.data());
}

void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v,
                  const std::string& unit, const std::string& quantity) {
  const hsize_t n = v.size();
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &n));
  ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  attr(ds, "unit", unit);
  attr(ds, "quantity", quantity);
}

/// A dataset whose leading dimension is the point index, chunked by rows and extensible along
/// that dimension (so that sweep-merge can append the rows of further shards).
void write_rows(H5::DataSet& ds, const void* data, const H5::DataType& memtype, hsize_t row0,
                hsize_t rows, hsize_t cols, bool matrix) {
  if (rows == 0) return;
  H5::DataSpace fs = ds.getSpace();
  const hsize_t start[2] = {row0, 0};
  const hsize_t count[2] = {rows, cols};
  const int rank = matrix ? 2 : 1;
  fs.selectHyperslab(H5S_SELECT_SET, count, start);
  H5::DataSpace ms(rank, count);
  ds.write(data, memtype, ms, fs);
}

std::string help_of(const std::string& param) {
  if (param == kOmegaKey) return "rotating speed";
  const ParamInfo* info = find_param(param);
  return info ? info->help : param;
}

/// "writing 'PATH' failed: DETAIL (REASON)" for an HDF5 failure; errno, when HDF5 left one, is the
/// operating system's reason (a full disk, a file-size limit).
[[noreturn]] void hdf5_fail(const std::string& path, const H5::Exception& e) {
  const int err = errno;
  throw std::runtime_error("writing '" + path + "' failed: " + e.getDetailMsg() +
                           (err != 0 ? " (" + files::errno_text(err) + ")" : ""));
}

/// One output dataset: a quantity, or one part of a quantity with parts (interleaved entries).
struct View {
  std::size_t q;
  std::string name, unit, description;
  std::size_t stride = 1, offset = 0;  ///< entry e of the dataset is entry e * stride + offset
  std::size_t entries = 0;             ///< per point
};
std::vector<View> views(const QuantityList& qs) {
  std::vector<View> out;
  for (std::size_t q = 0; q < qs.size(); ++q) {
    const Quantity& Q = *qs[q];
    if (Q.parts.empty()) {
      out.push_back({q, Q.name, Q.unit, Q.description, 1, 0, Q.size()});
    } else {
      for (std::size_t k = 0; k < Q.parts.size(); ++k) {
        out.push_back({q, Q.parts[k].name, Q.parts[k].unit, Q.parts[k].description,
                       Q.parts.size(), k, Q.size() / Q.parts.size()});
      }
    }
  }
  return out;
}

/// Removes the temporary file unless committed.
struct TempGuard {
  std::string path;
  bool committed = false;
  ~TempGuard() {
    if (!committed) std::remove(path.c_str());
  }
};

}  // namespace

std::string iso_time_utc(std::int64_t unix_seconds) {
  const std::time_t t = static_cast<std::time_t>(unix_seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

namespace {

/// The root attributes: format, spec, provenance, fingerprint and shard.
void write_root_attributes(H5::H5File& file, const Plan& plan, const Provenance& prov) {
  const SweepSpec& spec = plan.spec();
  attr(file, "format", "ringtire-sweep");
  attr_int(file, "format_version", 1);
  attr(file, "spec", spec.text);
  attr(file, "spec_file", spec.source_name);
  attr(file, "design", to_string(spec.design));
  attr_int(file, "n_points", static_cast<long long>(plan.design().size()));
  attr(file, "ringtire_version", prov.version);
  attr(file, "ringtire_commit", prov.commit);
  attr(file, "command_line", prov.command);
  attr(file, "start_time", prov.start_time);
  attr(file, "end_time", prov.end_time);
  char fp[32];
  std::snprintf(fp, sizeof fp, "%016llx", static_cast<unsigned long long>(plan.fingerprint()));
  attr(file, "fingerprint", std::string(fp));
  if (plan.shard().count > 1) {
    attr_int(file, "shard_index", static_cast<long long>(plan.shard().index));
    attr_int(file, "shard_count", static_cast<long long>(plan.shard().count));
    attr_int(file, "point_begin", static_cast<long long>(plan.point_begin()));
    attr_int(file, "point_end", static_cast<long long>(plan.point_end()));
  }
}

/// /base_parameters: the base point with units, the model switches as attributes.
void write_base_parameters(H5::H5File& file, const SweepSpec& spec) {
  H5::Group base = file.createGroup("base_parameters");
  for (const auto& info : param_table()) {
    H5::DataSet ds =
        base.createDataSet(info.key, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
    const double v = spec.base.*(info.field);
    ds.write(&v, H5::PredType::NATIVE_DOUBLE);
    attr(ds, "unit", info.unit);
    attr(ds, "quantity", info.help);
  }
  attr(base, "preset", spec.preset_name);
  attr(base, "params_file", spec.params_file);
  attr(base, "ring", to_string(spec.model.ring));
  attr(base, "wheel", to_string(spec.model.wheel));
  attr(base, "pressure", to_string(spec.model.pressure));
  attr(base, "frame", to_string(spec.model.frame));
  attr(base, "Omega", spec.model.Omega_rad_s);
  attr(base, "Omega_unit", "rad/s");
  attr_int(base, "modes", spec.model.modes);
}

void attr(H5::H5Object& obj, const std::string& name, const std::vector<double>& values) {
  const hsize_t n = values.size();
  H5::Attribute a = obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &n));
  a.write(H5::PredType::NATIVE_DOUBLE, values.data());
}

/// The design's structure on /axes (copied by sweep-merge with the group), from which
/// `ringtire analyze` rebuilds it: design (type), design_k (free axes), design_parameters,
/// design_from / design_to [SI units] and design_spacing (lin/log) per free axis in the
/// design's order, and the type's own counts (design_samples = N, design_trajectories = r,
/// design_levels = p, design_seed, design_scramble).
void write_design_attributes(H5::Group& axes, const SweepSpec& spec) {
  std::vector<std::string> names, spacing;
  std::vector<double> from, to;
  for (const Axis& a : spec.axes) {
    if (a.kind == AxisKind::coupled) continue;
    names.push_back(a.param);
    spacing.push_back(a.kind == AxisKind::log ? "log" : a.kind == AxisKind::lin ? "lin" : "list");
    from.push_back(a.values.empty() ? a.from : *std::min_element(a.values.begin(), a.values.end()));
    to.push_back(a.values.empty() ? a.to : *std::max_element(a.values.begin(), a.values.end()));
    if (samples_ranges(spec.design)) {
      from.back() = a.from;
      to.back() = a.to;
    }
  }
  const DesignType d = spec.design;
  attr(axes, "design", to_string(d));
  attr_int(axes, "design_k", static_cast<long long>(names.size()));
  if (!names.empty()) {
    attr(axes, "design_parameters", names);
    attr(axes, "design_spacing", spacing);
    attr(axes, "design_from", from);
    attr(axes, "design_to", to);
  }
  if (d == DesignType::latin_hypercube || d == DesignType::sobol || d == DesignType::halton ||
      d == DesignType::saltelli) {
    attr_int(axes, "design_samples", static_cast<long long>(spec.samples));
  }
  if (d == DesignType::morris) {
    attr_int(axes, "design_trajectories", static_cast<long long>(spec.trajectories));
    attr_int(axes, "design_levels", spec.levels);
  }
  if (samples_ranges(d)) {
    // As text: a seed may use all 64 bits.
    attr(axes, "design_seed", std::to_string(spec.seed));
  }
  if (d == DesignType::sobol || d == DesignType::halton || d == DesignType::saltelli) {
    attr_int(axes, "design_scramble", spec.scramble ? 1 : 0);
  }
}

/// /axes: the frequency grid and each free axis; the factorial layout as root attributes.
void write_axes(H5::H5File& file, const Plan& plan) {
  const SweepSpec& spec = plan.spec();
  H5::Group axes = file.createGroup("axes");
  if (!spec.frequencies_rad_s.empty()) {
    write_vector(axes, "frequency", spec.frequencies_rad_s, "rad/s", "angular frequency");
    std::vector<double> hz;
    for (double w : spec.frequencies_rad_s) hz.push_back(w / (2.0 * std::numbers::pi));
    write_vector(axes, "frequency_hz", hz, "Hz", "frequency");
  }
  for (const Axis& a : spec.axes) {
    if (a.kind == AxisKind::coupled) continue;
    const bool range_only = samples_ranges(spec.design);
    write_vector(axes, a.param, range_only ? std::vector<double>{a.from, a.to} : a.values,
                 axis_unit(a.param), help_of(a.param));
    H5::DataSet ds = axes.openDataSet(a.param);
    attr(ds, "spacing", a.kind == AxisKind::log ? "log" : a.kind == AxisKind::lin ? "lin" : "list");
    if (range_only)
      attr(ds, "role", "range [from, to] of the " + std::string(to_string(spec.design)));
  }
  write_design_attributes(axes, spec);
  const auto& shape = plan.design().factorial_shape();
  if (spec.design == DesignType::factorial && !shape.empty()) {
    std::vector<std::string> order;
    for (const Axis& a : spec.axes) {
      if (a.kind != AxisKind::coupled) order.push_back(a.param);
    }
    attr(file, "factorial_axes", order);
    std::vector<std::string> dims;
    for (auto s : shape) dims.push_back(std::to_string(s));
    attr(file, "factorial_shape", dims);
  }
}

/// How the datasets are laid out on disk.
struct Storage {
  bool float32 = false;  ///< [output] precision = "float32"
  int deflate = 0;       ///< deflate level with shuffle (0: none); the quantities and statuses
  /// Every chunk allocated when the dataset is created, never filled: writing a chunk then
  /// changes raw data only, never the file's metadata, so that the flushed file stays readable
  /// whenever the process is killed (the data store of a resumable run).
  bool preallocated = false;
};

Storage storage_of(const SweepSpec& spec, bool preallocated) {
  Storage st;
  st.float32 = spec.output.precision == "float32";
  st.deflate = spec.output.compression == "deflate" ? spec.output.compression_level : 0;
  st.preallocated = preallocated;
  return st;
}

H5::CompType complex_type_f32() { return complex_of(H5::PredType::NATIVE_FLOAT, sizeof(float)); }

/// A chunked dataset of `rows` rows, each a point (with `cols` entries when `matrix`).
H5::DataSet stored_dataset(H5::Group& g, const std::string& name, const H5::DataType& type,
                           hsize_t rows, hsize_t cols, hsize_t chunk_rows, bool matrix,
                           const Storage& st, bool compressible) {
  const int rank = matrix ? 2 : 1;
  const hsize_t dims[2] = {rows, cols};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, cols};
  H5::DSetCreatPropList plist;
  const hsize_t chunk[2] = {std::max<hsize_t>(1, std::min(rows, chunk_rows)),
                            std::max<hsize_t>(1, cols)};
  plist.setChunk(rank, chunk);
  if (compressible && st.deflate > 0) {
    plist.setShuffle();
    plist.setDeflate(st.deflate);
  }
  if (st.preallocated) {
    plist.setAllocTime(H5D_ALLOC_TIME_EARLY);
    plist.setFillTime(H5D_FILL_TIME_NEVER);
  }
  return g.createDataSet(name, type, H5::DataSpace(rank, dims, maxdims), plist);
}

/// The datasets that the chunks fill: /points/PARAM, /quantities/NAME and /status/NAME.
struct PointDatasets {
  std::vector<H5::DataSet> points, quantities, status;
  std::vector<View> views;
  H5::CompType complex_type, complex_type_f32;
  Storage storage;
  /// The memory (= file) type of a view's values.
  const H5::DataType& value_type(const Quantity& q) const {
    if (q.is_complex) {
      return storage.float32 ? static_cast<const H5::DataType&>(complex_type_f32)
                             : static_cast<const H5::DataType&>(complex_type);
    }
    return storage.float32 ? H5::PredType::NATIVE_FLOAT : H5::PredType::NATIVE_DOUBLE;
  }
};

PointDatasets create_point_datasets(H5::H5File& file, const Plan& plan, hsize_t rows,
                                    const Storage& st) {
  const SweepSpec& spec = plan.spec();
  const auto& qs = plan.quantities();
  PointDatasets d;
  d.storage = st;
  const hsize_t chunk_rows = plan.chunk_points();
  H5::Group points = file.createGroup("points");
  for (const Axis& a : spec.axes) {
    d.points.push_back(stored_dataset(points, a.param, H5::PredType::NATIVE_DOUBLE, rows, 1,
                                      chunk_rows, false, st, false));
    attr(d.points.back(), "unit", axis_unit(a.param));
    attr(d.points.back(), "quantity", help_of(a.param));
    if (a.kind == AxisKind::coupled) {
      std::ostringstream os;
      os.precision(12);
      os << a.param << " = " << a.factor << " * " << a.coupled_to << " + " << a.offset;
      attr(d.points.back(), "coupled", os.str());
    }
  }
  H5::Group quantities = file.createGroup("quantities");
  H5::Group status = file.createGroup("status");
  d.views = views(qs);
  d.complex_type = complex_type();
  d.complex_type_f32 = complex_type_f32();
  for (const View& v : d.views) {
    const Quantity& q = *qs[v.q];
    d.quantities.push_back(stored_dataset(quantities, v.name, d.value_type(q), rows, v.entries,
                                          chunk_rows, true, st, true));
    H5::DataSet& ds = d.quantities.back();
    attr(ds, "unit", v.unit);
    attr(ds, "quantity", v.description);
    attr(ds, "kind", q.kind);
    attr(ds, "dims", q.on_frequency_grid ? "point, frequency" : "point, column");
    if (!q.columns.empty()) attr(ds, "columns", q.columns);
    if (st.float32) attr(ds, "precision", "float32 (rounded from the computed float64)");
    d.status.push_back(stored_dataset(status, v.name, H5::PredType::NATIVE_UINT8, rows, 1,
                                      chunk_rows, false, st, true));
    attr(d.status.back(), "legend", status_legend());
  }
  return d;
}

/// Reopens the datasets of a data store that create_point_datasets() made.
PointDatasets open_point_datasets(H5::H5File& file, const Plan& plan, hsize_t rows,
                                  const Storage& st) {
  PointDatasets d;
  d.storage = st;
  d.views = views(plan.quantities());
  d.complex_type = complex_type();
  d.complex_type_f32 = complex_type_f32();
  auto open = [&](const std::string& name, hsize_t cols) {
    H5::DataSet ds = file.openDataSet(name);
    const H5::DataSpace space = ds.getSpace();
    hsize_t dims[2] = {0, 0};
    const int rank = space.getSimpleExtentNdims();
    if (rank < 1 || rank > 2) throw H5::DataSetIException("open", name + ": wrong rank");
    space.getSimpleExtentDims(dims);
    if (dims[0] != rows || (rank == 2 && dims[1] != cols)) {
      throw H5::DataSetIException("open", name + ": wrong shape");
    }
    return ds;
  };
  for (const Axis& a : plan.spec().axes) d.points.push_back(open("points/" + a.param, 1));
  for (const View& v : d.views) {
    d.quantities.push_back(open("quantities/" + v.name, v.entries));
    d.status.push_back(open("status/" + v.name, 1));
  }
  return d;
}

/// Digest of the bytes of a chunk's datasets, in dataset order: 64-bit words mixed with a
/// multiply-xorshift in four independent lanes (so that it runs at memory speed), each buffer's
/// length mixed in. Detects torn and stale chunks, not adversarial edits.
struct Digest {
  std::uint64_t h[4];
  explicit Digest(std::size_t chunk) {
    for (std::uint64_t k = 0; k < 4; ++k) {
      h[k] = 0x9e3779b97f4a7c15ULL * (k + 1) ^ (chunk * 0xff51afd7ed558ccdULL);
    }
  }
  static std::uint64_t mix(std::uint64_t h, std::uint64_t w) {
    h = (h ^ w) * 0xff51afd7ed558ccdULL;
    return h ^ (h >> 32);
  }
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    h[0] = mix(h[0], n);
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32) {
      std::uint64_t w[4];
      std::memcpy(w, p + i, 32);
      for (int k = 0; k < 4; ++k) h[k] = mix(h[k], w[k]);
    }
    for (; i < n; ++i) h[1] = mix(h[1], p[i]);
  }
  std::uint64_t value() const {
    std::uint64_t v = h[0];
    for (int k = 1; k < 4; ++k) v = mix(v, h[k]);
    return v ^ (v >> 29);
  }
};

/// Scratch of write_chunk, kept across chunks.
struct ChunkScratch {
  std::vector<double> values;
  std::vector<std::vector<double>> columns;
  std::vector<double> gathered;
  std::vector<float> narrowed;
  std::vector<unsigned char> read_back;
};

/// Writes one chunk's rows into the point datasets; with `digest`, adds the bytes written to it.
void write_chunk(const Plan& plan, const ChunkData& data, PointDatasets& d, ChunkScratch& x,
                 Digest* digest) {
  const auto& qs = plan.quantities();
  const std::size_t axes = plan.spec().axes.size();
  x.values.resize(axes);
  x.columns.resize(axes);
  const hsize_t row0 = data.point_begin - plan.point_begin();
  for (auto& col : x.columns) col.assign(data.points, 0.0);
  for (std::size_t p = 0; p < data.points; ++p) {
    plan.design().axis_values(data.point_begin + p, x.values);
    for (std::size_t a = 0; a < axes; ++a) x.columns[a][p] = x.values[a];
  }
  for (std::size_t a = 0; a < axes; ++a) {
    write_rows(d.points[a], x.columns[a].data(), H5::PredType::NATIVE_DOUBLE, row0, data.points, 1,
               false);
    if (digest) digest->add(x.columns[a].data(), data.points * sizeof(double));
  }
  for (std::size_t k = 0; k < d.views.size(); ++k) {
    const View& v = d.views[k];
    const Quantity& q = *qs[v.q];
    const double* src = data.values[v.q].data();
    const std::size_t w = q.is_complex ? 2 : 1;
    const std::size_t per_part = data.points * v.entries * w;
    if (v.stride != 1) {
      // De-interleave the parts of the quantity, all in one pass over the chunk (at its first
      // part), into [part][point][entry].
      if (v.offset == 0) {
        x.gathered.resize(per_part * v.stride);
        const std::size_t row_doubles = q.stored_size();
        for (std::size_t p = 0; p < data.points; ++p) {
          const double* row = src + p * row_doubles;
          for (std::size_t e = 0; e < v.entries; ++e) {
            for (std::size_t part = 0; part < v.stride; ++part) {
              double* to = x.gathered.data() + part * per_part + (p * v.entries + e) * w;
              const double* from = row + (e * v.stride + part) * w;
              for (std::size_t j = 0; j < w; ++j) to[j] = from[j];
            }
          }
        }
      }
      src = x.gathered.data() + v.offset * per_part;
    }
    const void* bytes = src;
    std::size_t size = per_part * sizeof(double);
    if (d.storage.float32) {
      x.narrowed.resize(per_part);
      for (std::size_t i = 0; i < per_part; ++i) x.narrowed[i] = static_cast<float>(src[i]);
      bytes = x.narrowed.data();
      size = per_part * sizeof(float);
    }
    write_rows(d.quantities[k], bytes, d.value_type(q), row0, data.points, v.entries, true);
    write_rows(d.status[k], data.status[v.q].data(), H5::PredType::NATIVE_UINT8, row0, data.points,
               1, false);
    if (digest) {
      digest->add(bytes, size);
      digest->add(data.status[v.q].data(), data.points);
    }
  }
}

/// The digest of a chunk as the datasets hold it now (write_chunk's bytes, read back).
std::uint64_t read_chunk_digest(const Plan& plan, std::size_t chunk, PointDatasets& d,
                                ChunkScratch& x) {
  const auto& qs = plan.quantities();
  const std::size_t points = plan.chunk_size(chunk);
  const hsize_t row0 = plan.chunk_first_point(chunk) - plan.point_begin();
  Digest digest(chunk);
  auto read = [&](H5::DataSet& ds, const H5::DataType& type, std::size_t cols, bool matrix,
                  std::size_t bytes) {
    x.read_back.resize(bytes);
    if (points > 0) {
      H5::DataSpace fs = ds.getSpace();
      const hsize_t start[2] = {row0, 0};
      const hsize_t count[2] = {points, cols};
      fs.selectHyperslab(H5S_SELECT_SET, count, start);
      H5::DataSpace ms(matrix ? 2 : 1, count);
      ds.read(x.read_back.data(), type, ms, fs);
    }
    digest.add(x.read_back.data(), bytes);
  };
  for (auto& ds : d.points)
    read(ds, H5::PredType::NATIVE_DOUBLE, 1, false, points * sizeof(double));
  for (std::size_t k = 0; k < d.views.size(); ++k) {
    const View& v = d.views[k];
    const Quantity& q = *qs[v.q];
    const std::size_t n = points * v.entries * (q.is_complex ? 2 : 1);
    read(d.quantities[k], d.value_type(q), v.entries, true,
         n * (d.storage.float32 ? sizeof(float) : sizeof(double)));
    read(d.status[k], H5::PredType::NATIVE_UINT8, 1, false, points);
  }
  return digest.value();
}

}  // namespace

struct Hdf5Writer::Impl {
  Impl(const Plan& p, const std::string& out, Mode m)
      : plan(p),
        path(out),
        mode(m),
        guard{m == Mode::store ? Hdf5Writer::store_path(out) : files::temp_path(out)} {}
  const Plan& plan;
  std::string path;
  Mode mode;
  TempGuard guard;  ///< the file being written (kept by a stopped store: committed = true)
  std::unique_ptr<H5::H5File> file;
  std::unique_ptr<PointDatasets> sets;
  ChunkScratch scratch;
  int fd = -1;  ///< the file's descriptor, as HDF5's sec2 driver holds it
  bool finished = false, failed = false, reopened = false;
};

namespace {
/// The descriptor under an HDF5 file (sec2 driver), or -1.
int descriptor_of(const H5::H5File& file) {
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file.getId(), H5P_DEFAULT, &handle) < 0 || handle == nullptr) return -1;
  return *static_cast<int*>(handle);
}
/// Points a descriptor at /dev/null, so that whatever HDF5 still flushes into an abandoned file
/// goes nowhere.
void discard_writes(int fd) {
  if (fd < 0) return;
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  (void)::dup2(null, fd);
  ::close(null);
}
}  // namespace

namespace {
/// No raw-data chunk cache: a chunk of the run is a whole dataset chunk, written straight from
/// the run's buffer (a cache would copy it once more).
H5::FileAccPropList file_access() {
  H5::FileAccPropList fapl;
  int mdc = 0;
  size_t slots = 0, bytes = 0;
  double w0 = 0.0;
  fapl.getCache(mdc, slots, bytes, w0);
  fapl.setCache(mdc, slots, 0, w0);
  return fapl;
}
}  // namespace

std::string Hdf5Writer::store_path(const std::string& path) { return path + ".partial.data"; }

Hdf5Writer::Hdf5Writer(const Plan& plan, const std::string& path, Mode mode, bool resume) {
  H5::Exception::dontPrint();
  errno = 0;
  impl_ = std::make_unique<Impl>(plan, path, mode);
  // A store is the run's data: it outlives a stopped or failed run (the journal refers to it).
  impl_->guard.committed = mode == Mode::store;
  const hsize_t rows = plan.point_end() - plan.point_begin();
  const Storage st = storage_of(plan.spec(), mode == Mode::store);
  if (mode == Mode::store && resume && std::filesystem::exists(impl_->guard.path)) {
    // The store of an interrupted run: reopened when its datasets are the plan's; the journal's
    // digests then decide which chunks it holds. Otherwise it is made afresh below and every
    // chunk is computed again.
    try {
      impl_->file = std::make_unique<H5::H5File>(impl_->guard.path, H5F_ACC_RDWR,
                                                 H5::FileCreatPropList::DEFAULT, file_access());
      impl_->sets =
          std::make_unique<PointDatasets>(open_point_datasets(*impl_->file, plan, rows, st));
      impl_->fd = descriptor_of(*impl_->file);
      impl_->reopened = true;
      return;
    } catch (const H5::Exception&) {
      impl_->sets.reset();
      impl_->file.reset();
      errno = 0;
    }
  }
  try {
    impl_->file = std::make_unique<H5::H5File>(impl_->guard.path, H5F_ACC_TRUNC,
                                               H5::FileCreatPropList::DEFAULT, file_access());
    impl_->fd = descriptor_of(*impl_->file);
    write_base_parameters(*impl_->file, plan.spec());
    write_axes(*impl_->file, plan);
    impl_->sets =
        std::make_unique<PointDatasets>(create_point_datasets(*impl_->file, plan, rows, st));
    if (mode == Mode::store) {
      // The metadata is complete and on disk before the first chunk: from here on the chunks
      // change raw data only.
      impl_->file->flush(H5F_SCOPE_GLOBAL);
      if (impl_->fd >= 0 && ::fdatasync(impl_->fd) != 0) {
        throw H5::FileIException("fdatasync", "cannot flush the data store");
      }
    }
  } catch (const H5::Exception& e) {
    impl_->failed = true;
    const int err = errno;
    abandon();  // the destructor does not run for a constructor that throws
    // The file being made holds no finished chunk: it is removed (the TempGuard), so that a resume
    // makes it afresh instead of opening a half-written file.
    impl_->guard.committed = false;
    errno = err;
    hdf5_fail(path, e);
  }
}

namespace {
std::atomic<bool> g_abandoned{false};
}  // namespace

bool hdf5_files_abandoned() { return g_abandoned.load(); }

void Hdf5Writer::abandon() {
  g_abandoned = true;
  // After a failed write (a full disk) libhdf5 1.10 cannot close the file, and after a failed
  // flush its teardown at exit crashes on it; so its handles stay open, their writes discarded,
  // and the program ends without the teardown (hdf5_files_abandoned()). A stream's temporary file
  // is removed (the TempGuard); a store stays as it was last flushed, and resume checks each
  // chunk's digest.
  discard_writes(impl_->fd);
  (void)impl_->sets.release();
  (void)impl_->file.release();
}

Hdf5Writer::~Hdf5Writer() {
  if (!impl_ || impl_->finished || !impl_->file) return;
  if (!impl_->failed) {
    // A stopped run: the file is closed; a store stays as it was last flushed, for --resume, a
    // stream's temporary file is removed (the TempGuard).
    try {
      impl_->sets.reset();
      impl_->file->close();
      return;
    } catch (const H5::Exception&) {
      impl_->failed = true;
    }
  }
  // A failed run: the file is abandoned without closing it through HDF5.
  abandon();
}

bool Hdf5Writer::reopened() const { return impl_->reopened; }

void Hdf5Writer::write(const ChunkData& data) {
  try {
    write_chunk(impl_->plan, data, *impl_->sets, impl_->scratch, nullptr);
  } catch (const H5::Exception& e) {
    impl_->failed = true;
    hdf5_fail(impl_->path, e);
  }
}

std::uint64_t Hdf5Writer::store(const ChunkData& data) {
  if (impl_->mode != Mode::store) throw std::logic_error("Hdf5Writer::store on a stream");
  Digest digest(data.chunk);
  try {
    write_chunk(impl_->plan, data, *impl_->sets, impl_->scratch, &digest);
    // out of HDF5's buffers into the operating system's: a kill cannot lose it
    impl_->file->flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    impl_->failed = true;
    hdf5_fail(impl_->path, e);
  }
  // Starts the disk's writeback of the chunk now (without waiting for it), so that the disk
  // works while the run computes and the sync at the end finds little left to write.
  if (impl_->fd >= 0) (void)::sync_file_range(impl_->fd, 0, 0, SYNC_FILE_RANGE_WRITE);
  return digest.value();
}

void Hdf5Writer::sync() {
  if (impl_->fd >= 0 && ::fdatasync(impl_->fd) != 0) {
    impl_->failed = true;
    throw std::runtime_error("writing '" + impl_->path + "' failed: " + files::errno_text(errno));
  }
}

std::uint64_t Hdf5Writer::stored_digest(std::size_t chunk) {
  try {
    return read_chunk_digest(impl_->plan, chunk, *impl_->sets, impl_->scratch);
  } catch (const H5::Exception&) {
    return 0;  // unreadable: not the digest of any stored chunk, so it is computed again
  }
}

void Hdf5Writer::finish(const Provenance& prov) {
  try {
    // A store reopened after a kill during an earlier finish() may carry these already.
    for (const char* name :
         {"format", "format_version", "spec", "spec_file", "design", "n_points", "ringtire_version",
          "ringtire_commit", "command_line", "start_time", "end_time", "fingerprint", "shard_index",
          "shard_count", "point_begin", "point_end", "complete"}) {
      if (impl_->file->attrExists(name)) impl_->file->removeAttr(name);
    }
    write_root_attributes(*impl_->file, impl_->plan, prov);
    // The completion marker, written last.
    attr_int(*impl_->file, "complete", 1);
    // Flushed with every handle still open: a failure here (a full disk) leaves the file in a
    // state that the destructor can abandon.
    impl_->file->flush(H5F_SCOPE_GLOBAL);
    impl_->sets.reset();
    impl_->file->close();
  } catch (const H5::Exception& e) {
    impl_->failed = true;
    hdf5_fail(impl_->path, e);
  }
  impl_->finished = true;
  files::sync_file(impl_->guard.path, impl_->path);
  files::commit_temp(impl_->guard.path, impl_->path);
  impl_->guard.committed = true;
}

void write_hdf5(const Plan& plan, const Journal& journal, const std::string& path,
                const Provenance& prov) {
  Hdf5Writer writer(plan, path);
  ChunkData data;
  for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
    journal.read(c, data);
    writer.write(data);
  }
  writer.finish(prov);
}

void write_hdf5_record(const std::string& path, const Hdf5Record& record) {
  H5::Exception::dontPrint();
  TempGuard guard{files::temp_path(path)};
  errno = 0;
  try {
    H5::H5File file(guard.path, H5F_ACC_TRUNC);
    for (const auto& [name, value] : record.attributes) attr(file, name, value);
    for (const RecordGroup& rg : record.groups) {
      H5::Group g = file.createGroup(rg.name);
      for (const auto& [name, value] : rg.attributes) attr(g, name, value);
      for (const RecordDataset& d : rg.datasets) {
        const hsize_t n = d.values.size();
        H5::DataSet ds =
            g.createDataSet(d.name, H5::PredType::NATIVE_DOUBLE,
                            d.scalar ? H5::DataSpace(H5S_SCALAR) : H5::DataSpace(1, &n));
        // an empty series (no interval) is a dataset of length 0, with nothing to write
        if (n > 0) ds.write(d.values.data(), H5::PredType::NATIVE_DOUBLE);
        attr(ds, "unit", d.unit);
        attr(ds, "quantity", d.quantity);
      }
    }
    file.close();
  } catch (const H5::Exception& e) {
    hdf5_fail(path, e);
  }
  files::sync_file(guard.path, path);
  files::commit_temp(guard.path, path);
  guard.committed = true;
}

std::size_t csv_rows(const Plan& plan) {
  const bool grid = std::any_of(plan.quantities().begin(), plan.quantities().end(),
                                [](const auto& q) { return q->on_frequency_grid; });
  const std::size_t points = plan.point_end() - plan.point_begin();
  return grid ? points * plan.spec().frequencies_rad_s.size() : points;
}

namespace {
std::string column_name(const std::string& name, const std::string& label) {
  std::string out = name + "_";
  for (char c : label) out += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  std::string squeezed;
  for (char c : out) {
    if (c == '_' && !squeezed.empty() && squeezed.back() == '_') continue;
    squeezed += c;
  }
  while (!squeezed.empty() && squeezed.back() == '_') squeezed.pop_back();
  return squeezed;
}
std::string unit_suffix(const std::string& unit) {
  if (unit == "rad/s") return "_rad_s";
  if (unit == "m/N") return "_m_per_N";
  std::string s = "_";
  for (char c : unit) s += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return s == "_" || s == "__" ? "" : s;
}
}  // namespace

namespace {

/// The comment lines of a sweep CSV: provenance, base point, model and the status legend.
std::vector<std::string> csv_comments(const Plan& plan, const Provenance& prov) {
  const SweepSpec& spec = plan.spec();
  std::vector<std::string> lines;
  lines.push_back("ringtire " + prov.version + " (" + prov.commit + "): " + prov.command);
  lines.push_back("sweep " + spec.source_name + ", design " + to_string(spec.design) + ", " +
                  std::to_string(plan.design().size()) + " points, started " + prov.start_time +
                  ", finished " + prov.end_time);
  std::string base = "base:";
  for (const auto& info : param_table()) {
    base += std::string(" ") + info.key + "=" + output::number_text(spec.base.*(info.field), 12) +
            info.unit;
  }
  base += std::string(" ring=") + to_string(spec.model.ring) +
          " wheel=" + to_string(spec.model.wheel) + " pressure=" + to_string(spec.model.pressure) +
          " frame=" + to_string(spec.model.frame) +
          " Omega=" + output::number_text(spec.model.Omega_rad_s, 6) + "rad/s";
  lines.push_back(std::move(base));
  lines.push_back("status: " + status_legend());
  return lines;
}

/// The header row: point, the axes, the frequency columns (when a quantity is on the grid) and
/// per dataset its columns (rad/s values also in Hz) and status.
std::vector<std::string> csv_header(const Plan& plan, const std::vector<View>& vs, bool grid) {
  const auto& qs = plan.quantities();
  std::vector<std::string> names{"point"};
  for (const Axis& a : plan.spec().axes) names.push_back(a.param + unit_suffix(axis_unit(a.param)));
  if (grid) {
    names.emplace_back("omega_rad_s");
    names.emplace_back("f_hz");
  }
  for (const View& v : vs) {
    const Quantity& q = *qs[v.q];
    const std::string u = unit_suffix(v.unit);
    if (q.on_frequency_grid) {
      if (q.is_complex) {
        names.push_back(v.name + "_re" + u);
        names.push_back(v.name + "_im" + u);
      } else {
        names.push_back(v.name + u);
      }
    } else {
      for (const auto& label : q.columns) {
        names.push_back(column_name(v.name, label) + u);
        if (v.unit == "rad/s") names.push_back(column_name(v.name, label) + "_hz");
      }
    }
    names.push_back(v.name + "_status");
  }
  return names;
}

/// The values of one dataset in row r of point p (a grid row, or the point's entries).
void write_csv_view(output::CsvWriter& w, const Quantity& q, const View& v, const double* row,
                    std::size_t r) {
  const std::size_t width = q.is_complex ? 2 : 1;
  if (q.on_frequency_grid) {
    for (std::size_t k = 0; k < width; ++k) w.cell(row[(r * v.stride + v.offset) * width + k]);
    return;
  }
  for (std::size_t e = 0; e < v.entries; ++e) {
    for (std::size_t k = 0; k < width; ++k) {
      const double x = row[(e * v.stride + v.offset) * width + k];
      w.cell(x);
      if (v.unit == "rad/s") w.cell(x / (2.0 * std::numbers::pi));
    }
  }
}

}  // namespace

void write_csv(const Plan& plan, const Journal& journal, const std::string& path,
               const Provenance& prov) {
  const SweepSpec& spec = plan.spec();
  const auto& qs = plan.quantities();
  files::AtomicFile file(files::OutputTarget{files::OutputKind::regular, path}, "--output");
  {
    output::CsvWriter w(file.stream(), output::CsvStyle{.digits = 17});  // round-trips exactly
    w.comments(csv_comments(plan, prov));
    const bool grid =
        std::any_of(qs.begin(), qs.end(), [](const auto& q) { return q->on_frequency_grid; });
    const std::vector<View> vs = views(qs);
    w.header(csv_header(plan, vs, grid));
    ChunkData data;
    std::vector<double> values(spec.axes.size());
    const std::size_t n_rows = grid ? spec.frequencies_rad_s.size() : 1;
    for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
      journal.read(c, data);
      for (std::size_t p = 0; p < data.points; ++p) {
        plan.design().axis_values(data.point_begin + p, values);
        for (std::size_t r = 0; r < n_rows; ++r) {
          w.cell(data.point_begin + p);
          for (double v : values) w.cell(v);
          if (grid) {
            w.cell(spec.frequencies_rad_s[r]);
            w.cell(spec.frequencies_rad_s[r] / (2.0 * std::numbers::pi));
          }
          for (const View& v : vs) {
            const Quantity& q = *qs[v.q];
            write_csv_view(w, q, v, data.values[v.q].data() + p * q.stored_size(), r);
            w.cell(static_cast<int>(data.status[v.q][p]));
          }
          w.end_row();
        }
      }
    }
  }
  file.commit();
}

// ---- merge --------------------------------------------------------------------------------------

namespace {

long long int_attr(const H5::H5Object& obj, const std::string& name, const std::string& file) {
  if (!obj.attrExists(name)) {
    throw InputError("'" + file + "' is not a shard of a sweep (attribute '" + name + "' missing)");
  }
  H5::Attribute a = obj.openAttribute(name);
  if (a.getTypeClass() != H5T_INTEGER || a.getSpace().getSimpleExtentNpoints() != 1) {
    throw InputError("'" + file + "' is not a shard of a sweep (attribute '" + name +
                     "' is not one integer)");
  }
  long long v = 0;
  a.read(H5::PredType::NATIVE_LLONG, &v);
  return v;
}

std::string str_attr(const H5::H5Object& obj, const std::string& name) {
  if (!obj.attrExists(name)) return "";
  H5::Attribute a = obj.openAttribute(name);
  if (a.getTypeClass() != H5T_STRING || a.getSpace().getSimpleExtentNpoints() != 1) return "";
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

/// Rows and columns of a point dataset (rank 1 or 2); InputError for anything else.
std::pair<hsize_t, hsize_t> point_shape(const H5::DataSet& ds, const std::string& what) {
  const H5::DataSpace sp = ds.getSpace();
  const int rank = sp.getSimpleExtentNdims();
  if (rank < 1 || rank > 2) throw InputError(what + " is not a table of points");
  hsize_t dims[2] = {0, 1};
  sp.getSimpleExtentDims(dims);
  return {dims[0], rank == 2 ? dims[1] : 1};
}

/// Copies every root attribute of src to dst except those in `skip` (generic over type).
void copy_attributes(hid_t src, hid_t dst, const std::vector<std::string>& skip) {
  H5O_info_t info;
  H5Oget_info2(src, &info, H5O_INFO_NUM_ATTRS);
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    const hid_t a2 =
        H5Aopen_by_idx(src, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT);
    char name[256];
    H5Aget_name(a2, sizeof name, name);
    if (std::find(skip.begin(), skip.end(), name) == skip.end()) {
      const hid_t type = H5Aget_type(a2);
      const hid_t space = H5Aget_space(a2);
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      std::vector<unsigned char> buf(static_cast<std::size_t>(n) * H5Tget_size(type));
      H5Aread(a2, type, buf.data());
      const hid_t out = H5Acreate2(dst, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(out, type, buf.data());
      H5Aclose(out);
      H5Dvlen_reclaim(type, space, H5P_DEFAULT, buf.data());  // frees variable-length strings
      H5Sclose(space);
      H5Tclose(type);
    }
    H5Aclose(a2);
  }
}

}  // namespace

namespace {

/// One shard of a sharded sweep, opened for reading.
struct ShardFile {
  std::string path;
  H5::H5File file;
  long long index, count, begin, end;
};

/// Opens a shard and reads its shard attributes; InputError for anything but a complete
/// ringtire sweep file with a possible shard range.
ShardFile open_shard(const std::string& p) {
  ShardFile s;
  s.path = p;
  files::require_regular_file(p, "shard file");
  try {
    s.file.openFile(p, H5F_ACC_RDONLY);
  } catch (const H5::Exception&) {
    throw InputError("shard file '" + p + "' cannot be opened as HDF5");
  }
  if (str_attr(s.file, "format") != "ringtire-sweep" || int_attr(s.file, "complete", p) != 1) {
    throw InputError("'" + p + "' is not a complete ringtire sweep file");
  }
  s.index = int_attr(s.file, "shard_index", p);
  s.count = int_attr(s.file, "shard_count", p);
  s.begin = int_attr(s.file, "point_begin", p);
  s.end = int_attr(s.file, "point_end", p);
  if (s.begin < 0 || s.end < s.begin || s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw InputError("'" + p + "' has an impossible shard " + std::to_string(s.index) + "/" +
                     std::to_string(s.count) + " of points [" + std::to_string(s.begin) + ", " +
                     std::to_string(s.end) + ")");
  }
  return s;
}

/// Every shard of one sweep, once, joining up to the whole design; sorted by shard index.
void check_shard_set(std::vector<ShardFile>& shards, long long n_points) {
  std::sort(shards.begin(), shards.end(),
            [](const ShardFile& a, const ShardFile& b) { return a.index < b.index; });
  const long long count = shards.front().count;
  if (static_cast<long long>(shards.size()) != count) {
    throw InputError("sweep-merge: " + std::to_string(shards.size()) + " files given for " +
                     std::to_string(count) + " shards");
  }
  long long expect = 0;
  for (long long k = 0; k < count; ++k) {
    if (shards[k].index != k) {
      throw InputError("sweep-merge: shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " is missing (or given twice)");
    }
    if (shards[k].begin != expect) throw InputError("sweep-merge: shards do not join up");
    expect = shards[k].end;
  }
  if (expect != n_points) throw InputError("sweep-merge: shards do not cover all points");
  if (n_points < 0 || static_cast<unsigned long long>(n_points) > kMaxDesignPoints) {
    throw InputError("sweep-merge: n_points = " + std::to_string(n_points) +
                     " is outside [0, " + std::to_string(kMaxDesignPoints) + "]");
  }
  for (const char* g : {"base_parameters", "axes"}) {
    if (!shards.front().file.nameExists(g)) {
      throw InputError("'" + shards.front().path + "' has no group /" + g);
    }
  }
}

/// The point datasets: the same names, types and widths in every shard, with one row per point
/// of the shard, numbers only, no object linked twice.
void check_point_groups(const std::vector<ShardFile>& shards) {
  for (const char* g : {"points", "quantities", "status"}) {
    for (const auto& sh : shards) {
      if (!sh.file.nameExists(g)) throw InputError("'" + sh.path + "' has no group /" + g);
    }
    const H5::Group g0 = shards.front().file.openGroup(g);
    const hsize_t n = g0.getNumObjs();
    for (const auto& sh : shards) {  // one dataset per name: no object linked under two names
      const H5::Group gk = sh.file.openGroup(g);
      std::vector<haddr_t> seen;
      for (hsize_t i = 0; i < gk.getNumObjs(); ++i) {
        H5O_info_t info;
        if (H5Oget_info_by_idx2(gk.getId(), ".", H5_INDEX_NAME, H5_ITER_INC, i, &info,
                                H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
            std::find(seen.begin(), seen.end(), info.addr) != seen.end()) {
          throw InputError("'" + sh.path + "': /" + g + " links one object under two names");
        }
        seen.push_back(info.addr);
      }
      // The same number of datasets as shard 0 (with every name of shard 0, checked below):
      // also when shard 0 has none, a shard's datasets would otherwise be left out.
      if (gk.getNumObjs() != n) {
        throw InputError("'" + sh.path + "': the datasets of /" + g + " differ from those of '" +
                         shards.front().path + "'");
      }
    }
    for (hsize_t i = 0; i < n; ++i) {
      const std::string name = g0.getObjnameByIdx(i);
      const std::string where = std::string("/") + g + "/" + name;
      if (g0.getObjTypeByIdx(i) != H5G_DATASET) throw InputError(where + " is not a dataset");
      const H5::DataSet d0 = g0.openDataSet(name);
      const auto [rows0, cols0] = point_shape(d0, where);
      const H5::DataType t0 = d0.getDataType();
      // Point data are numbers (float64, uint8, the complex compound): no strings or
      // variable-length data, whose rows are pointers that a raw row copy would not own.
      const H5T_class_t c0 = t0.getClass();
      if ((c0 != H5T_FLOAT && c0 != H5T_INTEGER && c0 != H5T_COMPOUND) ||
          H5Tdetect_class(t0.getId(), H5T_VLEN) != 0 ||
          H5Tdetect_class(t0.getId(), H5T_STRING) != 0) {
        throw InputError(where + " does not hold numbers");
      }
      if (static_cast<double>(cols0) * static_cast<double>(t0.getSize()) > kMaxChunkBytes) {
        throw InputError(where + ": a row of " + std::to_string(cols0) +
                         " values is larger than any sweep point");
      }
      for (const auto& sh : shards) {
        const H5::Group gk = sh.file.openGroup(g);
        if (!gk.nameExists(name)) {
          throw InputError("'" + sh.path + "': the datasets of /" + g + " differ from those of '" +
                           shards.front().path + "'");
        }
        const H5::DataSet dk = gk.openDataSet(name);
        const auto [rows, cols] = point_shape(dk, where);
        if (!(dk.getDataType() == t0) || cols != cols0 ||
            rows != static_cast<hsize_t>(sh.end - sh.begin)) {
          throw InputError("'" + sh.path + "': " + where + " has " + std::to_string(rows) + " x " +
                           std::to_string(cols) + " values of its own type, expected " +
                           std::to_string(sh.end - sh.begin) + " x " + std::to_string(cols0) +
                           " like '" + shards.front().path + "'");
        }
      }
      (void)rows0;
    }
  }
}

/// Point datasets of group g: shard 0 copied (with its attributes), extended, the other shards
/// appended in blocks of rows.
void append_shards(const std::vector<ShardFile>& shards, H5::H5File& out, const char* g) {
  const H5::H5File& first = shards.front().file;
  const long long count = static_cast<long long>(shards.size());
  H5::Group src_group = first.openGroup(g);
  H5Ocopy(first.getId(), g, out.getId(), g, H5P_DEFAULT, H5P_DEFAULT);
  H5::Group dst_group = out.openGroup(g);
  for (hsize_t i = 0; i < src_group.getNumObjs(); ++i) {
    const std::string name = src_group.getObjnameByIdx(i);
    H5::DataSet dst = dst_group.openDataSet(name);
    const H5::DataType type = dst.getDataType();
    const int rank = dst.getSpace().getSimpleExtentNdims();
    hsize_t dims[2] = {0, 1};
    dst.getSpace().getSimpleExtentDims(dims);
    hsize_t rows = dims[0];
    const hsize_t cols = rank == 2 ? dims[1] : 1;
    const std::size_t row_bytes = cols * type.getSize();
    for (long long k = 1; k < count; ++k) {
      H5::DataSet src = shards[k].file.openGroup(g).openDataSet(name);
      hsize_t sdims[2] = {0, 1};
      src.getSpace().getSimpleExtentDims(sdims);
      const hsize_t new_dims[2] = {rows + sdims[0], cols};
      dst.extend(new_dims);
      // Copy in blocks of rows (~8 MB) so memory stays bounded.
      const hsize_t block = std::max<hsize_t>(1, (8u << 20) / std::max<std::size_t>(1, row_bytes));
      std::vector<unsigned char> buf;
      for (hsize_t r = 0; r < sdims[0]; r += block) {
        const hsize_t n = std::min(block, sdims[0] - r);
        buf.resize(n * row_bytes);
        const hsize_t count2[2] = {n, cols};
        const hsize_t sstart[2] = {r, 0};
        H5::DataSpace ms(rank, count2);
        H5::DataSpace sfs = src.getSpace();
        sfs.selectHyperslab(H5S_SELECT_SET, count2, sstart);
        src.read(buf.data(), type, ms, sfs);
        const hsize_t dstart[2] = {rows + r, 0};
        H5::DataSpace dfs = dst.getSpace();
        dfs.selectHyperslab(H5S_SELECT_SET, count2, dstart);
        dst.write(buf.data(), type, ms, dfs);
      }
      rows += sdims[0];
    }
  }
}

}  // namespace

void merge_hdf5(const std::vector<std::string>& shard_paths, const std::string& path,
                const std::string& command) {
  H5::Exception::dontPrint();
  if (shard_paths.empty()) throw InputError("sweep-merge needs the shard files");
  std::vector<ShardFile> shards;
  // Every shard is checked before anything is written: attributes of the right type, a point
  // range inside the design, and point datasets of the same names, types and widths in every
  // shard with one row per point of the shard. An HDF5 error while reading is bad input too.
  try {
    std::string fingerprint;
    long long n_points = 0;
    for (const auto& p : shard_paths) {
      ShardFile s = open_shard(p);
      const std::string fp = str_attr(s.file, "fingerprint");
      if (shards.empty()) {
        fingerprint = fp;
        n_points = int_attr(s.file, "n_points", p);
      } else if (fp != fingerprint || s.count != shards.front().count) {
        throw InputError("'" + p + "' belongs to a different sweep than '" + shards.front().path +
                         "' (spec, base parameters, build or shard count differ)");
      }
      shards.push_back(std::move(s));
    }
    check_shard_set(shards, n_points);
    check_point_groups(shards);
  } catch (const H5::Exception& e) {
    throw InputError("sweep-merge: a shard file is not a valid ringtire sweep file: " +
                     e.getDetailMsg());
  }

  TempGuard guard{files::temp_path(path)};
  errno = 0;
  try {
    H5::H5File out(guard.path, H5F_ACC_TRUNC);
    const H5::H5File& first = shards.front().file;
    copy_attributes(first.getId(), out.getId(),
                    {"shard_index", "shard_count", "point_begin", "point_end", "command_line",
                     "start_time", "end_time", "complete"});
    attr(out, "command_line", command);
    std::string start = str_attr(first, "start_time");
    std::string end = str_attr(first, "end_time");
    std::vector<std::string> sources;
    for (const auto& s : shards) {
      start = std::min(start, str_attr(s.file, "start_time"));
      end = std::max(end, str_attr(s.file, "end_time"));
      sources.push_back(s.path);
    }
    attr(out, "start_time", start);
    attr(out, "end_time", end);
    attr(out, "merged_from", sources);
    // Point-independent groups are the same in every shard.
    for (const char* g : {"base_parameters", "axes"}) {
      H5Ocopy(first.getId(), g, out.getId(), g, H5P_DEFAULT, H5P_DEFAULT);
    }
    // Point datasets: copy shard 0 (with its attributes), extend, append the other shards.
    for (const char* g : {"points", "quantities", "status"}) append_shards(shards, out, g);
    attr_int(out, "complete", 1);
    out.close();
  } catch (const H5::Exception& e) {
    hdf5_fail(path, e);
  }
  files::sync_file(guard.path, path);
  files::commit_temp(guard.path, path);
  guard.committed = true;
}

// ---- reading ------------------------------------------------------------------------------------

DatasetValues read_dataset(const std::string& path, const std::string& name) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  H5::DataSet ds = file.openDataSet(name);
  DatasetValues out;
  const int rank = ds.getSpace().getSimpleExtentNdims();
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  ds.getSpace().getSimpleExtentDims(dims.data());
  std::size_t n = 1;
  for (auto d : dims) {
    out.dims.push_back(d);
    n *= d;
  }
  out.is_complex = ds.getTypeClass() == H5T_COMPOUND;
  out.stored_bytes = ds.getDataType().getSize();
  const H5::DSetCreatPropList plist = ds.getCreatePlist();
  for (int k = 0; k < plist.getNfilters(); ++k) {
    unsigned flags = 0, config = 0;
    size_t nvalues = 0;
    char name[64] = {};
    const H5Z_filter_t f = plist.getFilter(k, flags, nvalues, nullptr, sizeof name, name, config);
    out.filters.push_back(f == H5Z_FILTER_DEFLATE   ? "deflate"
                          : f == H5Z_FILTER_SHUFFLE ? "shuffle"
                                                    : std::string(name));
  }
  out.values.resize(out.is_complex ? 2 * n : n);
  if (out.is_complex) {
    ds.read(out.values.data(), complex_type());
  } else {
    ds.read(out.values.data(), H5::PredType::NATIVE_DOUBLE);
  }
  return out;
}

std::vector<std::uint8_t> read_status(const std::string& path, const std::string& name) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  H5::DataSet ds = file.openDataSet("status/" + name);
  hsize_t n = 0;
  ds.getSpace().getSimpleExtentDims(&n);
  std::vector<std::uint8_t> out(n);
  ds.read(out.data(), H5::PredType::NATIVE_UINT8);
  return out;
}

namespace {
H5::Attribute open_attribute(H5::H5File& file, const std::string& object,
                             const std::string& attribute) {
  if (object == "/") return file.openAttribute(attribute);
  if (file.childObjType(object) == H5O_TYPE_GROUP) {
    return file.openGroup(object).openAttribute(attribute);
  }
  return file.openDataSet(object).openAttribute(attribute);
}
}  // namespace

std::string read_string_attribute(const std::string& path, const std::string& object,
                                  const std::string& attribute) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  try {
    H5::Attribute a = open_attribute(file, object, attribute);
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  } catch (const H5::Exception&) {
    return "";
  }
}

std::vector<std::string> read_string_list_attribute(const std::string& path,
                                                    const std::string& object,
                                                    const std::string& attribute) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  H5::Attribute a = open_attribute(file, object, attribute);
  const hssize_t n = a.getSpace().getSimpleExtentNpoints();
  std::vector<char*> ptrs(static_cast<std::size_t>(n));
  a.read(string_type(), ptrs.data());
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    std::free(p);
  }
  return out;
}

double read_number_attribute(const std::string& path, const std::string& object,
                             const std::string& attribute) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  H5::Attribute a = open_attribute(file, object, attribute);
  double v = 0.0;
  a.read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

}  // namespace ringtire::sweeps
