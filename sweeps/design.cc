#include "sweeps/design.h"

#include <cmath>
#include <numeric>
#include <sstream>

namespace ringtire::sweeps {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t mix3(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index);
}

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

Design::Design(const SweepSpec& spec) : spec_(&spec) {
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (spec.axes[a].kind != AxisKind::coupled) free_axes_.push_back(a);
  }
  switch (spec.design) {
    case DesignType::factorial: {
      size_ = 1;
      for (std::size_t a : free_axes_) {
        shape_.push_back(spec.axes[a].values.size());
        size_ *= spec.axes[a].values.size();
      }
      break;
    }
    case DesignType::latin_hypercube: {
      size_ = spec.samples;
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
      size_ = 1;
      for (std::size_t a : free_axes_) {
        oat_offset_.push_back(size_);
        size_ += spec.axes[a].values.size();
      }
      break;
    }
  }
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
    case DesignType::latin_hypercube: {
      // Stratum perm[i] of `samples`, uniform position inside it.
      const double u = (static_cast<double>(perm_[k][i]) +
                        unit_random(spec_->seed, 2 * k + 1, i)) /
                       static_cast<double>(size_);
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

void Design::validate_points() const {
  std::vector<double> values(spec_->axes.size());
  for (std::size_t i = 0; i < size_; ++i) {
    const PointParams pt = point(i);
    try {
      pt.params.validate();
      if (!std::isfinite(pt.Omega_rad_s) || std::abs(pt.Omega_rad_s) > 1e4) {
        throw InputError("Omega = " + std::to_string(pt.Omega_rad_s) +
                         " rad/s is out of range: allowed [-1e4, 1e4] rad/s");
      }
    } catch (const InputError& e) {
      axis_values(i, values);
      std::ostringstream os;
      os.precision(10);
      os << spec_->source_name << ":"
         << (spec_->axes.empty() ? 0 : spec_->axes.front().line) << ": design point " << i
         << " (";
      for (std::size_t a = 0; a < values.size(); ++a) {
        os << (a ? ", " : "") << spec_->axes[a].param << " = " << values[a] << " "
           << axis_unit(spec_->axes[a].param);
      }
      os << ") is not physical: " << e.what();
      throw InputError(os.str());
    }
  }
}

}  // namespace ringtire::sweeps
