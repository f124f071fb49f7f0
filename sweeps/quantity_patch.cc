// The finite contact patch of the direct solver (solver/include/ringtire/direct.h,
// docs/direct-solver.md) as a sweep quantity:
//   frf_patch  the patch functions per unit road displacement W (down, the sign of W in
//              Table 7.1) on the frequency grid, complex: free axle Z, X [m/m], Theta_r [rad/m];
//              fixed axle (x = z = 0) Fz, Fx [N/m], Theta_fixed [rad/m], as
//              `ringtire frf --solver direct --contact-patch PHI_F,PHI_R`
// Options: the patch as patch = "PHI_F,PHI_R" [deg], patch_cells = C (C grid cells centred on
// the contact point) or deflection = D0 [m] (the edges of each point's rolling-contact solution
// at that deflection, as --contact-patch auto), motion = receptance/mobility/accelerance, the tread
// as k2 / kt [N/m^2] (default the point's k2 for both, as the CLI) or total_tread_stiffness = k2 R
// L [N/m] over the patch length L, tangential_tread = tied/free, grid = M, functions = [...]
// (default all six). Needs the extensible ring and local damping, like the frf quantity with solver
// = "direct".
#include <cmath>
#include <complex>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <ringtire/direct.h>
#include <ringtire/frf_functions.h>
#include "sweeps/direct_options.h"
#include "sweeps/list_text.h"
#include <ringtire/sweep/quantity.h>

namespace ringtire::sweeps {
namespace {

constexpr double kPi = std::numbers::pi;
using Motion = ringtire::Quantity;  // receptance / mobility / accelerance
/// Frequencies of one work item: each costs two sparse factorizations (free and fixed axle).
constexpr std::size_t kPatchFrequencyBlock = 8;

/// A finite number, or NaN.
double number_or_nan(const std::string& item) {
  char* end = nullptr;
  const double v = std::strtod(item.c_str(), &end);
  if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) return NAN;
  return v;
}

/// A positive finite number option [unit], or NaN ("not given") when absent.
double positive(QuantityOptions& o, const std::string& key, const std::string& unit) {
  if (!o.has(key)) {
    o.text(key, "");  // listed among the valid keys of an error message
    return NAN;
  }
  const std::string item = o.text(key, "");
  const double v = number_or_nan(item);
  if (std::isnan(v)) o.fail(key + ": '" + item + "' is not a single number in " + unit);
  if (!(v > 0.0)) {
    o.fail(key + " = " + item + " " + unit + " is out of range: allowed (0, inf) " + unit);
  }
  return v;
}

/// How the patch is built per point (the tread may depend on the point's k2 and R).
struct PatchRecipe {
  int cells = 0;              ///< > 0: C grid cells centred on the contact point
  double phi_f_rad = 0.0;     ///< edges when cells == 0 [rad]
  double phi_r_rad = 0.0;
  double k2 = NAN;            ///< [N/m^2]; NaN: the point's k2
  double kt = NAN;            ///< [N/m^2]; NaN: the radial k2
  double total = NAN;         ///< k2 R L [N/m]; NaN: not given
  double d0_m = NAN;          ///< given: the edges of the rolling contact at this deflection [m]
  bool tied = true;

  ContactPatch build(const TireParams& p, int grid, double Omega_rad_s) const {
    ContactPatch c;
    double length_rad = 0.0;
    if (!std::isnan(d0_m)) {
      // the edges of the point's rolling-contact solution (Ch. 5), as --contact-patch auto
      const ContactPatch rolling = contact_patch_from_deflection(p, Omega_rad_s, d0_m);
      c.phi_f_rad = rolling.phi_f_rad;
      c.phi_r_rad = rolling.phi_r_rad;
      length_rad = c.phi_r_rad - c.phi_f_rad;
    } else if (cells > 0) {
      const double h = 2.0 * kPi / grid;
      c.phi_f_rad = -0.5 * cells * h;
      c.phi_r_rad = 0.5 * cells * h;
      length_rad = cells * h;
    } else {
      c.phi_f_rad = phi_f_rad;
      c.phi_r_rad = phi_r_rad;
      length_rad = phi_r_rad - phi_f_rad;
    }
    if (!std::isnan(total)) {
      // the total tread stiffness spread over the arc R L
      c.k2 = cells > 0 && std::isnan(d0_m) ? total / (p.R * cells * (2.0 * kPi / grid))
                                           : total / (p.R * length_rad);
      c.kt = c.k2;
    } else {
      c.k2 = std::isnan(k2) ? p.k2 : k2;
      c.kt = std::isnan(kt) ? c.k2 : kt;
    }
    c.tangential_tied = tied;
    return c;
  }
};

/// The patch model and workspace of the last point a thread evaluated.
class PatchCache final : public QuantityWorkspace {
 public:
  PatchWorkspace& ws(const PointContext& pt, const DirectOptions& base, const PatchRecipe& r) {
    if (!ws_ || point_ != pt.index) {
      const DirectOptions o = direct_options_at(base, *pt.point);
      ws_.reset();
      ws_ = std::make_unique<PatchWorkspace>(std::make_shared<const DirectModel>(
          pt.point->params, o, r.build(pt.point->params, o.grid, o.Omega_rad_s)));
      point_ = pt.index;
    }
    return *ws_;
  }

