// Transfer-function quantities (thesis Ch. 6 and 7) from solver/include/ringtire/transfer.h and
// synthesis.h:
//   frf        any named function of `ringtire frf` (free H.., Case I/II/III Ha1 .. Hg3, and
//              T11 .. T55 between two treadband points with points = "PHI,PHI0" [deg]) on the
//              frequency grid, complex; several functions of one model are evaluated together
//              (one n-series sum per frequency) and written as one dataset each
//              solver = "direct" (with grid = M) evaluates the same point-contact functions by
//              the finite-difference solver of solver/include/ringtire/direct.h instead (extensible
//              ring, local damping): the independent check, at a far higher cost per frequency
//   frf_derivatives
//              d F / d p of any function of `frf` (H, T, Case I/II/III, the determinants), either
//              ring, for each parameter of `wrt` (solver/include/ringtire/derivatives.h),
//              complex, on the frequency grid: one dataset per function and parameter
//   frf_peaks  resonances and antiresonances of one function over the grid, refined by parabolic
//              interpolation of log|H| (peaks.h), or with refine = "model" on the function itself
//              with their half-power damping ratio: frequency and magnitude of the first `count`
//              extrema
//   frf_band_rms
//              the RMS of |F| over a band [F1, F2] Hz, by adaptive quadrature on the model
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include <ringtire/frf_functions.h>
#include <ringtire/direct.h>
#include <ringtire/derivatives.h>
#include <ringtire/transfer.h>
#include "sweeps/peaks.h"
#include "sweeps/direct_options.h"
#include "sweeps/list_text.h"
#include <ringtire/sweep/quantity.h>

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
  f.ring_damping_s = m.ring_damping_s;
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
  try {
    f.validate();  // e.g. damping = "local" with the in-extensible ring
  } catch (const InputError& e) {
    o.fail(e.what());
  }
  return f;
}

/// The model of a point, built once per point and chunk by Quantity::prepare and read by every
/// block of the point, whichever thread evaluates it.
struct FrfPointState final : PointState {
  FrfPointState(const TireParams& params, const FrfOptions& options) : model(params, options) {}
  FrfModel model;
};

/// tolerance > 0: N from choose_modes over the whole grid (so every block of the point gets the
/// same N).
std::unique_ptr<PointState> prepare_model(const PointContext& pt, const FrfOptions& base,
                                          double tolerance, std::span<const double> grid) {
  FrfOptions o = base;
  o.Omega_rad_s = pt.point->Omega_rad_s;
  if (tolerance > 0.0) o.modes = choose_modes(pt.point->params, o, grid, tolerance);
  return std::make_unique<FrfPointState>(pt.point->params, o);
}

const FrfModel& model_of(const PointContext& pt) {
  return static_cast<const FrfPointState&>(*pt.state).model;
}

/// A thread's scratch for the models it evaluates.
class FrfCache final : public QuantityWorkspace {
 public:
  FrfBlockWorkspace& ws(const FrfModel& model) {
    if (model_ != &model) {
      ws_ = std::make_unique<FrfBlockWorkspace>(model);
      model_ = &model;
    }
    return *ws_;
  }
  std::vector<std::complex<double>> values;
  std::vector<double> magnitude;

 private:
  const FrfModel* model_ = nullptr;
  std::unique_ptr<FrfBlockWorkspace> ws_;
};

std::vector<const FunctionInfo*> resolve(QuantityOptions& o, const std::vector<std::string>& names,
                                         const FrfOptions& f) {
  try {
    return resolve_functions(names, f);
  } catch (const InputError& e) {
    o.fail(e.what());
  }
}

/// The names of `function = "H22"` or `functions = [...]` (exactly one of them).
std::vector<std::string> function_names(QuantityOptions& o) {
  if (o.has("function") == o.has("functions")) {
    o.fail("give either function = \"H22\" or functions = [\"H11\", \"H22\", ...]");
  }
  return split_list(o.has("function") ? o.text("function", "") : o.text("functions", ""));
}

