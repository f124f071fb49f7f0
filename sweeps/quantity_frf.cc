// Transfer-function quantities (thesis Ch. 6 and 7) from solver/transfer.h and synthesis.h:
//   frf        any named function of `ringtire frf` (free H.., Case I/II/III Ha1 .. Hg3, and
//              T11 .. T55 between two treadband points with points = "PHI,PHI0" [deg]) on the
//              frequency grid, complex; several functions of one model are evaluated together
//              (one n-series sum per frequency) and written as one dataset each
//   frf_peaks  resonances and antiresonances of one function over the grid, refined by parabolic
//              interpolation of log|H| (peaks.h): frequency and magnitude of the first `count`
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "solver/transfer.h"
#include "sweeps/peaks.h"
#include "sweeps/quantity.h"

namespace ringtire::sweeps {
namespace {

/// Frequencies evaluated together in one work item.
constexpr std::size_t kFrequencyBlock = 256;

using Motion = ringtire::Quantity;  // receptance / mobility / accelerance

FrfOptions frf_options(QuantityOptions& o) {
  const ModelSpec& m = o.spec().model;
  FrfOptions f;
  f.ring = parse_ring_type(o.choice("ring", to_string(m.ring), {"inextensible", "extensible"}));
  f.pressure = m.pressure;
  f.damping = parse_damping_model(m.damping);
  f.modes = m.modes;
  f.tail = m.tail;
  if (o.has("points")) {
    // points = "PHI,PHI0" [deg]: T(phi, phi0) of Eq. (6.11) instead of the contact point, as
    // `ringtire frf --points`; the T11 .. T55 names then apply.
    const std::string text = o.text("points", "");
    const auto comma = text.find(',');
    double phi = NAN;
    double phi0 = NAN;
    try {
      std::size_t used = 0;
      if (comma != std::string::npos) {
        phi = std::stod(text.substr(0, comma), &used);
        if (used != comma) phi = NAN;
        const std::string second = text.substr(comma + 1);
        phi0 = std::stod(second, &used);
        if (used != second.size()) phi0 = NAN;
      }
    } catch (const std::exception&) {
      phi = NAN;
    }
    if (!std::isfinite(phi) || !std::isfinite(phi0)) {
      o.fail("points = \"" + text + "\" must be two angles \"PHI,PHI0\" in degrees");
    }
    f.phi_rad = phi * std::numbers::pi / 180.0;
    f.phi0_rad = phi0 * std::numbers::pi / 180.0;
  }
  return f;
}

/// The model of the last point a thread evaluated, rebuilt when the point changes.
class FrfCache final : public QuantityWorkspace {
 public:
  /// tolerance > 0: N from choose_modes over the whole grid (so every block of the point gets
  /// the same N, whichever thread evaluates it).
  const FrfModel& model(const PointContext& pt, const FrfOptions& base, double tolerance,
                        std::span<const double> grid) {
    if (!model_ || point_ != pt.index) {
      FrfOptions o = base;
      o.Omega_rad_s = pt.point->Omega_rad_s;
      if (tolerance > 0.0) o.modes = choose_modes(pt.point->params, o, grid, tolerance);
      ws_.reset();
      model_ = std::make_unique<FrfModel>(pt.point->params, o);
      ws_ = std::make_unique<FrfWorkspace>(*model_);
      point_ = pt.index;
    }
    return *model_;
  }
  FrfWorkspace& ws() { return *ws_; }
  std::vector<std::complex<double>> values;
  std::vector<double> magnitude;