 private:
  std::size_t point_ = 0;
  std::unique_ptr<PatchWorkspace> ws_;
};

class PatchQuantity final : public Quantity {
 public:
  PatchQuantity(DirectOptions opt, PatchRecipe recipe, std::vector<const PatchFnInfo*> fns,
                Motion motion, const std::vector<double>& grid, const std::string& prefix,
                const std::string& patch_text)
      : opt_(opt), recipe_(recipe), fns_(std::move(fns)), motion_(motion), grid_(grid) {
    is_complex = true;
    on_frequency_grid = true;
    for (const auto* f : fns_) {
      need_free_ = need_free_ || f->free_axle;
      need_fixed_ = need_fixed_ || !f->free_axle;
      parts.push_back({prefix + f->name, patch_function_unit(*f, motion_),
                       std::string(f->meaning) + " (" + ringtire::to_string(motion_) +
                           ", finite patch " + patch_text +
                           ", extensible ring, direct solver M = " + std::to_string(opt_.grid) +
                           ")"});
    }
    unit = parts.front().unit;
    description = parts.front().description;
  }
  std::size_t size() const override { return grid_.size() * fns_.size(); }
  std::size_t block_size() const override { return kPatchFrequencyBlock * fns_.size(); }
  // Two of the three factorizations of the point-contact solver per frequency (about 100 M^2
  // flops for three, quantity_frf.cc), shared by the functions.
  double flops_per_entry() const override {
    const double M = opt_.grid;
    return 67.0 * M * M / static_cast<double>(fns_.size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<PatchCache>();
  }
  void validate(const PointParams& pt) const override {
    if (!std::isnan(recipe_.d0_m)) (void)recipe_.build(pt.params, opt_.grid, pt.Omega_rad_s);
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace& w, std::size_t begin,
                  std::size_t end, std::span<double> out) const override {
    PatchWorkspace& ws = static_cast<PatchCache&>(w).ws(pt, opt_, recipe_);
    const std::size_t nf = fns_.size();
    bool ok = true;
    for (std::size_t e = begin - begin % nf; e < end; e += nf) {
      const PatchPoint p = evaluate_patch(ws, grid_[e / nf]);
      // a singular system (e.g. the free tangential tread at omega = 0) leaves its functions NaN
      ok = ok && (!need_free_ || p.free_axle_status.ok()) &&
           (!need_fixed_ || p.fixed_axle_status.ok());
      for (std::size_t k = 0; k < nf; ++k) {
        if (e + k < begin || e + k >= end) continue;
        const std::complex<double> v = patch_value(p, *fns_[k], motion_);
        const std::size_t at = 2 * (e + k - begin);
        out[at] = v.real();
        out[at + 1] = v.imag();
        ok = ok && std::isfinite(v.real()) && std::isfinite(v.imag());
      }
    }
    return ok ? Status::ok : Status::singular;
  }

 private:
  DirectOptions opt_;
  PatchRecipe recipe_;
  std::vector<const PatchFnInfo*> fns_;
  Motion motion_;
  std::vector<double> grid_;
  bool need_free_ = false, need_fixed_ = false;
};

std::string valid_names() {
  std::string list;
  for (const auto& f : patch_functions()) list += (list.empty() ? "" : ", ") + std::string(f.name);
  return list;
}

std::unique_ptr<Quantity> build_frf_patch(QuantityOptions& o) {
  const DirectOptions d = direct_options(o, "the finite patch (a model of the direct solver)");

  PatchRecipe r;
  std::string patch_text;
  if (int(o.has("patch")) + int(o.has("patch_cells")) + int(o.has("deflection")) != 1) {
    o.fail(
        "give one of patch = \"PHI_F,PHI_R\" (edges in degrees, PHI_F <= 0 <= PHI_R), "
        "patch_cells = C (C grid cells centred on the contact point) and deflection = D0 "
        "(the edges of the rolling contact at tire deflection D0 [m], Ch. 5)");
  }
  if (o.has("deflection")) {
    r.d0_m = positive(o, "deflection", "m");
    patch_text = "of the rolling contact at d0 = " + o.text("deflection", "") + " m";
  } else if (o.has("patch")) {
    const std::string text = o.text("patch", "");
    const auto items = split_list(text);
    const double f = items.size() == 2 ? number_or_nan(items[0]) : NAN;
    const double b = items.size() == 2 ? number_or_nan(items[1]) : NAN;
    if (std::isnan(f) || std::isnan(b)) {
      o.fail("patch = \"" + text + "\" must be two angles \"PHI_F,PHI_R\" in degrees");
    }
    if (f > 0.0 || b < 0.0 || !(b > f) || b - f > 180.0) {
      o.fail("patch = \"" + text + "\" deg is out of range: need PHI_F <= 0 <= PHI_R, "
             "PHI_F < PHI_R and a patch of at most 180 deg");
    }
    r.phi_f_rad = f * kPi / 180.0;  // as ringtire frf --contact-patch
    r.phi_r_rad = b * kPi / 180.0;
    patch_text = items[0] + ".." + items[1] + " deg";
  } else {
    o.text("patch", "");
    o.text("deflection", "");
    r.cells = o.integer("patch_cells", 1, 1, d.grid / 2);
    patch_text = std::to_string(r.cells) + " grid cells";
  }
  r.k2 = positive(o, "k2", "N/m^2");
  r.kt = positive(o, "kt", "N/m^2");
  r.total = positive(o, "total_tread_stiffness", "N/m");
  if (!std::isnan(r.total) && (!std::isnan(r.k2) || !std::isnan(r.kt))) {
    o.fail("give either total_tread_stiffness (k2 R L [N/m], spread over the patch) or k2 / kt "
           "(per unit length [N/m^2]), not both");
  }
  r.tied = o.choice("tangential_tread", "tied", {"tied", "free"}) == "tied";
  if (!r.tied && !std::isnan(r.kt)) o.fail("kt applies to tangential_tread = \"tied\" only");
  patch_text += std::string(", tangential tread ") + (r.tied ? "tied" : "free");

  std::vector<const PatchFnInfo*> fns;
  if (o.has("function") && o.has("functions")) {
    o.fail("give either function = \"Fz\" or functions = [\"Z\", \"Fz\", ...], not both");
  }
  o.text("function", "");
  o.text("functions", "");
  if (o.has("function") || o.has("functions")) {
    const std::string key = o.has("function") ? "function" : "functions";
    for (const auto& n : split_list(o.text(key, ""))) {
      const PatchFnInfo* found = find_patch_function(n);
      if (!found) {
        o.fail("function '" + n + "' is not a finite-patch function; valid: " + valid_names());
      }
      fns.push_back(found);
    }
  } else {
    for (const auto& f : patch_functions()) fns.push_back(&f);
  }
  const Motion motion =
      parse_quantity(o.choice("motion", "receptance", {"receptance", "mobility", "accelerance"}));
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  return std::make_unique<PatchQuantity>(d, r, std::move(fns), motion, o.spec().frequencies_rad_s,
                                         prefix, patch_text);
}

}  // namespace

void add_patch_quantities(std::vector<QuantityKind>& registry) {
  registry.push_back({"frf_patch",
                      "finite contact patch of the direct solver: Z, X, Theta_r (free axle), Fz, "
                      "Fx, Theta_fixed (fixed axle) per road displacement W (complex)",
                      &build_frf_patch,
                      "ring, grid, patch, patch_cells, deflection, k2, kt, "
                      "total_tread_stiffness, tangential_tread, function, functions, motion"});
}

}  // namespace ringtire::sweeps