/// `motion` = receptance (default), mobility or accelerance.
Motion motion_of(QuantityOptions& o) {
  return parse_quantity(
      o.choice("motion", "receptance", {"receptance", "mobility", "accelerance"}));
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
  std::unique_ptr<PointState> prepare(const PointContext& pt) const override {
    return prepare_model(pt, opt_, tolerance_, grid_);
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t begin,
                  std::size_t end, std::span<double> out) const override {
    auto& cache = static_cast<FrfCache&>(w);
    const FrfModel& model = model_of(pt);
    const std::size_t nf = fns_.size();
    // std::complex<double> is layout-compatible with double[2] ([complex.numbers]).
    auto* values = reinterpret_cast<std::complex<double>*>(out.data());
    const std::span<const double> omega(grid_.data() + begin / nf, (end - begin) / nf);
    const bool ok = evaluate_named_block(model, cache.ws(model), omega, fns_, motion_,
                                         std::span<std::complex<double>>(values, end - begin));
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

// ---- solver = "direct": the finite-difference solver of solver/include/ringtire/direct.h --------------------------

/// Frequencies of one direct work item: each costs three sparse factorizations, so blocks are
/// small enough to spread one point over the threads.
constexpr std::size_t kDirectFrequencyBlock = 8;

/// The direct model and workspace of the last point a thread evaluated.
class DirectCache final : public QuantityWorkspace {
 public:
  DirectWorkspace& ws(const PointContext& pt, const DirectOptions& base) {
    if (!ws_ || point_ != pt.index) {
      ws_.reset();
      ws_ = std::make_unique<DirectWorkspace>(std::make_shared<const DirectModel>(
          pt.point->params, direct_options_at(base, *pt.point)));
      point_ = pt.index;
    }
    return *ws_;
  }

 private:
  std::size_t point_ = 0;
  std::unique_ptr<DirectWorkspace> ws_;
};

class DirectFrfQuantity final : public Quantity {
 public:
  DirectFrfQuantity(DirectOptions opt, std::vector<const FunctionInfo*> fns, Motion motion,
                    const std::vector<double>& grid, const std::string& prefix)
      : opt_(opt), fns_(std::move(fns)), motion_(motion), grid_(grid) {
    is_complex = true;
    on_frequency_grid = true;
    for (const auto* f : fns_) {
      if (f->kind == FunctionKind::free_h) sel_.free = true;
      const auto c = static_cast<CaseFunction>(f->row);
      if (f->kind == FunctionKind::case_fn) {
        if (c == CaseFunction::Hb1 || c == CaseFunction::Hb2 || c == CaseFunction::Hb3) {
          sel_.case2 = true;
        } else {
          sel_.contact = true;
        }
      }
      parts.push_back({prefix + f->name, function_unit(*f, motion_),
                       std::string(f->meaning) + " (" + ringtire::to_string(motion_) +
                           ", extensible ring, direct solver M = " + std::to_string(opt_.grid) +
                           ")"});
    }
    unit = parts.front().unit;
    description = parts.front().description;
  }
  std::size_t size() const override { return grid_.size() * fns_.size(); }
  std::size_t block_size() const override { return kDirectFrequencyBlock * fns_.size(); }
  // Per frequency about 100 M^2 flops for the factorizations (bench/direct_bench: 13 ms at
  // M = 360, 0.24 s at M = 1440), shared by the functions.
  double flops_per_entry() const override {
    const double M = opt_.grid;
    return 100.0 * M * M / static_cast<double>(fns_.size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<DirectCache>();
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t begin,
                  std::size_t end, std::span<double> out) const override {
    auto& cache = static_cast<DirectCache&>(w);
    DirectWorkspace& ws = cache.ws(pt, opt_);
    const std::size_t nf = fns_.size();
    bool ok = true;
    for (std::size_t e = begin; e < end; e += nf) {
      const double omega = grid_[e / nf];
      const DirectPoint p = evaluate_point_contact(ws, omega, sel_);
      // a singular group (an undamped pole on the grid) leaves its functions NaN
      ok = ok && (!sel_.free || p.free_status.ok()) && (!sel_.contact || p.contact_status.ok()) &&
           (!sel_.case2 || p.case2_status.ok());
      for (std::size_t k = 0; k < nf && e + k < end; ++k) {
        const auto v = apply_quantity(*fns_[k], motion_, omega, direct_function(p, fns_[k]->name));
        const std::size_t at = 2 * (e - begin + k);
        out[at] = v.real();
        out[at + 1] = v.imag();
        ok = ok && std::isfinite(v.real()) && std::isfinite(v.imag());
      }
    }
    return ok ? Status::ok : Status::singular;
  }

 private:
  DirectOptions opt_;
  DirectSelection sel_{false, false, false};
  std::vector<const FunctionInfo*> fns_;
  Motion motion_;
  std::vector<double> grid_;
};

std::unique_ptr<Quantity> build_frf_direct(QuantityOptions& o, const std::vector<std::string>& names,
                                           Motion motion) {
  const DirectOptions d = direct_options(o, "solver = \"direct\"");
  if (o.has("points")) o.fail("points applies to solver = \"modal\" only");
  const std::vector<std::string> valid = direct_function_names();
  std::vector<const FunctionInfo*> fns;
  for (const auto& n : names) {
    if (std::find(valid.begin(), valid.end(), n) == valid.end()) {
      std::string list;
      for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
      o.fail("function '" + n + "' is not available with solver = \"direct\"; valid: " + list);
    }
    fns.push_back(find_function(n));
  }
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  return std::make_unique<DirectFrfQuantity>(d, std::move(fns), motion, o.spec().frequencies_rad_s,
                                             prefix);
}

std::unique_ptr<Quantity> build_frf(QuantityOptions& o) {
  const std::string solver = o.choice("solver", "modal", {"modal", "direct"});
  const FrfOptions f = solver == "direct" ? FrfOptions{} : frf_options(o);
  std::vector<std::string> names;
  names = function_names(o);
  const Motion motion = motion_of(o);
  if (solver == "direct") return build_frf_direct(o, names, motion);
  if (o.has("grid")) o.fail("grid (number of grid points M) applies to solver = \"direct\" only");
  auto fns = resolve(o, names, f);
  // Dataset names: the function names, prefixed with the quantity's own name when one is given.
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  auto q = std::make_unique<FrfQuantity>(f, std::move(fns), motion, o.spec().frequencies_rad_s,
                                         prefix);
  q->tolerance_ = o.spec().model.modes_tolerance;
  return q;
}

// ---- frf_derivatives: forward-mode d T / d p ---------------------------------------------------

/// The derivative model of a point, built once per point and chunk.
struct DerivativePointState final : PointState {
  explicit DerivativePointState(TransferDerivativeModel m) : model(std::move(m)) {}
  TransferDerivativeModel model;
};

/// Part f * wrt.size() + k is d(function f)/d(wrt[k]); entry e is frequency e / parts of part
/// e % parts.
class FrfDerivatives final : public Quantity {
 public:
  FrfDerivatives(FrfOptions opt, std::vector<const FunctionInfo*> fns, Motion motion,
                 std::vector<std::string> wrt, const std::vector<double>& grid,
                 const std::string& prefix)
      : opt_(opt), fns_(std::move(fns)), motion_(motion), wrt_(std::move(wrt)), grid_(grid) {
    is_complex = true;
    on_frequency_grid = true;
    for (const auto* f : fns_) {
      for (const auto& key : wrt_) {
        // appended piece by piece: "(" + std::string&& trips GCC 12's -Wrestrict
        std::string u = "(";
        u += function_unit(*f, motion_);
        u += ")/(";
        u += derivative_key_unit(key);
        u += ")";
        parts.push_back({prefix + "d" + f->name + "_d" + key, u,
                         std::string("d/d") + key + " of " + f->meaning + " (" +
                             ringtire::to_string(motion_) + ", " + ringtire::to_string(opt_.ring) +
                             " ring, N = " + std::to_string(opt_.modes) + ")"});
      }
    }
    unit = parts.front().unit;
    description = parts.front().description;
  }
  std::size_t size() const override { return grid_.size() * parts.size(); }
  std::size_t block_size() const override { return kFrequencyBlock * parts.size(); }
  // per frequency and parameter the n-series in complex duals, about 300 flops per order
  double flops_per_entry() const override {
    return 300.0 * opt_.modes / static_cast<double>(fns_.size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoDerivativeWorkspace>();
  }
  std::unique_ptr<PointState> prepare(const PointContext& pt) const override {
    FrfOptions o = opt_;
    o.Omega_rad_s = pt.point->Omega_rad_s;
    if (tolerance_ > 0.0) o.modes = choose_modes(pt.point->params, o, grid_, tolerance_);
    return std::make_unique<DerivativePointState>(
        TransferDerivativeModel(pt.point->params, o, wrt_));
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    const auto& model = static_cast<const DerivativePointState&>(*pt.state).model;
    const std::size_t np = parts.size();
    const std::size_t nk = wrt_.size();
    bool ok = true;
    std::size_t cached = grid_.size();
    TransferDerivative d;
    for (std::size_t e = begin; e < end; ++e) {
      const std::size_t i = e / np;
      if (i != cached) {
        d = model.evaluate(grid_[i]);
        cached = i;
        ok = ok && d.finite;
      }
      const std::size_t part = e % np;
      const FunctionInfo& f = *fns_[part / nk];
      const cdouble dv = function_derivative(f, d.T, d.dT[part % nk]);
      // the motion factor (j omega, -omega^2) does not depend on the parameters
      const cdouble v = apply_quantity(f, motion_, grid_[i], dv);
      ok = ok && std::isfinite(v.real()) && std::isfinite(v.imag());
      out[2 * (e - begin)] = v.real();
      out[2 * (e - begin) + 1] = v.imag();
    }
    return ok ? Status::ok : Status::singular;
  }

 private:
  class NoDerivativeWorkspace final : public QuantityWorkspace {};
  FrfOptions opt_;
  std::vector<const FunctionInfo*> fns_;
  Motion motion_;
  std::vector<std::string> wrt_;
  std::vector<double> grid_;

 public:
  double tolerance_ = 0.0;
};

std::unique_ptr<Quantity> build_frf_derivatives(QuantityOptions& o) {
  const FrfOptions f = frf_options(o);
  const auto names = function_names(o);
  const Motion motion = motion_of(o);
  auto fns = resolve(o, names, f);
  if (!o.has("wrt"))
    o.fail("needs wrt = [\"EI\", \"kw\", ...] (the parameters to differentiate by)");
  const std::vector<std::string> wrt = split_list(o.text("wrt", ""));
  try {
    check_derivative_keys(wrt, transfer_derivative_keys(), "transfer-function derivatives");
  } catch (const InputError& e) {
    o.fail(e.what());
  }
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  auto q = std::make_unique<FrfDerivatives>(f, std::move(fns), motion, wrt,
                                            o.spec().frequencies_rad_s, prefix);
  q->tolerance_ = o.spec().model.modes_tolerance;
  return q;
}

/// |F(omega)| of one function of a model at any frequency (the scalar path of evaluate_named).
MagnitudeFn magnitude_of(const FrfModel& model, FrfWorkspace& ws, const FunctionInfo* fn,
                         Motion motion) {
  return [&model, &ws, fn, motion](double w) {
    cdouble v;
    const FunctionInfo* const fns[1] = {fn};
    evaluate_named(model, ws, w, fns, motion, std::span<cdouble>(&v, 1));
    return std::abs(v);
  };
}

class FrfPeaks final : public Quantity {
 public:
  FrfPeaks(FrfOptions opt, const FunctionInfo* fn, Motion motion, std::size_t count, bool res,
           bool anti, bool refine_on_model, const std::vector<double>& grid,
           const std::string& prefix)
      : opt_(opt),
        fn_(fn),
        motion_(motion),
        count_(count),
        refine_on_model_(refine_on_model),
        grid_(grid) {
    nan_is_missing = true;
    const std::string u = function_unit(*fn_, motion_);
    const std::string base = prefix + fn_->name;
    const std::string how = refine_on_model_ ? " (refined on the model)" : "";
    for (const bool want_max : {true, false}) {
      if ((want_max && !res) || (!want_max && !anti)) continue;
      const std::string kind = want_max ? "resonance" : "antiresonance";
      parts.push_back({base + "_" + kind + "_omega", "rad/s",
                       kind + " frequencies of |" + fn_->name + "|" + how});
      parts.push_back({base + "_" + kind + (want_max ? "_peak" : "_min"), u,
                       std::string(want_max ? "peak |" : "minimum |") + fn_->name + "|" + how});
      if (refine_on_model_) {
        parts.push_back(
            {base + "_" + kind + "_hz", "Hz", kind + " frequencies of |" + fn_->name + "|" + how});
        parts.push_back({base + "_" + kind + "_damping", "1",
                         "half-power damping ratio (w_upper - w_lower) / (2 w) of the " + kind +
                             " of |" + fn_->name + "|" +
                             (want_max ? " (|F| = peak / sqrt 2)" : " (|F| = sqrt 2 min)")});
      }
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
  std::unique_ptr<PointState> prepare(const PointContext& pt) const override {
    return prepare_model(pt, opt_, tolerance_, grid_);
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t, std::size_t,
                  std::span<double> out) const override {
    auto& cache = static_cast<FrfCache&>(w);
    const FrfModel& model = model_of(pt);
    cache.magnitude.resize(grid_.size());
    cache.values.resize(grid_.size());
    const FunctionInfo* const fns[1] = {fn_};
    FrfBlockWorkspace& ws = cache.ws(model);
    const bool ok = evaluate_named_block(model, ws, grid_, fns, motion_, cache.values);
    for (std::size_t i = 0; i < grid_.size(); ++i) cache.magnitude[i] = std::abs(cache.values[i]);
    const std::size_t np = parts.size();
    std::fill(out.begin(), out.end(), std::numeric_limits<double>::quiet_NaN());
    std::size_t part = 0;
    for (const bool want_max : {true, false}) {
      if ((want_max && !res_) || (!want_max && !anti_)) continue;
      if (refine_on_model_) {
        const MagnitudeFn f = magnitude_of(model, ws.scalar, fn_, motion_);
        const auto idx = extremum_indices(cache.magnitude, want_max, count_);
        for (std::size_t k = 0; k < idx.size(); ++k) {
          const RefinedExtremum e = refine_extremum(f, grid_, cache.magnitude, idx[k], want_max);
          out[k * np + part] = e.omega_rad_s;
          out[k * np + part + 1] = e.magnitude;
          out[k * np + part + 2] = e.omega_rad_s / (2.0 * std::numbers::pi);
          out[k * np + part + 3] = e.damping_ratio;
        }
        part += 4;
        continue;
      }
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
  bool refine_on_model_ = false;
  std::vector<double> grid_;

 public:
  double tolerance_ = 0.0;
};

std::unique_ptr<Quantity> build_frf_peaks(QuantityOptions& o) {
  const FrfOptions f = frf_options(o);
  const std::string name = o.text("function", "");
  if (name.empty()) o.fail("needs function = \"H22\" (any function of ringtire frf)");
  const Motion motion = motion_of(o);
  const auto fns = resolve(o, {name}, f);
  const int count = o.integer("count", 3, 1, 1000);
  const std::string which = o.choice("which", "both", {"both", "resonance", "antiresonance"});
  const std::string refine = o.choice("refine", "grid", {"grid", "model"});
  if (o.spec().frequencies_rad_s.size() < 3) o.fail("needs a frequency grid of at least 3 points");
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  auto q = std::make_unique<FrfPeaks>(f, fns.front(), motion, static_cast<std::size_t>(count),
                                      which != "antiresonance", which != "resonance",
                                      refine == "model", o.spec().frequencies_rad_s, prefix);
  q->tolerance_ = o.spec().model.modes_tolerance;
  return q;
}

// ---- frf_band_rms ------------------------------------------------------------------------------

/// Relative accuracy of the band integral of |F|^2 (adaptive Simpson).
constexpr double kBandRmsRelTol = 1e-9;
/// Equal panels the band is first split into, so that no resonance narrower than the band / 256
/// is stepped over before the adaptive refinement sees it.
constexpr int kBandRmsPanels = 256;

class FrfBandRms final : public Quantity {
 public:
  FrfBandRms(FrfOptions opt, std::vector<const FunctionInfo*> fns, Motion motion, double f1_hz,
             double f2_hz, const std::string& prefix)
      : opt_(opt), fns_(std::move(fns)), motion_(motion), f1_hz_(f1_hz), f2_hz_(f2_hz) {
    char band[96];
    std::snprintf(band, sizeof band, "%.6g .. %.6g Hz", f1_hz, f2_hz);
    for (const auto* f : fns_) {
      parts.push_back({prefix + f->name + "_band_rms", function_unit(*f, motion_),
                       std::string("RMS of |") + f->name + "| over " + band + " (" +
                           ringtire::to_string(motion_) + ")"});
    }
    columns = {std::string("band=") + band};
    unit = parts.front().unit;
    description = parts.front().description;
    // the grid on which choose_modes checks the series when [model] modes_tolerance is set
    for (int k = 0; k <= 64; ++k) {
      check_grid_.push_back(2.0 * std::numbers::pi * (f1_hz + (f2_hz - f1_hz) * k / 64.0));
    }
  }
  std::size_t size() const override { return fns_.size(); }
  double flops_per_entry() const override { return 100.0 * opt_.modes * 4.0 * kBandRmsPanels; }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<FrfCache>();
  }
  std::unique_ptr<PointState> prepare(const PointContext& pt) const override {
    return prepare_model(pt, opt_, tolerance_, check_grid_);
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    auto& cache = static_cast<FrfCache&>(w);
    const FrfModel& model = model_of(pt);
    FrfBlockWorkspace& ws = cache.ws(model);
    bool ok = true;
    const double w1 = 2.0 * std::numbers::pi * f1_hz_, w2 = 2.0 * std::numbers::pi * f2_hz_;
    for (std::size_t e = begin; e < end; ++e) {
      // the mean over the band in Hz equals the mean over it in rad/s
      const double v = band_rms(magnitude_of(model, ws.scalar, fns_[e], motion_), w1, w2,
                                kBandRmsRelTol, kBandRmsPanels);
      out[e - begin] = v;
      ok = ok && std::isfinite(v);
    }
    return ok ? Status::ok : Status::singular;
  }

 private:
  FrfOptions opt_;
  std::vector<const FunctionInfo*> fns_;
  Motion motion_;
  double f1_hz_, f2_hz_;
  std::vector<double> check_grid_;

 public:
  double tolerance_ = 0.0;
};

std::unique_ptr<Quantity> build_frf_band_rms(QuantityOptions& o) {
  const FrfOptions f = frf_options(o);
  const auto names = function_names(o);
  const Motion motion = motion_of(o);
  auto fns = resolve(o, names, f);
  if (!o.has("band")) o.fail("needs band = [F1, F2] (the band's edges in Hz)");
  const std::string text = o.text("band", "");
  const auto edges = split_list(text);
  double f1 = NAN, f2 = NAN;
  if (edges.size() == 2) {
    try {
      std::size_t used = 0;
      f1 = std::stod(edges[0], &used);
      if (used != edges[0].size()) f1 = NAN;
      f2 = std::stod(edges[1], &used);
      if (used != edges[1].size()) f2 = NAN;
    } catch (const std::exception&) {
      f1 = NAN;
    }
  }
  if (!std::isfinite(f1) || !std::isfinite(f2) || !(f1 >= 0.0) || !(f2 > f1) || f2 > 1e6) {
    o.fail("band = [" + text +
           "] must be two frequencies F1 < F2 in Hz, allowed 0 <= F1 < F2 <= "
           "1e6 Hz");
  }
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  auto q = std::make_unique<FrfBandRms>(f, std::move(fns), motion, f1, f2, prefix);
  q->tolerance_ = o.spec().model.modes_tolerance;
  return q;
}

}  // namespace

DirectOptions direct_options(QuantityOptions& o, const std::string& what) {
  const ModelSpec& m = o.spec().model;
  if (o.choice("ring", to_string(m.ring), {"inextensible", "extensible"}) != "extensible") {
    o.fail(what + " discretizes the extensible ring (finite EA): set ring = \"extensible\" (in "
           "[model] or in the quantity)");
  }
  if (m.damping != "local") {
    o.fail(what + " needs [model] damping = \"local\" (dashpots local in space; the thesis and "
           "relative models act per order n and have no spatial counterpart), got '" +
           m.damping + "'; lambda = 0 gives the undamped system");
  }
  DirectOptions d;
  d.grid = o.integer("grid", DirectOptions{}.grid, kDirectGridMin, kDirectGridMax);
  d.pressure = m.pressure;
  d.damping.beta = m.ring_damping_s;
  return d;
}

DirectOptions direct_options_at(const DirectOptions& base, const PointParams& point) {
  DirectOptions o = base;
  o.Omega_rad_s = point.Omega_rad_s;
  o.damping = relative_damping(point.params);  // the local dashpots of the point's lambda
  o.damping.beta = base.damping.beta;          // and the ring's own, [model] ring_damping
  return o;
}

void add_frf_quantities(std::vector<QuantityKind>& registry) {
  registry.push_back({"frf", "transfer functions of ringtire frf on the frequency grid (complex)",
                      &build_frf, "solver, ring, points, function, functions, motion, grid"});
  registry.push_back({"frf_derivatives",
                      "d F / d p of transfer functions on the frequency grid (complex)",
                      &build_frf_derivatives, "ring, points, function, functions, motion, wrt"});
  registry.push_back({"frf_peaks",
                      "resonance/antiresonance frequencies and magnitudes of one function",
                      &build_frf_peaks, "ring, points, function, motion, count, which, refine"});
  registry.push_back({"frf_band_rms", "RMS of |F| over a frequency band [F1, F2] Hz",
                      &build_frf_band_rms, "ring, points, function, functions, motion, band"});
}

}  // namespace ringtire::sweeps
