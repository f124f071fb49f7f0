// Rolling-contact quantities (thesis Ch. 5) from solver/include/ringtire/contact.h:
//   contact  for each given deflection d0 (Eq. 5.13) or vertical load Fz (Eq. 5.16a): the contact
//            angles phi_f, phi_r, the axle forces Fz, Fx (Eqs. 5.16a,b), the deflection d0 and the
//            contact length; one dataset per result, one column per d0 or Fz value; with
//            diagnostics = true also the tread check (5.14) and the iteration counts and residuals
//            of Section 5.5; a failed solution or a warning of the solver is a note of the point
//   contact_profile     for one d0 or Fz and a list of mode counts N: q(phi) [N/m], w(phi),
//            v(phi) [m] (Eqs. 5.2, 5.10, 5.7) on a grid of angles phi, and the grid itself in
//            degrees; one column per (N, phi), N slowest
//   contact_amplitudes  the concentrated-load response per order n = 0..N (Eqs. 5.7-5.9):
//            |A_n|, A'_n [m^2/N] and the phase lag gamma_n [rad]; one column per n
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <ringtire/contact.h>
#include <ringtire/sweep/quantity.h>

namespace ringtire::sweeps {
namespace {

class NoWorkspace final : public QuantityWorkspace {};

/// d0 has no bound of its own here: 0 < d0 < R + tau is checked on the design's extreme points
/// (validate_contact_input), with the tire of each point.
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> parse_values(QuantityOptions& o, const std::string& key, double lo, double hi,
                                 const std::string& unit) {
  const std::string text = o.text(key, "");
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t c = text.find(',', start);
    const std::string item = text.substr(start, c == std::string::npos ? std::string::npos : c - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) {
      o.fail(key + ": '" + item + "' is not a number in " + unit);
    }
    if (!(v > lo) || v > hi) {
      char range[96];
      std::snprintf(range, sizeof range, "(%g, %g] %s", lo, hi, unit.c_str());
      o.fail(key + " = " + item + " " + unit + " is out of range: allowed " + range);
    }
    out.push_back(v);
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

/// One number of a quantity option in [lo, hi] (unit for the message).
double parse_number(QuantityOptions& o, const std::string& key, double fallback, double lo,
                    double hi, const std::string& unit) {
  if (!o.has(key)) {
    o.text(key, "");
    return fallback;
  }
  const std::string item = o.text(key, "");
  char* end = nullptr;
  const double v = std::strtod(item.c_str(), &end);
  if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) {
    o.fail(key + ": '" + item + "' is not a single number in " + unit);
  }
  if (v < lo || v > hi) {
    o.fail(key + " = " + item + " " + unit + " is out of range: allowed [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "] " + unit);
  }
  return v;
}

class Contact final : public Quantity {
 public:
  Contact(ContactOptions opt, std::vector<double> inputs, bool by_load, bool diagnostics,
          const std::string& prefix)
      : opt_(opt), inputs_(std::move(inputs)), by_load_(by_load), diagnostics_(diagnostics) {
    const std::string given = by_load_ ? "given Fz" : "given d0";
    parts = {{prefix + "phi_f", "rad", "front contact angle (" + given + ")"},
             {prefix + "phi_r", "rad", "rear contact angle (" + given + ")"},
             {prefix + "Fz", "N", "vertical axle force, Eq. (5.16a)"},
             {prefix + "Fx", "N", "longitudinal axle force, Eq. (5.16b)"},
             {prefix + "d0", "m", "tire deflection, Eq. (5.13)"},
             {prefix + "contact_length", "m", "contact length"}};
    if (diagnostics_) {
      const std::string residual_unit = by_load_ ? "N" : "m";
      parts.push_back({prefix + "kappa_max", "m", "largest tread compression, constraint (5.14)"});
      parts.push_back({prefix + "tread_ok", "1", "1 when constraint (5.14) holds, else 0"});
      parts.push_back({prefix + "rear_iterations", "1", "secant iterations for phi_r"});
      parts.push_back(
          {prefix + "rear_residual", residual_unit, "final residual of phi_r (" + given + ")"});
      parts.push_back(
          {prefix + "front_iterations", "1", "false-position iterations for phi_f (last)"});
      parts.push_back({prefix + "front_iterations_total", "1",
                       "false-position iterations for phi_f (all phi_r iterates)"});
      parts.push_back(
          {prefix + "front_residual", "m", "tread compression at the front edge, Eq. (5.15)"});
    }
    unit = "rad";
    description = "rolling contact with a flat road (Ch. 5)";
    for (double v : inputs_) {
      char buf[48];
      std::snprintf(buf, sizeof buf, by_load_ ? "Fz=%g N" : "d0=%g m", v);
      columns.push_back(buf);
    }
  }
  std::size_t size() const override { return inputs_.size() * parts.size(); }
  std::size_t block_size() const override { return parts.size(); }  // one input value per item
  // About 100 solutions of the 2N x 2N system (5.12) per contact problem.
  double flops_per_entry() const override {
    const double n2 = 2.0 * opt_.n_modes;
    return 100.0 * (2.0 / 3.0) * n2 * n2 * n2 / static_cast<double>(parts.size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }
  void validate(const PointParams& pt) const override {
    ContactOptions o = opt_;
    o.Omega_rad_s = pt.Omega_rad_s;
    for (double input : inputs_) validate_contact_input(pt.params, o, by_load_, input);
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    ContactOptions o = opt_;
    o.Omega_rad_s = pt.point->Omega_rad_s;
    Status status = Status::ok;
    for (std::size_t e = begin; e < end; e += parts.size()) {
      const double input = inputs_[e / parts.size()];
      const ContactSolution s = by_load_ ? solve_contact_load(pt.point->params, o, input)
                                         : solve_contact_deflection(pt.point->params, o, input);
      double* row = out.data() + (e - begin);
      if (s.status != ContactStatus::converged) {
        status = Status::failed;
        std::fill(row, row + parts.size(), std::numeric_limits<double>::quiet_NaN());
        if (pt.notes) {
          pt.notes->push_back("failed (" + std::string(to_string(s.status)) + "): " + s.message);
        }
        continue;
      }
      if (pt.notes) {
        for (const auto& w : s.warnings) pt.notes->push_back("warning: " + w);
      }
      row[0] = s.phi_f_rad;
      row[1] = s.phi_r_rad;
      row[2] = s.Fz_N;
      row[3] = s.Fx_N;
      row[4] = s.d0_m;
      row[5] = s.contact_length_m;
      if (diagnostics_) {
        row[6] = s.tread.kappa_max_m;
        row[7] = s.tread.ok ? 1.0 : 0.0;
        row[8] = s.rear.iterations;
        row[9] = s.rear.residual;
        row[10] = s.front.iterations;
        row[11] = s.front_iterations_total;
        row[12] = s.front.residual;
      }
    }
    return status;
  }

 private:
  ContactOptions opt_;
  std::vector<double> inputs_;
  bool by_load_;
  bool diagnostics_;
};

std::unique_ptr<Quantity> build_contact(QuantityOptions& o) {
  ContactOptions opt;
  opt.pressure = o.spec().model.pressure;
  opt.n_modes = o.integer("modes", std::min(o.spec().model.modes, 500), 2, 500);
  if (o.has("d0") == o.has("Fz")) o.fail("give either d0 = [...] (deflections, m) or Fz = [...] (loads, N)");
  const bool by_load = o.has("Fz");
  const auto inputs = by_load ? parse_values(o, "Fz", 0.0, kMaxContactLoad_N, "N")
                              : parse_values(o, "d0", 0.0, kInf, "m");
  const bool diagnostics = o.choice("diagnostics", "false", {"false", "true"}) == "true";
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  return std::make_unique<Contact>(opt, inputs, by_load, diagnostics, prefix);
}

constexpr double kDeg = 180.0 / std::numbers::pi;  // degrees per radian

ContactSolution solve_given(const TireParams& p, const ContactOptions& o, bool by_load,
                            double input) {
  return by_load ? solve_contact_load(p, o, input) : solve_contact_deflection(p, o, input);
}

/// The angle grid of a profile: `points` equally spaced angles [deg], both ends included, from
/// `from` to `to`, or (span = patch) over the union of the contact patches of all N at the point,
/// widened by `margin` on both sides.
struct ProfileGrid {
  bool patch = false;
  bool circle = false;  ///< span = "circle": `points` angles on [-180, 180), as ringtire contact
                        ///< --profile (contact_profile(s, points)); coordinates in rad
  double from_deg = -180.0;  ///< [deg]
  double to_deg = 180.0;     ///< [deg]
  double margin_deg = 1.0;   ///< [deg]
  int points = 361;
};

class ContactProfileQuantity final : public Quantity {
 public:
  ContactProfileQuantity(ContactOptions opt, std::vector<int> modes, bool by_load, double input,
                         ProfileGrid grid, const std::string& prefix)
      : opt_(opt), modes_(std::move(modes)), by_load_(by_load), input_(input), grid_(grid) {
    char buf[48];
    std::snprintf(buf, sizeof buf, by_load_ ? " (given Fz = %g N)" : " (given d0 = %g m)", input_);
    const std::string given = buf;
    parts = {{prefix + "q", "N/m", "contact pressure q(phi), Eq. (5.2)" + given},
             {prefix + "w", "m", "radial ring displacement w(phi), Eq. (5.10)" + given},
             {prefix + "v", "m", "tangential ring displacement v(phi), Eq. (5.7)" + given},
             {prefix + "phi", "deg", "angle phi of the entry, front < 0 < rear"}};
    unit = "N/m";
    description = "contact pressure and ring displacements around the ring (Ch. 5)";
    for (int N : modes_) {
      for (int i = 0; i < grid_.points; ++i) {
        char buf[64];
        if (grid_.patch) {
          std::snprintf(buf, sizeof buf, "N=%d i=%d", N, i);
        } else if (grid_.circle) {
          std::snprintf(buf, sizeof buf, "N=%d i=%d phi=%.6g deg", N, i,
                        circle_angle_rad(i) * kDeg);
          coordinates.push_back(circle_angle_rad(i));
        } else {
          // the index keeps labels distinct where a CSV header drops the sign
          std::snprintf(buf, sizeof buf, "N=%d i=%d phi=%.6g deg", N, i, fixed_angle_deg(i));
        }
        columns.push_back(buf);
      }
    }
  }
  std::size_t size() const override { return modes_.size() * per_order(); }
  // One block per N on a fixed grid; the patch grid needs every N's solution, so one block.
  std::size_t block_size() const override { return grid_.patch ? size() : per_order(); }
  double flops_per_entry() const override {
    double total = 0.0;
    for (int N : modes_) {
      const double n2 = 2.0 * N;
      total += 100.0 * (2.0 / 3.0) * n2 * n2 * n2 + 3.0 * 30.0 * N * grid_.points;
    }
    return total / static_cast<double>(size());
  }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }
  void validate(const PointParams& pt) const override {
    ContactOptions o = opt_;
    o.Omega_rad_s = pt.Omega_rad_s;
    for (int N : modes_) {
      o.n_modes = N;
      validate_contact_input(pt.params, o, by_load_, input_);
    }
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    ContactOptions o = opt_;
    o.Omega_rad_s = pt.point->Omega_rad_s;
    const std::size_t first = begin / per_order();
    const std::size_t last = (end - 1) / per_order();
    // The solutions this block needs (all of them for the patch grid).
    std::vector<ContactSolution> sols(modes_.size());
    for (std::size_t k = 0; k < modes_.size(); ++k) {
      if (!grid_.patch && (k < first || k > last)) continue;
      o.n_modes = modes_[k];
      sols[k] = solve_given(pt.point->params, o, by_load_, input_);
      if (sols[k].status != ContactStatus::converged) return Status::failed;
    }
    double lo = grid_.from_deg, hi = grid_.to_deg;
    if (grid_.patch) {
      lo = hi = 0.0;
      for (const auto& s : sols) {
        lo = std::min(lo, s.phi_f_rad * kDeg);
        hi = std::max(hi, s.phi_r_rad * kDeg);
      }
      lo -= grid_.margin_deg;
      hi += grid_.margin_deg;
    }
    for (std::size_t e = begin; e < end; ++e) {
      const std::size_t k = e / per_order();
      const int i = static_cast<int>((e % per_order()) / parts.size());
      const double phi_deg =
          grid_.circle ? circle_angle_rad(i) * kDeg : lo + (hi - lo) * i / (grid_.points - 1);
      const double phi = grid_.circle ? circle_angle_rad(i) : phi_deg / kDeg;
      const ContactSolution& s = sols[k];
      double v = 0.0;
      switch (e % parts.size()) {
        case 0: v = contact_pressure_N_per_m(s, phi); break;
        case 1: v = radial_displacement_m(s.modal, s.coefficients, phi); break;
        case 2: v = tangential_displacement_m(s.modal, s.coefficients, phi); break;
        default: v = phi_deg; break;
      }
      out[e - begin] = v;
    }
    return Status::ok;
  }

