// Natural-frequency quantities (thesis Ch. 3) from solver/include/ringtire/modes.h:
//   natural_frequencies  omega_n of the chosen orders, sets and branches          [rad/s]
//   lowest_high_set      the lowest high-set (extensional) natural frequency,
//                        min over n = 0..n_max of |omega| (Section 3.4.2, docs/errata.md) [rad/s]
//   mode_shape           the radial and tangential displacement w, v of one natural mode at
//                        `points` angles around the ring, Eqs. (3.22)/(3.23), normalized as
//                        natural_mode() (largest ring amplitude 1) [-]
//   natural_frequency_derivatives
//                        d omega_n / d p of the chosen roots for each parameter of `wrt`
//                        (solver/include/ringtire/derivatives.h), one dataset per parameter
//                        [rad/s per unit of p]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <ringtire/modes.h>
#include <ringtire/derivatives.h>
#include "sweeps/list_text.h"
#include <ringtire/sweep/quantity.h>

namespace ringtire::sweeps {
namespace {

class NoWorkspace final : public QuantityWorkspace {};

using Column = RootKey;

ModeOptions mode_options(QuantityOptions& o) {
  const ModelSpec& m = o.spec().model;
  ModeOptions opt;
  opt.ring = parse_ring_type(o.choice("ring", to_string(m.ring), {"inextensible", "extensible"}));
  opt.wheel = parse_wheel_type(o.choice("wheel", to_string(m.wheel), {"free", "fixed"}));
  opt.pressure = m.pressure;
  opt.frame = parse_frame(o.choice("frame", to_string(m.frame), {"rotating", "nonrotating"}));
  return opt;
}

/// What natural_frequencies gives of each root.
enum class RootValue { omega, growth, D, E };

class NaturalFrequencies final : public Quantity {
 public:
  NaturalFrequencies(ModeOptions opt, RootValue value, bool all, std::vector<Column> cols,
                     std::string u)
      : opt_(opt), value_(value), all_(all), cols_(std::move(cols)) {
    unit = std::move(u);
    const char* what[] = {"natural frequency", "growth rate |Im omega| of the natural frequency",
                          "mode-shape ratio D = jB/A", "mode-shape ratio E (C/A, Theta_r/B)"};
    description = std::string(what[static_cast<int>(value_)]) + " (" + to_string(opt_.frame) +
                  " frame, " + to_string(opt_.ring) + " ring, " + to_string(opt_.wheel) + " wheel)";
    for (const auto& c : cols_) columns.push_back(root_label(c));
    roots = cols_;
    // D is infinite for a purely tangential mode (n = 0): a value, not a singular point.
    nan_is_missing = value_ == RootValue::D;
  }
  std::size_t size() const override { return cols_.size(); }
  double flops_per_entry() const override { return 2e4; }  // a small eigenproblem + polish
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }

  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    Status status = Status::ok;
    int cached_n = -1;
    std::vector<NaturalFrequency> roots_n;
    for (std::size_t c = begin; c < end; ++c) {
      const Column& col = cols_[c];
      if (col.n != cached_n) {
        cached_n = col.n;
        try {
          roots_n = natural_frequencies(pt.point->params, opt_, col.n, pt.point->Omega_rad_s);
        } catch (const std::exception&) {
          roots_n.clear();
        }
      }
      // The rank-th root of this set and branch; a root asked for by name (set low, high,
      // rigid or both) must be the only one.
      int found = 0;
      const NaturalFrequency* root = nullptr;
      for (const auto& r : roots_n) {
        if (r.set == col.set && r.branch == col.branch) {
          if (found == col.rank) root = &r;
          ++found;
        }
      }
      const bool ok = root != nullptr && (all_ || found == 1);
      out[c - begin] = ok ? value_of(pt, *root) : std::numeric_limits<double>::quiet_NaN();
      if (!ok) status = Status::failed;
    }
    return status;
  }