 private:
  std::size_t point_ = 0;
  std::unique_ptr<FrfModel> model_;
  std::unique_ptr<FrfWorkspace> ws_;
};

std::vector<const FunctionInfo*> resolve(QuantityOptions& o, const std::vector<std::string>& names,
                                         const FrfOptions& f) {
  try {
    return resolve_functions(names, f);
  } catch (const InputError& e) {
    o.fail(e.what());
  }
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t c = text.find(',', start);
    out.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

class FrfQuantity final : public Quantity {
 public:
  FrfQuantity(FrfOptions opt, std::vector<const FunctionInfo*> fns, Motion motion,
              const std::vector<double>& grid, const std::string& prefix)
      : opt_(opt), fns_(std::move(fns)), motion_(motion), grid_(grid) {
    is_complex = true;
    on_frequency_grid = true;
    for (const auto* f : fns_) {
      parts.push_back({prefix + f->name, function_unit(*f, motion_),
                       std::string(f->meaning) + " (" + ringtire::to_string(motion_) + ", " +
                           ringtire::to_string(opt_.ring) + " ring, N = " +
                           std::to_string(opt_.modes) + ")"});
    }
    unit = parts.front().unit;
    description = parts.front().description;
  }
  std::size_t size() const override { return grid_.size() * fns_.size(); }
  std::size_t block_size() const override { return kFrequencyBlock * fns_.size(); }
  // Per frequency, per order n >= 2 about 100 flops (a 2x2 complex solve and the accumulation of
  // T_dn T_mn T_fn); shared by the functions of the group.
  double flops_per_entry() const override {
    return 100.0 * opt_.modes / static_cast<double>(fns_.size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<FrfCache>();
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t begin,
                  std::size_t end, std::span<double> out) const override {
    auto& cache = static_cast<FrfCache&>(w);
    const FrfModel& model = cache.model(pt, opt_, tolerance_, grid_);
    const std::size_t nf = fns_.size();
    // std::complex<double> is layout-compatible with double[2] ([complex.numbers]).
    auto* values = reinterpret_cast<std::complex<double>*>(out.data());
    bool ok = true;
    for (std::size_t e = begin; e < end; e += nf) {
      ok = evaluate_named(model, cache.ws(), grid_[e / nf], fns_, motion_,
                          std::span<std::complex<double>>(values + (e - begin), nf)) && ok;
    }
    return ok ? Status::ok : Status::singular;
  }

 private:
  FrfOptions opt_;
  std::vector<const FunctionInfo*> fns_;
  Motion motion_;
  std::vector<double> grid_;

 public:
  double tolerance_ = 0.0;
};

std::unique_ptr<Quantity> build_frf(QuantityOptions& o) {
  const FrfOptions f = frf_options(o);
  std::vector<std::string> names;
  if (o.has("function") == o.has("functions")) {
    o.fail("give either function = \"H22\" or functions = [\"H11\", \"H22\", ...]");
  }
  names = split(o.has("function") ? o.text("function", "") : o.text("functions", ""));
  const Motion motion = parse_quantity(o.choice("motion", "receptance",
                                                {"receptance", "mobility", "accelerance"}));
  auto fns = resolve(o, names, f);
  // Dataset names: the function names, prefixed with the quantity's own name when one is given.
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  auto q = std::make_unique<FrfQuantity>(f, std::move(fns), motion, o.spec().frequencies_rad_s,
                                         prefix);
  q->tolerance_ = o.spec().model.modes_tolerance;
  return q;
}

class FrfPeaks final : public Quantity {
 public:
  FrfPeaks(FrfOptions opt, const FunctionInfo* fn, Motion motion, std::size_t count, bool res,
           bool anti, const std::vector<double>& grid, const std::string& prefix)
      : opt_(opt), fn_(fn), motion_(motion), count_(count), grid_(grid) {
    nan_is_missing = true;
    const std::string u = function_unit(*fn_, motion_);
    const std::string base = prefix + fn_->name;
    if (res) {
      parts.push_back({base + "_resonance_omega", "rad/s",
                       std::string("resonance frequencies of |") + fn_->name + "|"});
      parts.push_back({base + "_resonance_peak", u, std::string("peak |") + fn_->name + "|"});
    }
    if (anti) {
      parts.push_back({base + "_antiresonance_omega", "rad/s",
                       std::string("antiresonance frequencies of |") + fn_->name + "|"});
      parts.push_back({base + "_antiresonance_min", u, std::string("minimum |") + fn_->name + "|"});
    }
    res_ = res;
    anti_ = anti;
    for (std::size_t k = 1; k <= count_; ++k) columns.push_back(std::to_string(k));
    unit = parts.front().unit;
    description = parts.front().description;
  }
  std::size_t size() const override { return count_ * parts.size(); }
  double flops_per_entry() const override {
    return 100.0 * opt_.modes * grid_.size() / static_cast<double>(size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<FrfCache>();
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t, std::size_t,
                  std::span<double> out) const override {
    auto& cache = static_cast<FrfCache&>(w);
    const FrfModel& model = cache.model(pt, opt_, tolerance_, grid_);
    cache.magnitude.resize(grid_.size());
    std::complex<double> v;
    const FunctionInfo* const fns[1] = {fn_};
    bool ok = true;
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      ok = evaluate_named(model, cache.ws(), grid_[i], fns, motion_, std::span(&v, 1)) && ok;
      cache.magnitude[i] = std::abs(v);
    }
    const std::size_t np = parts.size();
    std::fill(out.begin(), out.end(), std::numeric_limits<double>::quiet_NaN());
    std::size_t part = 0;
    for (const bool want_max : {true, false}) {
      if ((want_max && !res_) || (!want_max && !anti_)) continue;
      const auto ext = find_extrema(grid_, cache.magnitude, want_max, count_);
      for (std::size_t k = 0; k < ext.size(); ++k) {
        out[k * np + part] = ext[k].omega_rad_s;
        out[k * np + part + 1] = ext[k].magnitude;
      }
      part += 2;
    }
    return ok ? Status::ok : Status::singular;
  }

 private:
  FrfOptions opt_;
  const FunctionInfo* fn_;
  Motion motion_;
  std::size_t count_;
  bool res_ = true, anti_ = true;
  std::vector<double> grid_;

 public:
  double tolerance_ = 0.0;
};

std::unique_ptr<Quantity> build_frf_peaks(QuantityOptions& o) {
  const FrfOptions f = frf_options(o);
  const std::string name = o.text("function", "");
  if (name.empty()) o.fail("needs function = \"H22\" (any function of ringtire frf)");
  const Motion motion = parse_quantity(o.choice("motion", "receptance",
                                                {"receptance", "mobility", "accelerance"}));
  const auto fns = resolve(o, {name}, f);
  const int count = o.integer("count", 3, 1, 1000);
  const std::string which = o.choice("which", "both", {"both", "resonance", "antiresonance"});
  if (o.spec().frequencies_rad_s.size() < 3) o.fail("needs a frequency grid of at least 3 points");
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  auto q = std::make_unique<FrfPeaks>(f, fns.front(), motion, static_cast<std::size_t>(count),
                                      which != "antiresonance", which != "resonance",
                                      o.spec().frequencies_rad_s, prefix);
  q->tolerance_ = o.spec().model.modes_tolerance;
  return q;
}

}  // namespace

void add_frf_quantities(std::vector<QuantityKind>& registry) {
  registry.push_back({"frf", "transfer functions of ringtire frf on the frequency grid (complex)",
                      &build_frf});
  registry.push_back({"frf_peaks",
                      "resonance/antiresonance frequencies and magnitudes of one function",
                      &build_frf_peaks});
}

}  // namespace ringtire::sweeps
