// Fuzz target: the shard validation of `ringtire sweep-merge` (sweeps::merge_hdf5).
//
// Structure-aware: the input does not hold HDF5 bytes but drives a builder that writes 1-3 valid
// HDF5 files with the layout of sweeps/include/ringtire/sweep/output.h through the HDF5 C++ API, each attribute, group
// and dataset either as `ringtire sweep --shard K/N` writes it or changed (missing, another type,
// shape, rank, layout or name, a fuzzed value, an extra object). Every file is a valid HDF5 file,
// so what is tested is our validation of shard files, not libhdf5's decoder of corrupt bytes (it
// has known crashes of its own in HDF5 1.10). Byte 0, and the end of the input, mean "as written
// by the sweep": an empty input is a valid set of two shards that must merge.
//
// Refusals: InputError (not the shards of one sweep) and std::runtime_error (HDF5 failed while
// copying). Findings: anything else (an H5::Exception escaping, a sanitizer report, a timeout, an
// out-of-memory), and a merge that succeeds but writes a file that an unsharded run would not
// (a group missing, a point dataset with other than n_points rows or another width than in a
// shard, a point dataset of a shard left out).
#include <H5Cpp.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <ringtire/params.h>
#include <ringtire/sweep/output.h>

namespace {

/// A fresh folder of this process, removed at exit.
struct WorkDir {
  std::filesystem::path path;
  WorkDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ringtire-fuzz-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    path = tmpl;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

const std::filesystem::path& work_dir() {
  static const WorkDir dir;
  return dir.path;
}

/// The fuzz input as a stream of decisions; 0 once it is used up.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  std::uint8_t byte() { return p_ < end_ ? *p_++ : 0; }
  std::size_t pick(std::size_t n) { return byte() % n; }
  std::int64_t int64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(byte()) << (8 * i);
    return static_cast<std::int64_t>(v);
  }
  std::string text() {
    const std::size_t n = byte() % 40 == 39 ? 300 : byte() % 24;  // now and then a long one
    std::string s;
    for (std::size_t i = 0; i < n && p_ < end_; ++i) s += static_cast<char>(byte());
    return s;
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

const H5::StrType& vlen_string() {
  static const H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  return t;
}

H5::CompType complex_type() {
  H5::CompType t(2 * sizeof(double));
  t.insertMember("r", 0, H5::PredType::NATIVE_DOUBLE);
  t.insertMember("i", sizeof(double), H5::PredType::NATIVE_DOUBLE);
  return t;
}

/// An attribute as the sweep writes it, or changed by one decision.
void attribute(H5::H5Object& obj, const std::string& name, const std::string* text,
               long long number, Bytes& in) {
  const hsize_t two = 2;
  switch (in.pick(10)) {
    case 1: return;  // missing
    case 2: {        // the other kind: a number for a text, a text for a number
      if (text != nullptr) {
        obj.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR))
            .write(H5::PredType::NATIVE_LLONG, &number);
      } else {
        obj.createAttribute(name, vlen_string(), H5::DataSpace(H5S_SCALAR))
            .write(vlen_string(), std::to_string(number));
      }
      return;
    }
    case 3: {  // an array of two
      if (text != nullptr) {
        const char* v[2] = {text->c_str(), text->c_str()};
        obj.createAttribute(name, vlen_string(), H5::DataSpace(1, &two)).write(vlen_string(), v);
      } else {
        const long long v[2] = {number, number};
        obj.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(1, &two))
            .write(H5::PredType::NATIVE_LLONG, v);
      }
      return;
    }
    case 4: {  // a fuzzed value of the right kind
      if (text != nullptr) {
        obj.createAttribute(name, vlen_string(), H5::DataSpace(H5S_SCALAR))
            .write(vlen_string(), in.text());
      } else {
        const long long v = in.int64();
        obj.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR))
            .write(H5::PredType::NATIVE_LLONG, &v);
      }
      return;
    }
    case 5: {  // a fixed-length string, or a double
      if (text != nullptr) {
        const H5::StrType t(H5::PredType::C_S1, std::max<std::size_t>(1, text->size()));
        obj.createAttribute(name, t, H5::DataSpace(H5S_SCALAR)).write(t, *text);
      } else {
        const double v = static_cast<double>(number) + (in.byte() & 1 ? 0.5 : 0.0);
        obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
            .write(H5::PredType::NATIVE_DOUBLE, &v);
      }
      return;
    }
    case 6:  // an empty (null) dataspace
      obj.createAttribute(name, text ? static_cast<const H5::DataType&>(vlen_string())
                                     : H5::PredType::NATIVE_LLONG,
                          H5::DataSpace(H5S_NULL));
      return;
    case 7: {  // a 32-bit unsigned number
      const std::uint32_t v = static_cast<std::uint32_t>(number);
      obj.createAttribute(name, H5::PredType::NATIVE_UINT32, H5::DataSpace(H5S_SCALAR))
          .write(H5::PredType::NATIVE_UINT32, &v);
      return;
    }
    default:  // as written by the sweep
      if (text != nullptr) {
        obj.createAttribute(name, vlen_string(), H5::DataSpace(H5S_SCALAR)).write(vlen_string(), *text);
      } else {
        obj.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR))
            .write(H5::PredType::NATIVE_LLONG, &number);
      }
  }
}