 private:
  double value_of(const PointContext& pt, const NaturalFrequency& r) const {
    switch (value_) {
      case RootValue::omega:
        return r.omega_rad_s;
      case RootValue::growth:
        return r.growth_rad_s;
      case RootValue::D:
      case RootValue::E: {
        const NaturalMode m = natural_mode(pt.point->params, opt_, r.n, pt.point->Omega_rad_s, r);
        return value_ == RootValue::D ? m.D : m.E;
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  ModeOptions opt_;
  RootValue value_;
  bool all_;  ///< set = "all": every root by rank, duplicates of set and branch included
  std::vector<Column> cols_;
};

/// The roots of order n that a request (set, branch) selects, in the solver's order (rigid,
/// then ascending: high backward, low backward, low forward, high forward), from the base point.
std::vector<Column> selected_roots(const QuantityOptions& o, const ModeOptions& opt, int n,
                                   const std::string& set, const std::string& branch) {
  std::vector<Column> cols;
  if (set == "all") {
    const auto roots = natural_frequencies(o.spec().base, opt, n, o.spec().model.Omega_rad_s);
    for (std::size_t i = 0; i < roots.size(); ++i) {
      const auto& r = roots[i];
      if (branch != "both" && branch != to_string(r.branch)) continue;
      int rank = 0;
      for (std::size_t k = 0; k < i; ++k) {
        rank += roots[k].set == r.set && roots[k].branch == r.branch ? 1 : 0;
      }
      cols.push_back({n, r.set, r.branch, rank});
    }
    return cols;
  }
  for (FrequencySet s : {FrequencySet::low, FrequencySet::high, FrequencySet::rigid}) {
    const bool wanted = set == to_string(s) || (set == "both" && s != FrequencySet::rigid);
    if (!wanted) continue;
    for (Branch b : {Branch::forward, Branch::backward}) {
      if (s == FrequencySet::rigid && b == Branch::backward) continue;  // listed once, forward
      if (branch != "both" && branch != to_string(b)) continue;
      cols.push_back({n, s, b});
    }
  }
  return cols;
}

/// The roots of `set` and `branch` for the orders ns. Every requested root must exist for this
/// model, once (set = "all" ranks duplicates): checked on the base point, so a wrong request is an
/// input error rather than a sweep of NaN.
std::vector<Column> checked_roots(const QuantityOptions& o, const ModeOptions& opt,
                                  const std::vector<int>& ns, const std::string& set,
                                  const std::string& branch) {
  std::vector<Column> cols;
  for (int n : ns) {
    for (const Column& c : selected_roots(o, opt, n, set, branch)) cols.push_back(c);
  }
  for (const auto& c : cols) {
    const auto roots = natural_frequencies(o.spec().base, opt, c.n, o.spec().model.Omega_rad_s);
    int found = 0;
    for (const auto& r : roots) found += r.set == c.set && r.branch == c.branch ? 1 : 0;
    if (found == 0) {
      o.fail(std::string("the model has no ") + to_string(c.set) + " " + to_string(c.branch) +
             " root for n = " + std::to_string(c.n));
    }
    if (found > 1 && set != "all") {
      o.fail("the model has " + std::to_string(found) + " " + to_string(c.set) + " " +
             to_string(c.branch) + " roots for n = " + std::to_string(c.n) +
             " (without the follower pressure term the free wheel's n = 0 has two low pairs): "
             "use set = \"all\", which tells them apart by rank");
    }
  }
  return cols;
}

std::unique_ptr<Quantity> build_natural_frequencies(QuantityOptions& o) {
  const ModeOptions opt = mode_options(o);
  const std::vector<int> ns = o.integer_list("n", {0, 1, 2, 3, 4, 5, 6}, 0, kMaxModeOrder);
  const std::string set = o.choice("set", "low", {"low", "high", "both", "rigid", "all"});
  const std::string branch = o.choice("branch", "both", {"forward", "backward", "both"});
  const std::string value = o.choice("value", "omega", {"omega", "growth", "D", "E"});
  if ((set == "high" || set == "both") && opt.ring != RingType::extensible) {
    o.fail("set = '" + set +
           "' needs ring = \"extensible\" (the in-extensible ring has no "
           "high set)");
  }
  if (set == "rigid" && opt.wheel != WheelType::free) {
    o.fail("set = 'rigid' needs wheel = \"free\" (a fixed wheel has no rigid-body roots)");
  }
  std::vector<Column> cols = checked_roots(o, opt, ns, set, branch);
  const bool has_n0 = std::find(ns.begin(), ns.end(), 0) != ns.end();
  const bool only_n0 = has_n0 && ns.size() == 1;
  const RootValue v = value == "omega"    ? RootValue::omega
                      : value == "growth" ? RootValue::growth
                      : value == "D"      ? RootValue::D
                                          : RootValue::E;
  // E is C/A (dimensionless) for n >= 1 and Theta_r/B [rad/m] for n = 0 (Eq. 3.18b); with both
  // in one quantity the unit reads "1 or rad/m".
  const std::string unit = v == RootValue::omega || v == RootValue::growth ? "rad/s"
                           : v == RootValue::D                             ? "1"
                           : only_n0                                       ? "rad/m"
                           : has_n0                                        ? "1 or rad/m"
                                                                           : "1";
  return std::make_unique<NaturalFrequencies>(opt, v, set == "all", std::move(cols), unit);
}

class LowestHighSet final : public Quantity {
 public:
  LowestHighSet(ModeOptions opt, int n_max) : opt_(opt), n_max_(n_max) {
    unit = "rad/s";
    description = std::string("lowest high-set natural frequency |omega| over n = 0..") +
                  std::to_string(n_max) + " (" + to_string(opt_.frame) + " frame)";
    columns = {"omega_rad_s"};
  }
  std::size_t size() const override { return 1; }
  double flops_per_entry() const override { return 2e4 * (n_max_ + 1); }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t, std::size_t,
                  std::span<double> out) const override {
    double lowest = std::numeric_limits<double>::infinity();
    try {
      for (int n = 0; n <= n_max_; ++n) {
        for (const auto& r : natural_frequencies(pt.point->params, opt_, n, pt.point->Omega_rad_s)) {
          if (r.set == FrequencySet::high) lowest = std::min(lowest, std::abs(r.omega_rad_s));
        }
      }
    } catch (const std::exception&) {
      out[0] = std::numeric_limits<double>::quiet_NaN();
      return Status::failed;
    }
    if (!std::isfinite(lowest)) {
      out[0] = std::numeric_limits<double>::quiet_NaN();
      return Status::failed;
    }
    out[0] = lowest;
    return Status::ok;
  }

 private:
  ModeOptions opt_;
  int n_max_;
};

std::unique_ptr<Quantity> build_lowest_high_set(QuantityOptions& o) {
  ModeOptions opt = mode_options(o);
  if (opt.ring != RingType::extensible) {
    o.fail("needs ring = \"extensible\" (set it in [model] or in this quantity)");
  }
  const int n_max = o.integer("n_max", 6, 0, kMaxModeOrder);
  return std::make_unique<LowestHighSet>(opt, n_max);
}

class ModeShape final : public Quantity {
 public:
  ModeShape(ModeOptions opt, int n, FrequencySet set, Branch branch, int points,
            const std::string& name)
      : opt_(opt), n_(n), set_(set), branch_(branch), points_(points) {
    const std::string what = std::string(" of the mode n = ") + std::to_string(n) + ", " +
                             to_string(set) + " set, " + to_string(branch) + " (" +
                             to_string(opt_.ring) + " ring, " + to_string(opt_.wheel) +
                             " wheel, t = 0, largest ring amplitude 1)";
    parts.push_back({name + "_w", "1", "radial displacement w" + what});
    parts.push_back({name + "_v", "1", "tangential displacement v" + what});
    unit = parts.front().unit;
    description = parts.front().description;
    // The angles of sample_mode_shape(): theta_i = 2 pi i / (points - 1), i = 0..points-1.
    for (int i = 0; i < points; ++i) {
      const double theta = 2.0 * std::numbers::pi * i / (points - 1);
      char buf[48];
      std::snprintf(buf, sizeof buf, "theta_rad=%.17g", theta);
      columns.push_back(buf);
      coordinates.push_back(theta);
    }
  }
  std::size_t size() const override { return 2 * static_cast<std::size_t>(points_); }
  double flops_per_entry() const override { return 2e4 / points_ + 50; }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }

  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    const auto fail = [&] {
      for (std::size_t e = begin; e < end; ++e) out[e - begin] = std::numeric_limits<double>::quiet_NaN();
      return Status::failed;
    };
    SampledShape shape;
    try {
      // The root must exist exactly once, as for natural_frequencies.
      int found = 0;
      NaturalFrequency root;
      for (const auto& r :
           natural_frequencies(pt.point->params, opt_, n_, pt.point->Omega_rad_s)) {
        if (r.set == set_ && r.branch == branch_) {
          root = r;
          ++found;
        }
      }
      if (found != 1) return fail();
      const NaturalMode mode =
          natural_mode(pt.point->params, opt_, n_, pt.point->Omega_rad_s, root);
      shape = sample_mode_shape(mode, points_);
    } catch (const std::exception&) {
      return fail();
    }
    // Entry e belongs to part e % 2 (w, v) at angle e / 2.
    for (std::size_t e = begin; e < end; ++e) {
      const std::size_t i = e / 2;
      out[e - begin] = e % 2 == 0 ? shape.w[i] : shape.v[i];
    }
    for (std::size_t e = begin; e < end; ++e) {
      if (!std::isfinite(out[e - begin])) return Status::singular;
    }
    return Status::ok;
  }

