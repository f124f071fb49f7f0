// Rolling-contact quantities (thesis Ch. 5) from solver/contact.h:
//   contact  for each given deflection d0 (Eq. 5.13) or vertical load Fz (Eq. 5.16a): the contact
//            angles phi_f, phi_r, the axle forces Fz, Fx (Eqs. 5.16a,b), the deflection d0 and the
//            contact length; one dataset per result, one column per d0 or Fz value
#include <cmath>
#include <limits>

#include "solver/contact.h"
#include "sweeps/quantity.h"

namespace ringtire::sweeps {
namespace {

class NoWorkspace final : public QuantityWorkspace {};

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
      o.fail(key + " = " + item + " " + unit + " is out of range: allowed (" + std::to_string(lo) +
             ", " + std::to_string(hi) + "] " + unit);
    }
    out.push_back(v);
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

class Contact final : public Quantity {
 public:
  Contact(ContactOptions opt, std::vector<double> inputs, bool by_load, const std::string& prefix)
      : opt_(opt), inputs_(std::move(inputs)), by_load_(by_load) {
    const std::string given = by_load_ ? "given Fz" : "given d0";
    parts = {{prefix + "phi_f", "rad", "front contact angle (" + given + ")"},
             {prefix + "phi_r", "rad", "rear contact angle (" + given + ")"},
             {prefix + "Fz", "N", "vertical axle force, Eq. (5.16a)"},
             {prefix + "Fx", "N", "longitudinal axle force, Eq. (5.16b)"},
             {prefix + "d0", "m", "tire deflection, Eq. (5.13)"},
             {prefix + "contact_length", "m", "contact length"}};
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
        continue;
      }
      row[0] = s.phi_f_rad;
      row[1] = s.phi_r_rad;
      row[2] = s.Fz_N;
      row[3] = s.Fx_N;
      row[4] = s.d0_m;
      row[5] = s.contact_length_m;
    }
    return status;
  }

 private:
  ContactOptions opt_;
  std::vector<double> inputs_;
  bool by_load_;
};

std::unique_ptr<Quantity> build_contact(QuantityOptions& o) {
  ContactOptions opt;
  opt.pressure = o.spec().model.pressure;
  opt.n_modes = o.integer("modes", std::min(o.spec().model.modes, 500), 2, 500);
  if (o.has("d0") == o.has("Fz")) o.fail("give either d0 = [...] (deflections, m) or Fz = [...] (loads, N)");
  const bool by_load = o.has("Fz");
  const auto inputs = by_load ? parse_values(o, "Fz", 0.0, 1e7, "N")
                              : parse_values(o, "d0", 0.0, 1.0, "m");
  const std::string prefix = o.quantity().named ? o.quantity().name + "_" : "";
  return std::make_unique<Contact>(opt, inputs, by_load, prefix);
}

}  // namespace

void add_contact_quantities(std::vector<QuantityKind>& registry) {
  registry.push_back({"contact",
                      "contact angles, axle forces, deflection and length for given d0 or Fz",
                      &build_contact});
}

}  // namespace ringtire::sweeps
