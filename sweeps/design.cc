#include <ringtire/sweep/design.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <ringtire/sweep/sequences.h>

namespace ringtire::sweeps {
namespace {

std::uint64_t mix3(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return stream_hash(seed, stream, index);
}

/// Streams of the Morris trajectories (the hypercube uses 0 .. 2 k - 1).
constexpr std::uint64_t kMorrisLevelStream = 0x4d6f0001;
constexpr std::uint64_t kMorrisDirectionStream = 0x4d6f0002;
constexpr std::uint64_t kMorrisOrderStream = 0x4d6f0003;

/// Uniform in [0, n) by multiply-shift on the top 32 bits of a hash (n < 2^32).
std::uint64_t below(std::uint64_t hash, std::uint64_t n) { return ((hash >> 32) * n) >> 32; }

void apply(PointParams& pt, const std::string& param, double v) {
  if (param == kOmegaKey) {
    pt.Omega_rad_s = v;
  } else {
    pt.params.*(find_param(param)->field) = v;
  }
}

double read(const PointParams& pt, const std::string& param) {
  return param == kOmegaKey ? pt.Omega_rad_s : pt.params.*(find_param(param)->field);
}

}  // namespace

double Design::unit_random(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return static_cast<double>(mix3(seed, stream, index) >> 11) * 0x1.0p-53;
}

namespace {

/// "100000 x 100000 x 3" for the message of a design that is too large.
std::string shape_text(const SweepSpec& spec, const std::vector<std::size_t>& free_axes) {
  std::string out;
  for (std::size_t a : free_axes) {
    out += (out.empty() ? "" : " x ") + std::to_string(spec.axes[a].values.size()) + " (" +
           spec.axes[a].param + ")";
  }
  return out;
}

std::string count_text(long double n) {
  std::ostringstream os;
  os.precision(4);
  os << static_cast<double>(n);
  return os.str();
}

}  // namespace

Design::Design(const SweepSpec& spec) : spec_(&spec) {
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (spec.axes[a].kind != AxisKind::coupled) free_axes_.push_back(a);
  }
  // The size in O(axes), in long double so that no product can overflow before the check.
  long double n = 1.0L;
  std::string how;
  switch (spec.design) {
    case DesignType::factorial:
      for (std::size_t a : free_axes_) n *= static_cast<long double>(spec.axes[a].values.size());
      how = free_axes_.empty() ? "the base point" : "factorial " + shape_text(spec, free_axes_);
      break;
    case DesignType::latin_hypercube:
      n = static_cast<long double>(spec.samples);
      how = "latin-hypercube, design.samples";
      break;
    case DesignType::one_at_a_time:
      for (std::size_t a : free_axes_) n += static_cast<long double>(spec.axes[a].values.size());
      how = "one-at-a-time, the base point + " + shape_text(spec, free_axes_);
      break;
    case DesignType::sobol:
    case DesignType::halton:
      n = static_cast<long double>(spec.samples);
      how = std::string(to_string(spec.design)) + ", design.samples";
      break;
    case DesignType::morris:
      n = static_cast<long double>(spec.trajectories) *
          static_cast<long double>(free_axes_.size() + 1);
      how = "morris, design.trajectories x (" + std::to_string(free_axes_.size()) + " axes + 1)";
      break;
    case DesignType::saltelli:
      n = static_cast<long double>(spec.samples) * static_cast<long double>(free_axes_.size() + 2);
      how = "saltelli, design.samples x (" + std::to_string(free_axes_.size()) + " axes + 2)";
      break;
  }
  const std::size_t limit = std::min(spec.max_points, kMaxDesignPoints);
  if (n > static_cast<long double>(limit)) {
    const std::string line =
        spec.axes.empty() ? "" : ":" + std::to_string(spec.axes.front().line);
    throw InputError(
        spec.source_name + line + ": the design has " + count_text(n) + " points (" + how +
        "), more than the limit of " + std::to_string(limit) + " points" +
        (limit < kMaxDesignPoints
             ? "; check the counts, or raise the limit with --max-points N (at most " +
                   std::to_string(kMaxDesignPoints) + ")"
             : " (the largest design ringtire runs; split it into several sweeps)"));
  }
  size_ = static_cast<std::size_t>(n);
  switch (spec.design) {
    case DesignType::factorial: {
      for (std::size_t a : free_axes_) shape_.push_back(spec.axes[a].values.size());
      break;
    }
    case DesignType::latin_hypercube: {
      // One Fisher-Yates permutation of the strata per axis, driven by the own generator so the
      // design is the same on every platform and standard library.
      for (std::size_t k = 0; k < free_axes_.size(); ++k) {
        std::vector<std::uint32_t> perm(size_);
        std::iota(perm.begin(), perm.end(), 0U);
        for (std::size_t i = size_; i > 1; --i) {
          const std::uint64_t r = mix3(spec.seed, 2 * k, i);
          // Uniform in [0, i) by multiply-shift on the top 32 bits (samples < 2^32).
          const std::size_t j = static_cast<std::size_t>(((r >> 32) * i) >> 32);
          std::swap(perm[i - 1], perm[j]);
        }
        perm_.push_back(std::move(perm));
      }
      break;
    }
    case DesignType::one_at_a_time: {
      std::size_t first = 1;
      for (std::size_t a : free_axes_) {
        oat_offset_.push_back(first);
        first += spec.axes[a].values.size();
      }
      break;
    }
    case DesignType::sobol:
    case DesignType::halton:
    case DesignType::morris:
    case DesignType::saltelli:
      break;  // every point from its index
  }
}