 private:
  ModeOptions opt_;
  int n_;
  FrequencySet set_;
  Branch branch_;
  int points_;
};

std::unique_ptr<Quantity> build_mode_shape(QuantityOptions& o) {
  const ModeOptions opt = mode_options(o);
  const int n = o.integer("n", 2, 0, kMaxModeOrder);
  const std::string set = o.choice("set", "low", {"low", "high"});
  const std::string branch = o.choice("branch", "forward", {"forward", "backward"});
  const int points = o.integer("points", 181, 2, 100000);
  if (set != "low" && opt.ring != RingType::extensible) {
    o.fail("set = '" + set + "' needs ring = \"extensible\" (the in-extensible ring has no "
           "high set)");
  }
  const FrequencySet s = set == "low" ? FrequencySet::low : FrequencySet::high;
  const Branch b = branch == "forward" ? Branch::forward : Branch::backward;
  // The requested root must exist at the base point (a wrong request is an input error).
  bool found = false;
  for (const auto& r : natural_frequencies(o.spec().base, opt, n, o.spec().model.Omega_rad_s)) {
    found = found || (r.set == s && r.branch == b);
  }
  if (!found) {
    o.fail("the model has no " + set + " " + branch + " root for n = " + std::to_string(n));
  }
  return std::make_unique<ModeShape>(opt, n, s, b, points, o.quantity().name);
}

