// The Universal File Format output of a finished sweep (output.format = "uff58"): one dataset 58
// (or 58b) per frf function and design point, written from the checkpoint at the end of the run.
#include <ringtire/sweep/output.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <ringtire/frf_functions.h>
#include <ringtire/table.h>
#include <ringtire/uff58.h>
#include "sweeps/files.h"

namespace ringtire::sweeps {

namespace {

std::string id_line(std::string s) {
  if (s.size() > 80) s.resize(80);
  return s;
}

/// The spec of plan quantity `name`.
const QuantitySpec& quantity_spec(const SweepSpec& spec, const std::string& name) {
  for (const auto& q : spec.quantities) {
    if (q.name == name) return q;
  }
  throw std::logic_error("write_uff58: no [[quantity]] named '" + name + "'");
}

std::string option(const QuantitySpec& q, const std::string& key, const std::string& fallback) {
  const auto it = q.options.find(key);
  return it == q.options.end() ? fallback : it->second;
}

/// T(phi, phi0) at the contact point: no points option, or both -90 deg.
bool at_contact_point(const QuantitySpec& q) {
  const std::string p = option(q, "points", "");
  if (p.empty()) return true;
  const std::size_t comma = p.find(',');
  if (comma == std::string::npos) return false;
  return std::stod(p.substr(0, comma)) == -90.0 && std::stod(p.substr(comma + 1)) == -90.0;
}

}  // namespace

void write_uff58(const Plan& plan, const Journal& journal, const std::string& path,
                 const Provenance& prov, bool binary) {
  const SweepSpec& spec = plan.spec();
  const QuantityList& qs = plan.quantities();
  std::vector<double> f_hz;
  for (double w : spec.frequencies_rad_s) f_hz.push_back(w / (2.0 * std::numbers::pi));
  const bool even = uff::is_even_grid(f_hz);
  // per quantity: its functions, quantity (motion) and whether T is at the contact point
  struct Fn {
    const FunctionInfo* info;
    std::string name, unit, description;
  };
  struct Layout {
    std::vector<Fn> fns;
    ringtire::Quantity motion = ringtire::Quantity::receptance;
    bool at_g = true;
    std::string points;  ///< "; points PHI,PHI0 deg" for T(phi, phi0) off the contact point
  };
  std::vector<Layout> layout(qs.size());
  for (std::size_t q = 0; q < qs.size(); ++q) {
    const Quantity& Qu = *qs[q];
    const QuantitySpec& qspec = quantity_spec(spec, Qu.name);
    if (Qu.kind != "frf" || !Qu.is_complex || !Qu.on_frequency_grid) {
      throw std::logic_error("write_uff58: quantity '" + Qu.name + "' is not a kind = \"frf\"");
    }
    layout[q].motion = parse_quantity(option(qspec, "motion", "receptance"));
    layout[q].at_g = at_contact_point(qspec);
    if (!layout[q].at_g) layout[q].points = "; points " + option(qspec, "points", "") + " deg";
    const std::string prefix = qspec.named ? Qu.name + "_" : "";
    for (const auto& part : Qu.parts) {
      const FunctionInfo* f = find_function(part.name.substr(prefix.size()));
      if (f == nullptr) {
        throw std::logic_error("write_uff58: dataset '" + part.name + "' is not a function");
      }
      layout[q].fns.push_back({f, part.name, part.unit, part.description});
    }
  }
  const std::string base =
      "base: preset " + spec.preset_name +
      (spec.params_file.empty() ? std::string() : ", params " + spec.params_file);
  files::AtomicFile file(files::OutputTarget{files::OutputKind::regular, path}, "--output");
  std::ostream& os = file.stream();
  ChunkData data;
  std::vector<double> values(spec.axes.size());
  const std::size_t n_freq = f_hz.size();
  int function_id = 0;
  for (std::size_t c = plan.chunk_begin(); c < plan.chunk_end(); ++c) {
    journal.read(c, data);
    for (std::size_t p = 0; p < data.points; ++p) {
      const std::size_t point = data.point_begin + p;
      plan.design().axis_values(point, values);
      std::string at = "point " + std::to_string(point) + ":";
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        at += " " + spec.axes[a].param + "=" + output::number_text(values[a], 9);
      }
      for (std::size_t q = 0; q < qs.size(); ++q) {
        const Quantity& Qu = *qs[q];
        const double* row = data.values[q].data() + p * Qu.stored_size();
        const std::size_t stride = layout[q].fns.size();
        const auto status = static_cast<Status>(data.status[q][p]);
        for (std::size_t k = 0; k < stride; ++k) {
          const Fn& fn = layout[q].fns[k];
          uff::Record58 r;
          uff::describe_function(r, *fn.info, layout[q].motion, layout[q].at_g);
          r.function_id = ++function_id;
          r.load_case = static_cast<int>(std::min<std::size_t>(point, 2147483647u));
          r.id = {id_line(fn.name + ": " + fn.description),
                  id_line("ringtire " + prov.version + " (" + prov.commit + ") " +
                          to_string(layout[q].motion) + " [" + fn.unit + "] status " +
                          to_string(status)),
                  id_line("created " + prov.end_time + " by " + prov.command), id_line(at),
                  id_line(base + layout[q].points)};
          r.even = even;
          r.abscissa_min = f_hz.front();
          r.abscissa_increment =
              n_freq > 1 ? (f_hz.back() - f_hz.front()) / static_cast<double>(n_freq - 1) : 0.0;
          if (!even) r.x = f_hz;
          r.y.resize(n_freq);
          for (std::size_t f = 0; f < n_freq; ++f) {
            const std::size_t e = f * stride + k;  // entry e belongs to part e % parts
            r.y[f] = {row[2 * e], row[2 * e + 1]};
          }
          uff::write_record(os, r, binary ? uff::Encoding::binary : uff::Encoding::ascii);
        }
      }
    }
  }
  file.commit();
}

}  // namespace ringtire::sweeps