void text_attribute(H5::H5Object& obj, const std::string& name, const std::string& v, Bytes& in) {
  attribute(obj, name, &v, 0, in);
}
void number_attribute(H5::H5Object& obj, const std::string& name, long long v, Bytes& in) {
  attribute(obj, name, nullptr, v, in);
}

/// Extra attributes under fuzzed names (copied or skipped by the merge).
void extra_attributes(H5::H5Object& obj, Bytes& in) {
  for (std::size_t n = in.pick(4) == 3 ? 1 + in.pick(3) : 0; n > 0; --n) {
    const std::string name = in.text();
    try {
      if (in.byte() & 1) {
        text_attribute(obj, name, in.text(), in);
      } else {
        number_attribute(obj, name, in.int64(), in);
      }
    } catch (const H5::Exception&) {
      // a name HDF5 refuses (empty, a duplicate): no such attribute
    }
  }
}

/// One point dataset: `rows` x `cols` (rank 1 when cols == 0) as the sweep writes it, or changed.
/// A change that HDF5 refuses (a fuzzed name that exists or holds a '/') leaves the dataset out.
void point_dataset(H5::Group& g, std::string name, const H5::DataType& type, hsize_t rows,
                   hsize_t cols, Bytes& in) {
  int rank = cols == 0 ? 1 : 2;
  hsize_t dims[4] = {rows, std::max<hsize_t>(cols, 1), 2, 2};
  hsize_t maxdims[4] = {H5S_UNLIMITED, dims[1], 2, 2};
  hsize_t chunk[4] = {std::max<hsize_t>(1, rows), dims[1], 2, 2};
  bool chunked = true;
  bool write = true;
  H5::DataType t = type;
  const std::size_t change = in.pick(16);
  switch (change) {
    case 1: return;                                      // missing
    case 2: dims[0] += 1 + in.pick(3); break;            // more rows than its points
    case 3: dims[0] = rows > 0 ? rows - 1 : 0; break;    // fewer
    case 4: dims[1] += 1; maxdims[1] = chunk[1] = dims[1]; rank = 2; break;  // another width
    case 5: rank = 3 + static_cast<int>(in.pick(2)); break;                  // rank 3 or 4
    case 6: chunked = false; break;                      // contiguous: cannot be extended
    case 7:                                              // another type
      switch (in.pick(5)) {
        case 0: t = H5::PredType::NATIVE_INT32; break;
        case 1: t = H5::PredType::NATIVE_FLOAT; break;
        case 2: t = vlen_string(); break;
        case 3: t = H5::StrType(H5::PredType::C_S1, 8); break;
        default: t = complex_type(); break;
      }
      break;
    case 8:  // a huge row, never written (no chunk is stored)
      dims[1] = maxdims[1] = hsize_t{1} << (30 + in.pick(10));
      chunk[1] = 1024;
      rank = 2;
      write = false;
      break;
    case 9:  // a huge number of rows, never written
      dims[0] = hsize_t{1} << (24 + in.pick(16));
      chunk[0] = 1024;
      write = false;
      break;
    case 10: rank = 0; chunked = false; break;  // a scalar
    case 11: name = in.text(); break;           // a fuzzed name
    default: break;                             // 12: a group, 13: a second name (hard link)
  }
  try {
    if (change == 12) {
      g.createGroup(name);
      return;
    }
    H5::DataSpace space = rank == 0 ? H5::DataSpace(H5S_SCALAR)
                                    : H5::DataSpace(rank, dims, chunked ? maxdims : nullptr);
    H5::DSetCreatPropList plist;
    if (chunked && rank > 0) plist.setChunk(rank, chunk);
    H5::DataSet ds = g.createDataSet(name, t, space, plist);
    text_attribute(ds, "unit", "rad/s", in);
    const hssize_t n = space.getSimpleExtentNpoints();
    if (write && n > 0) {
      if (t.getClass() == H5T_STRING && t.isVariableStr()) {
        const std::vector<const char*> v(static_cast<std::size_t>(n), "x");
        ds.write(v.data(), t);
      } else {
        // 1.5 in every double, some byte pattern in the other types
        std::vector<unsigned char> buf(static_cast<std::size_t>(n) * t.getSize());
        for (std::size_t i = 0; i < buf.size(); ++i) buf[i] = static_cast<unsigned char>(i * 7);
        if (t.getClass() == H5T_FLOAT || t.getClass() == H5T_COMPOUND) {
          const std::vector<double> v(buf.size() / sizeof(double), 1.5);
          std::copy_n(reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(double),
                      buf.begin());
        }
        ds.write(buf.data(), t);
      }
    }
    if (change == 13) {
      H5Lcreate_hard(g.getId(), name.c_str(), g.getId(), (name + "_alias").c_str(), H5P_DEFAULT,
                     H5P_DEFAULT);
    }
  } catch (const H5::Exception&) {
    // left out
  }
}