/// d omega / d p of the selected roots: part k is the derivative by wrt[k]; entry e is root
/// e / parts of part e % parts.
class FrequencyDerivatives final : public Quantity {
 public:
  FrequencyDerivatives(ModeOptions opt, std::vector<Column> cols, std::vector<std::string> wrt,
                       const std::string& name)
      : opt_(opt), cols_(std::move(cols)), wrt_(std::move(wrt)) {
    const std::string what = std::string(" of the natural frequency (") + to_string(opt_.frame) +
                             " frame, " + to_string(opt_.ring) + " ring, " + to_string(opt_.wheel) +
                             " wheel)";
    for (const auto& key : wrt_) {
      std::string u = "(rad/s)/(";
      u += derivative_key_unit(key);
      u += ")";
      parts.push_back({name + "_" + key, u, "d omega / d " + key + what});
    }
    unit = parts.front().unit;
    description = parts.front().description;
    for (const auto& c : cols_) columns.push_back(root_label(c));
    roots = cols_;
  }
  std::size_t size() const override { return cols_.size() * wrt_.size(); }
  // a small eigenproblem and its SVD per root, two blocks per parameter
  double flops_per_entry() const override { return 4e4; }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    Status status = Status::ok;
    const std::size_t np = wrt_.size();
    int cached_n = -1;
    std::vector<FrequencyDerivative> derivs;
    for (std::size_t e = begin; e < end; ++e) {
      const Column& col = cols_[e / np];
      if (col.n != cached_n) {
        cached_n = col.n;
        try {
          derivs = natural_frequency_derivatives(pt.point->params, opt_, col.n,
                                                 pt.point->Omega_rad_s, wrt_);
        } catch (const std::exception&) {
          derivs.clear();
        }
      }
      // the rank-th root of the set and branch, as natural_frequencies selects it
      int found = 0;
      const FrequencyDerivative* root = nullptr;
      for (const auto& d : derivs) {
        if (d.frequency.set == col.set && d.frequency.branch == col.branch) {
          if (found == col.rank) root = &d;
          ++found;
        }
      }
      const double v =
          root != nullptr ? root->d_omega[e % np] : std::numeric_limits<double>::quiet_NaN();
      out[e - begin] = v;
      if (root == nullptr) {
        status = Status::failed;
      } else if (!std::isfinite(v) && status == Status::ok) {
        status = Status::singular;  // a double root: the derivative is not defined
      }
    }
    return status;
  }

 private:
  ModeOptions opt_;
  std::vector<Column> cols_;
  std::vector<std::string> wrt_;
};