double Design::unit_value(std::size_t k, std::size_t i) const {
  const SweepSpec& spec = *spec_;
  const std::size_t dims = free_axes_.size();
  switch (spec.design) {
    case DesignType::latin_hypercube:
      // Stratum perm[i] of `samples`, uniform position inside it.
      return (static_cast<double>(perm_[k][i]) + unit_random(spec.seed, 2 * k + 1, i)) /
             static_cast<double>(size_);
    case DesignType::sobol:
      return sobol_point(i, static_cast<unsigned>(k), spec.scramble, spec.seed);
    case DesignType::halton:
      return halton_point(i, static_cast<unsigned>(k), spec.scramble, spec.seed);
    case DesignType::saltelli: {
      // Blocks of N points: A (dimension k of the 2k-dimensional sample), B (dimension
      // dims + k), then AB_j: A with column j taken from B (Saltelli et al. 2010, Sec. 3).
      const std::size_t block = i / spec.samples;
      const std::size_t row = i % spec.samples;
      const bool from_b = block == 1 || (block >= 2 && block - 2 == k);
      return sobol_point(row, static_cast<unsigned>(from_b ? dims + k : k), spec.scramble,
                         spec.seed);
    }
    case DesignType::morris: {
      // Trajectory t, step j (Morris 1991): each axis starts at a random level l in
      // [0, p/2) (moving up) or l + p/2 (moving down); the axes move one after another in a
      // random order, each by delta = p / (2 (p - 1)) of the unit range (Campolongo et al.
      // 2007), i.e. p/2 levels.
      const std::size_t t = i / (dims + 1);
      const std::size_t j = i % (dims + 1);
      const std::uint64_t p = static_cast<std::uint64_t>(spec.levels);
      // The order: a Fisher-Yates permutation of the axes, seeded per trajectory.
      std::vector<std::size_t> order(dims);
      std::iota(order.begin(), order.end(), std::size_t{0});
      for (std::size_t m = dims; m > 1; --m) {
        std::swap(order[m - 1], order[below(mix3(spec.seed, kMorrisOrderStream, t * dims + m), m)]);
      }
      const std::size_t rank =
          static_cast<std::size_t>(std::find(order.begin(), order.end(), k) - order.begin());
      const std::uint64_t l = below(mix3(spec.seed, kMorrisLevelStream, t * dims + k), p / 2);
      const bool up = (mix3(spec.seed, kMorrisDirectionStream, t * dims + k) >> 63) != 0;
      const std::uint64_t start = up ? l : l + p / 2;
      const std::uint64_t end = up ? l + p / 2 : l;
      const std::uint64_t level = rank < j ? end : start;
      return static_cast<double>(level) / static_cast<double>(p - 1);
    }
    case DesignType::factorial:
    case DesignType::one_at_a_time:
      break;
  }
  throw std::logic_error("Design::unit_value: the design samples no ranges");
}

void Design::unit_values(std::size_t i, std::span<double> out) const {
  for (std::size_t k = 0; k < free_axes_.size(); ++k) out[k] = unit_value(k, i);
}