/// A group as the sweep writes it, or missing, or a dataset of that name.
bool group(H5::H5File& f, const char* name, Bytes& in, H5::Group& out) {
  switch (in.pick(8)) {
    case 1: return false;
    case 2: {
      const hsize_t one = 1;
      f.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &one));
      return false;
    }
    default:
      out = f.createGroup(name);
      return true;
  }
}

struct ShardLayout {
  long long index, count, begin, end, n_points;
};

/// Writes one shard file; H5::Exception when the builder asked for something HDF5 refuses.
void write_shard(const std::string& path, const ShardLayout& s, Bytes& in) {
  H5::H5File f(path, H5F_ACC_TRUNC);
  text_attribute(f, "format", "ringtire-sweep", in);
  number_attribute(f, "format_version", 1, in);
  number_attribute(f, "complete", 1, in);
  text_attribute(f, "spec", "[[quantity]]\nkind = \"natural_frequencies\"\n", in);
  text_attribute(f, "spec_file", "fuzz.toml", in);
  text_attribute(f, "design", "factorial", in);
  number_attribute(f, "n_points", s.n_points, in);
  text_attribute(f, "ringtire_version", "0.1.0", in);
  text_attribute(f, "ringtire_commit", "fuzz", in);
  text_attribute(f, "command_line", "ringtire sweep fuzz.toml --shard", in);
  text_attribute(f, "start_time", "2026-01-01T00:00:0" + std::to_string(s.index) + "Z", in);
  text_attribute(f, "end_time", "2026-01-01T00:01:0" + std::to_string(s.index) + "Z", in);
  text_attribute(f, "fingerprint", "0123456789abcdef", in);
  number_attribute(f, "shard_index", s.index, in);
  number_attribute(f, "shard_count", s.count, in);
  number_attribute(f, "point_begin", s.begin, in);
  number_attribute(f, "point_end", s.end, in);
  extra_attributes(f, in);

  const hsize_t rows = static_cast<hsize_t>(s.end - s.begin);
  H5::Group g;
  if (group(f, "base_parameters", in, g)) {
    const double R = 0.273;
    g.createDataSet("R", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
        .write(&R, H5::PredType::NATIVE_DOUBLE);
    text_attribute(g, "preset", "bohm", in);
  }
  if (group(f, "axes", in, g)) {
    const double kw[3] = {5e5, 7e5, 9e5};
    const hsize_t n = 3;
    g.createDataSet("kw", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &n))
        .write(kw, H5::PredType::NATIVE_DOUBLE);
  }
  if (group(f, "points", in, g)) {
    point_dataset(g, "kw", H5::PredType::NATIVE_DOUBLE, rows, 0, in);
    point_dataset(g, "kv", H5::PredType::NATIVE_DOUBLE, rows, 0, in);
  }
  if (group(f, "quantities", in, g)) {
    point_dataset(g, "natural_frequencies", H5::PredType::NATIVE_DOUBLE, rows, 3, in);
    point_dataset(g, "frf_H22", complex_type(), rows, 4, in);
    extra_attributes(g, in);
  }
  if (group(f, "status", in, g)) {
    point_dataset(g, "natural_frequencies", H5::PredType::NATIVE_UINT8, rows, 0, in);
    point_dataset(g, "frf_H22", H5::PredType::NATIVE_UINT8, rows, 0, in);
  }
}

[[noreturn]] void wrong_output(const std::string& what) {
  std::fprintf(stderr, "sweep-merge accepted the shards but wrote a wrong file: %s\n",
               what.c_str());
  std::abort();
}

/// The dimensions of a dataset (empty for a scalar).
std::vector<hsize_t> extent(const H5::DataSet& ds) {
  const H5::DataSpace space = ds.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(space.getSimpleExtentNdims(), 0)));
  space.getSimpleExtentDims(dims.data());
  return dims;
}