 private:
  std::size_t per_order() const { return static_cast<std::size_t>(grid_.points) * parts.size(); }
  /// phi_i = -pi + 2 pi i / points [rad], the expression of contact_profile(s, points).
  double circle_angle_rad(int i) const {
    constexpr double first = -std::numbers::pi, last = std::numbers::pi;
    return first + (last - first) * i / grid_.points;
  }
  double fixed_angle_deg(int i) const {
    return grid_.from_deg + (grid_.to_deg - grid_.from_deg) * i / (grid_.points - 1);
  }

  ContactOptions opt_;
  std::vector<int> modes_;
  bool by_load_;
  double input_;
  ProfileGrid grid_;
};

class ContactAmplitudes final : public Quantity {
 public:
  ContactAmplitudes(ContactOptions opt, const std::string& prefix) : opt_(opt) {
    parts = {{prefix + "A_abs", "m^2/N", "|A_n| per unit concentrated radial load, Eq. (5.7)"},
             {prefix + "A_prime", "m^2/N", "A'_n: radial response per unit load, Eq. (5.9)"},
             {prefix + "gamma", "rad", "phase lag gamma_n, Eq. (5.7) (0 for n = 0)"}};
    unit = "m^2/N";
    description = "concentrated-load response amplitudes per order n (Ch. 5)";
    for (int n = 0; n <= opt_.n_modes; ++n) columns.push_back("n=" + std::to_string(n));
  }
  std::size_t size() const override { return columns.size() * parts.size(); }
  double flops_per_entry() const override { return 100.0; }
  std::unique_ptr<QuantityWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }
  void validate(const PointParams& pt) const override {
    ContactOptions o = opt_;
    o.Omega_rad_s = pt.Omega_rad_s;
    o.validate(pt.params);
  }
  Status evaluate(const PointContext& pt, QuantityWorkspace&, std::size_t begin, std::size_t end,
                  std::span<double> out) const override {
    ContactOptions o = opt_;
    o.Omega_rad_s = pt.point->Omega_rad_s;
    const ModalResponse m = concentrated_load_response(pt.point->params, o);
    for (std::size_t e = begin; e < end; ++e) {
      const int n = static_cast<int>(e / parts.size());
      double v = 0.0;
      switch (e % parts.size()) {
        case 0: v = m.A_abs_m2_per_N(n); break;  // Eq. (5.7): |A_n| = |A'_n| / n
        case 1: v = m.A_prime_m2_per_N[static_cast<std::size_t>(n)]; break;  // Eq. (5.9)
        default: v = n == 0 ? 0.0 : m.gamma_rad(n); break;  // Eq. (5.7): n gamma_n = arg D_n
      }
      out[e - begin] = v;
    }
    return Status::ok;
  }