double Design::free_value(std::size_t k, std::size_t i) const {
  const Axis& axis = spec_->axes[free_axes_[k]];
  switch (spec_->design) {
    case DesignType::factorial: {
      // Mixed radix, last axis fastest.
      std::size_t rest = i;
      for (std::size_t m = free_axes_.size(); m-- > k + 1;) rest /= shape_[m];
      return axis.values[rest % shape_[k]];
    }
    case DesignType::latin_hypercube:
    case DesignType::sobol:
    case DesignType::halton:
    case DesignType::morris:
    case DesignType::saltelli: {
      const double u = unit_value(k, i);
      if (axis.kind == AxisKind::log) {
        return std::exp(std::log(axis.from) + (std::log(axis.to) - std::log(axis.from)) * u);
      }
      return axis.from + (axis.to - axis.from) * u;
    }
    case DesignType::one_at_a_time: {
      const std::size_t first = oat_offset_[k];
      if (i >= first && i < first + axis.values.size()) return axis.values[i - first];
      PointParams base{spec_->base, spec_->model.Omega_rad_s};
      return read(base, axis.param);
    }
  }
  return 0.0;
}

void Design::axis_values(std::size_t i, std::span<double> out) const {
  PointParams pt = point(i);
  for (std::size_t a = 0; a < spec_->axes.size(); ++a) out[a] = read(pt, spec_->axes[a].param);
}

PointParams Design::point(std::size_t i) const {
  PointParams pt{spec_->base, spec_->model.Omega_rad_s};
  for (std::size_t k = 0; k < free_axes_.size(); ++k) {
    apply(pt, spec_->axes[free_axes_[k]].param, free_value(k, i));
  }
  for (const Axis& a : spec_->axes) {
    if (a.kind == AxisKind::coupled) apply(pt, a.param, a.factor * read(pt, a.coupled_to) + a.offset);
  }
  return pt;
}

std::vector<PointParams> Design::extreme_points() const {
  const SweepSpec& spec = *spec_;
  // Smallest and largest value of each free axis.
  std::vector<std::pair<double, double>> ends;
  for (std::size_t a : free_axes_) {
    const Axis& axis = spec.axes[a];
    if (samples_ranges(spec.design)) {
      ends.emplace_back(axis.from, axis.to);
    } else {
      const auto [lo, hi] = std::minmax_element(axis.values.begin(), axis.values.end());
      ends.emplace_back(*lo, *hi);
    }
  }
  auto finish = [&](PointParams pt) {
    for (const Axis& a : spec.axes) {
      if (a.kind == AxisKind::coupled) apply(pt, a.param, a.factor * read(pt, a.coupled_to) + a.offset);
    }
    return pt;
  };
  const PointParams base{spec.base, spec.model.Omega_rad_s};
  std::vector<PointParams> out;
  if (spec.design == DesignType::one_at_a_time) {
    out.push_back(finish(base));
    for (std::size_t k = 0; k < free_axes_.size(); ++k) {
      for (double v : {ends[k].first, ends[k].second}) {
        PointParams pt = base;
        apply(pt, spec.axes[free_axes_[k]].param, v);
        out.push_back(finish(pt));
      }
    }
    return out;
  }
  // Every corner: bit k of the mask picks the lower or upper end of free axis k (a design has at
  // most one axis per parameter, so at most 2^16 corners).
  const std::size_t corners = std::size_t{1} << free_axes_.size();
  for (std::size_t mask = 0; mask < corners; ++mask) {
    PointParams pt = base;
    for (std::size_t k = 0; k < free_axes_.size(); ++k) {
      apply(pt, spec.axes[free_axes_[k]].param, (mask >> k) & 1 ? ends[k].second : ends[k].first);
    }
    out.push_back(finish(pt));
  }
  return out;
}

void Design::validate(const std::function<void(const PointParams&)>& check) const {
  if (size_ == 0) return;
  for (const PointParams& pt : extreme_points()) {
    try {
      pt.params.validate();
      check_Omega(pt.Omega_rad_s);
      if (check) check(pt);
    } catch (const InputError& e) {
      std::ostringstream os;
      os.precision(10);
      os << spec_->source_name;
      if (!spec_->axes.empty()) os << ":" << spec_->axes.front().line;
      os << ": the design reaches ";
      if (spec_->axes.empty()) {
        os << "the base point";
      } else {
        os << "the point (";
        for (std::size_t a = 0; a < spec_->axes.size(); ++a) {
          os << (a ? ", " : "") << spec_->axes[a].param << " = " << read(pt, spec_->axes[a].param)
             << " " << axis_unit(spec_->axes[a].param);
        }
        os << ")";
      }
      os << ", which is not valid: " << e.what();
      throw InputError(os.str());
    }
  }
}

}  // namespace ringtire::sweeps