const char* const kPointGroups[] = {"points", "quantities", "status"};

/// What an unsharded run would have written: every group; in every point dataset n_points rows
/// and the width of that dataset in every shard; every point dataset of every shard.
void check_layout(const std::string& path, const std::vector<std::string>& shards) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  long long n_points = -1;
  f.openAttribute("n_points").read(H5::PredType::NATIVE_LLONG, &n_points);
  for (const char* name : {"base_parameters", "axes", "points", "quantities", "status"}) {
    if (!f.nameExists(name)) wrong_output(std::string("no /") + name);
  }
  for (const char* name : kPointGroups) {
    const H5::Group g = f.openGroup(name);
    for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
      const std::string ds = std::string(name) + "/" + g.getObjnameByIdx(i);
      const std::vector<hsize_t> dims = extent(f.openDataSet(ds));
      if (dims.empty() || dims[0] != static_cast<hsize_t>(n_points)) {
        wrong_output("/" + ds + " has " + std::to_string(dims.empty() ? 0 : dims[0]) +
                     " rows, the sweep " + std::to_string(n_points) + " points");
      }
    }
  }
  for (const auto& shard_path : shards) {
    const H5::H5File shard(shard_path, H5F_ACC_RDONLY);
    for (const char* name : kPointGroups) {
      if (!shard.nameExists(name) || shard.childObjType(name) != H5O_TYPE_GROUP) continue;
      const H5::Group g = shard.openGroup(name);
      for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
        const std::string ds = std::string(name) + "/" + g.getObjnameByIdx(i);
        if (g.childObjType(g.getObjnameByIdx(i)) != H5O_TYPE_DATASET) continue;
        if (!f.nameExists(ds)) wrong_output("/" + ds + " of " + shard_path + " is missing");
        std::vector<hsize_t> a = extent(f.openDataSet(ds));
        std::vector<hsize_t> b = extent(shard.openDataSet(ds));
        if (a.size() != b.size() || !std::equal(a.begin() + (a.empty() ? 0 : 1), a.end(),
                                                b.begin() + (b.empty() ? 0 : 1))) {
          wrong_output("/" + ds + " has another shape than in " + shard_path);
        }
      }
    }
  }
}

void check_merged(const std::string& path, const std::vector<std::string>& shards) {
  try {
    check_layout(path, shards);
  } catch (const H5::Exception& e) {
    wrong_output("it cannot be read back: " + e.getDetailMsg());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // RINGTIRE_FUZZ_VERBOSE=1: say what became of the input (when replaying one).
  static const bool verbose = std::getenv("RINGTIRE_FUZZ_VERBOSE") != nullptr;
  H5::Exception::dontPrint();
  Bytes in(data, size);
  // The sweep: 2 shards by default (1 or 3), 0..3 points each.
  const long long count = std::vector<long long>{2, 1, 3, 2}[in.pick(4)];
  std::vector<ShardLayout> layout;
  long long next = 0;
  for (long long k = 0; k < count; ++k) {
    const long long rows = std::vector<long long>{2, 1, 0, 3}[in.pick(4)];
    layout.push_back({k, count, next, next + rows, 0});
    next += rows;
  }
  for (auto& s : layout) s.n_points = next;

  std::vector<std::string> paths;
  try {
    for (const auto& s : layout) {
      paths.push_back((work_dir() / ("shard" + std::to_string(s.index) + ".h5")).string());
      write_shard(paths.back(), s, in);
    }
  } catch (const H5::Exception& e) {
    // the builder asked for a file HDF5 does not write: not an input
    if (verbose) std::fprintf(stderr, "not built: %s\n", e.getDetailMsg().c_str());
    return 0;
  }
  switch (in.pick(8)) {  // the files as given on the command line
    case 1: std::reverse(paths.begin(), paths.end()); break;
    case 2: paths.push_back(paths.front()); break;
    case 3: paths.pop_back(); break;
    default: break;
  }
  const std::string merged = (work_dir() / "merged.h5").string();
  std::remove(merged.c_str());
  try {
    ringtire::sweeps::merge_hdf5(paths, merged, "fuzz");
    if (verbose) std::fprintf(stderr, "merged %zu files\n", paths.size());
    check_merged(merged, paths);
  } catch (const ringtire::InputError& e) {
    // rejected input: not the shards of one sweep
    if (verbose) std::fprintf(stderr, "refused (InputError): %s\n", e.what());
  } catch (const std::runtime_error& e) {
    // rejected input: HDF5 failed while copying
    if (verbose) std::fprintf(stderr, "refused (runtime_error): %s\n", e.what());
  }
  return 0;
}