 private:
  ContactOptions opt_;
};

std::string prefix_of(QuantityOptions& o) {
  return o.quantity().named ? o.quantity().name + "_" : "";
}

std::unique_ptr<Quantity> build_contact_profile(QuantityOptions& o) {
  ContactOptions opt;
  opt.pressure = o.spec().model.pressure;
  const auto modes = o.integer_list("modes", {std::min(o.spec().model.modes, 500)}, 2, 500);
  if (o.has("d0") == o.has("Fz")) o.fail("give either d0 = DEFLECTION (m) or Fz = LOAD (N)");
  const bool by_load = o.has("Fz");
  const auto inputs = by_load ? parse_values(o, "Fz", 0.0, kMaxContactLoad_N, "N")
                              : parse_values(o, "d0", 0.0, kInf, "m");
  if (inputs.size() != 1) {
    o.fail(std::string(by_load ? "Fz" : "d0") +
           " must be a single value (one [[quantity]] per deflection or load)");
  }
  ProfileGrid g;
  g.points = o.integer("points", 361, 2, kMaxProfilePoints);
  const std::string span = o.choice("span", "range", {"range", "patch", "circle"});
  g.patch = span == "patch";
  g.circle = span == "circle";
  if (g.patch) {
    if (o.has("from") || o.has("to")) o.fail("from/to are for span = \"range\", not \"patch\"");
    g.margin_deg = parse_number(o, "margin", 1.0, 0.0, 90.0, "deg");
  } else if (g.circle) {
    if (o.has("from") || o.has("to") || o.has("margin")) {
      o.fail("from/to/margin are for span = \"range\" or \"patch\", not \"circle\"");
    }
  } else {
    if (o.has("margin")) o.fail("margin is for span = \"patch\", not \"range\"");
    g.from_deg = parse_number(o, "from", -180.0, -180.0, 180.0, "deg");
    g.to_deg = parse_number(o, "to", 180.0, -180.0, 180.0, "deg");
    if (!(g.from_deg < g.to_deg)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "from = %g deg must be below to = %g deg", g.from_deg,
                    g.to_deg);
      o.fail(buf);
    }
  }
  return std::make_unique<ContactProfileQuantity>(opt, modes, by_load, inputs.front(), g,
                                                  prefix_of(o));
}

std::unique_ptr<Quantity> build_contact_amplitudes(QuantityOptions& o) {
  ContactOptions opt;
  opt.pressure = o.spec().model.pressure;
  opt.n_modes = o.integer("modes", std::min(o.spec().model.modes, 500), 2, 500);
  return std::make_unique<ContactAmplitudes>(opt, prefix_of(o));
}

}  // namespace

void add_contact_quantities(std::vector<QuantityKind>& registry) {
  registry.push_back({"contact",
                      "contact angles, axle forces, deflection and length for given d0 or Fz",
                      &build_contact, "d0, Fz, modes, diagnostics"});
  registry.push_back({"contact_profile",
                      "contact pressure q and ring displacements w, v on an angle grid, for one "
                      "d0 or Fz and several N",
                      &build_contact_profile, "d0, Fz, modes, points, span, from, to, margin"});
  registry.push_back({"contact_amplitudes",
                      "concentrated-load response |A_n|, A'_n and phase lag gamma_n, n = 0..N",
                      &build_contact_amplitudes, "modes"});
}

}  // namespace ringtire::sweeps