std::unique_ptr<Quantity> build_frequency_derivatives(QuantityOptions& o) {
  const ModeOptions opt = mode_options(o);
  const std::vector<int> ns = o.integer_list("n", {0, 1, 2, 3, 4, 5, 6}, 0, kMaxModeOrder);
  const std::string set = o.choice("set", "low", {"low", "high", "both", "rigid", "all"});
  const std::string branch = o.choice("branch", "both", {"forward", "backward", "both"});
  if (!o.has("wrt"))
    o.fail("needs wrt = [\"EI\", \"kw\", ...] (the parameters to differentiate by)");
  const std::vector<std::string> wrt = split_list(o.text("wrt", ""));
  try {
    check_derivative_keys(wrt, mode_derivative_keys(), "natural-frequency derivatives");
  } catch (const InputError& e) {
    o.fail(e.what());
  }
  if ((set == "high" || set == "both") && opt.ring != RingType::extensible) {
    o.fail("set = '" + set +
           "' needs ring = \"extensible\" (the in-extensible ring has no "
           "high set)");
  }
  std::vector<Column> cols = checked_roots(o, opt, ns, set, branch);
  return std::make_unique<FrequencyDerivatives>(opt, std::move(cols), wrt, o.quantity().name);
}

}  // namespace

void add_mode_quantities(std::vector<QuantityKind>& registry) {
  registry.push_back({"natural_frequencies",
                      "natural frequencies per order n, low/high/rigid set, forward/backward "
                      "branch; or their growth rate or mode-shape ratio D, E",
                      &build_natural_frequencies, "ring, wheel, frame, n, set, branch, value"});
  registry.push_back({"lowest_high_set", "the lowest high-set natural frequency over n = 0..n_max",
                      &build_lowest_high_set, "ring, wheel, frame, n_max"});
  registry.push_back({"mode_shape",
                      "w and v of one natural mode at `points` angles around the ring",
                      &build_mode_shape, "ring, wheel, frame, n, set, branch, points"});
  registry.push_back({"natural_frequency_derivatives",
                      "d omega / d p of the natural frequencies for the parameters of wrt",
                      &build_frequency_derivatives, "ring, wheel, frame, n, set, branch, wrt"});
}

}  // namespace ringtire::sweeps
