// The Python module ringtire._ringtire (pybind11): the C++ library's parameters, natural
// frequencies, transfer functions, rolling contact, parameter estimation and in-memory sweeps,
// with NumPy arrays in and out. python/ringtire/__init__.py is the package around it. Units are
// SI throughout (rad/s, Hz where the name says so); errors of the input are ringtire.InputError
// (a ValueError) with the C++ library's message.
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include <ringtire/contact.h>
#include <ringtire/estimate.h>
#include <ringtire/frf_functions.h>
#include <ringtire/modes.h>
#include <ringtire/params.h>
#include <ringtire/sweep.h>
#include <ringtire/version.h>

#include "solver/number_text.h"

namespace py = pybind11;
using namespace ringtire;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// The frequency grid of frf(): exactly one of f_hz and omega_rad_s, as a 1-D array.
std::vector<double> frequency_grid(const py::object& f_hz, const py::object& omega_rad_s) {
  if (f_hz.is_none() == omega_rad_s.is_none()) {
    throw InputError("frf: give exactly one of f_hz [Hz] and omega_rad_s [rad/s]");
  }
  const bool hz = !f_hz.is_none();
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      hz ? f_hz : omega_rad_s);
  if (!a || a.ndim() > 1) {
    throw InputError(std::string("frf: ") + (hz ? "f_hz" : "omega_rad_s") +
                     " must be a number or a 1-D array of numbers");
  }
  std::vector<double> w(a.data(), a.data() + a.size());
  if (w.empty())
    throw InputError(std::string("frf: ") + (hz ? "f_hz" : "omega_rad_s") + " is empty");
  for (double& v : w) {
    if (!std::isfinite(v) || v < 0.0) {
      throw InputError(std::string("frf: ") + (hz ? "f_hz" : "omega_rad_s") + " = " +
                       number_text(v) + (hz ? " Hz" : " rad/s") +
                       " is out of range: allowed [0, inf) " + (hz ? "Hz" : "rad/s"));
    }
    if (hz) v *= 2.0 * std::numbers::pi;
  }
  return w;
}

py::dict frf(const TireParams& p, const std::vector<std::string>& functions, const py::object& f_hz,
             const py::object& omega_rad_s, double Omega_rad_s, const std::string& ring,
             const std::string& pressure, const std::string& damping, const std::string& motion,
             int modes, bool tail, const py::object& points_deg) {
  p.validate();
  FrfOptions opt;
  opt.ring = parse_ring_type(ring);
  opt.pressure = parse_pressure_term(pressure);
  opt.damping = parse_damping_model(damping);
  opt.Omega_rad_s = Omega_rad_s;
  opt.modes = modes;
  opt.tail = tail;
  if (!points_deg.is_none()) {
    const auto pts = points_deg.cast<std::pair<double, double>>();
    opt.phi_rad = pts.first * kDegToRad;
    opt.phi0_rad = pts.second * kDegToRad;
  }
  opt.validate();
  const Quantity q = parse_quantity(motion);
  const std::vector<double> w = frequency_grid(f_hz, omega_rad_s);
  const auto fns = resolve_functions(functions, opt);
  const FrfModel model(p, opt);
  FrfBlockWorkspace ws(model);
  std::vector<py::array_t<std::complex<double>>> arrays;
  std::vector<std::complex<double>*> data;
  for (std::size_t i = 0; i < fns.size(); ++i) {
    arrays.emplace_back(static_cast<py::ssize_t>(w.size()));
    data.push_back(arrays.back().mutable_data());
  }
  std::vector<std::complex<double>> out(fns.size() * w.size());
  {
    py::gil_scoped_release release;
    evaluate_named_block(model, ws, w, fns, q, out);  // the sweep engine's evaluation
    for (std::size_t k = 0; k < w.size(); ++k) {
      for (std::size_t i = 0; i < fns.size(); ++i) data[i][k] = out[k * fns.size() + i];
    }
  }
  py::dict values, units;
  for (std::size_t i = 0; i < fns.size(); ++i) {
    values[py::str(fns[i]->name)] = arrays[i];
    units[py::str(fns[i]->name)] = function_unit(*fns[i], q);
  }
  py::array_t<double> wa(static_cast<py::ssize_t>(w.size())),
      fa(static_cast<py::ssize_t>(w.size()));
  for (std::size_t k = 0; k < w.size(); ++k) {
    wa.mutable_data()[k] = w[k];
    fa.mutable_data()[k] = w[k] / (2.0 * std::numbers::pi);
  }
  py::dict r;
  r["omega_rad_s"] = wa;
  r["f_hz"] = fa;
  r["values"] = values;
  r["units"] = units;
  r["quantity"] = to_string(q);
  return r;
}

py::dict contact(const TireParams& p, const py::object& d0_m, const py::object& Fz_N,
                 double Omega_rad_s, int modes, const std::string& pressure) {
  if (d0_m.is_none() == Fz_N.is_none()) {
    throw InputError("contact: give exactly one of d0_m (deflection) [m] and Fz_N (load) [N]");
  }
  p.validate();
  ContactOptions o;
  o.Omega_rad_s = Omega_rad_s;
  o.n_modes = modes;
  o.pressure = parse_pressure_term(pressure);
  const bool by_load = !Fz_N.is_none();
  const double input = by_load ? Fz_N.cast<double>() : d0_m.cast<double>();
  validate_contact_input(p, o, by_load, input);
  ContactSolution s;
  {
    py::gil_scoped_release release;
    s = by_load ? solve_contact_load(p, o, input) : solve_contact_deflection(p, o, input);
  }
  py::dict r;
  r["status"] = to_string(s.status);
  r["message"] = s.message;
  r["phi_f_rad"] = s.phi_f_rad;
  r["phi_r_rad"] = s.phi_r_rad;
  r["d0_m"] = s.d0_m;
  r["Fz_N"] = s.Fz_N;
  r["Fx_N"] = s.Fx_N;
  r["contact_length_m"] = s.contact_length_m;
  r["warnings"] = s.warnings;
  return r;
}

py::dict estimate(const TireParams& p, const std::map<int, double>& measured_hz,
                  const std::string& pressure, double max_condition) {
  std::vector<MeasuredFrequency> m;
  for (const auto& [n, f] : measured_hz) m.push_back({n, f});
  EstimateOptions opt;
  opt.pressure = parse_pressure_term(pressure);
  opt.max_condition = max_condition;
  const EstimateResult e = estimate_stiffness(p, m, opt);
  py::dict r;
  r["EI"] = e.EI;
  r["kw"] = e.kw;
  r["kv"] = e.kv;
  r["condition_number"] = e.condition_number;
  r["rms_relative_residual"] = e.rms_relative_residual;
  return r;
}

py::dict sweep_result(const sweeps::SweepResult& res) {
  py::dict axes;
  for (std::size_t a = 0; a < res.axes.size(); ++a) {
    py::array_t<double> v(static_cast<py::ssize_t>(res.points));
    for (std::size_t p = 0; p < res.points; ++p) v.mutable_data()[p] = res.axis(p, a);
    axes[py::str(res.axes[a])] = v;
  }
  py::dict datasets;
  for (const auto& d : res.datasets) {
    const auto rows = static_cast<py::ssize_t>(res.points);
    const auto cols = static_cast<py::ssize_t>(d.entries);
    py::object values;
    if (d.is_complex) {
      py::array_t<std::complex<double>> a({rows, cols});
      for (std::size_t i = 0; i < res.points * d.entries; ++i) {
        a.mutable_data()[i] = {d.values[2 * i], d.values[2 * i + 1]};
      }
      values = a;
    } else {
      py::array_t<double> a({rows, cols});
      std::copy(d.values.begin(), d.values.end(), a.mutable_data());
      values = a;
    }
    py::array_t<std::uint8_t> st(rows);
    std::copy(d.status.begin(), d.status.end(), st.mutable_data());
    py::dict ds;
    ds["values"] = values;
    ds["status"] = st;
    ds["unit"] = d.unit;
    ds["description"] = d.description;
    ds["columns"] = d.columns;
    ds["coordinates"] = d.coordinates;
    ds["notes"] = d.notes;
    ds["on_frequency_grid"] = d.on_frequency_grid;
    datasets[py::str(d.name)] = ds;
  }
  py::array_t<double> freq(static_cast<py::ssize_t>(res.frequencies_rad_s.size()));
  std::copy(res.frequencies_rad_s.begin(), res.frequencies_rad_s.end(), freq.mutable_data());
  py::dict r;
  r["points"] = res.points;
  r["axes"] = axes;
  r["frequency_rad_s"] = freq;
  r["datasets"] = datasets;
  return r;
}


/// Params, presets, the parameter table and the builder.
void bind_params(py::module_& m) {
  py::class_<TireParams> params(m, "Params",
                                "Tire-wheel parameters, SI units; attribute names are the thesis "
                                "symbols (param_info() lists units and ranges).");
  params.def(py::init<>(), "The default tire, Table 3.1 (preset 'bohm').");
  for (const ParamInfo& info : param_table()) {
    const std::string doc =
        std::string(info.help) + " [" + info.unit + "], " + param_range_text(info);
    params.def_property(
        info.key, [f = info.field](const TireParams& p) { return p.*f; },
        [key = std::string(info.key)](TireParams& p, double v) { set_param(p, key, v); },
        doc.c_str());
  }
  params.def("validate", &TireParams::validate,
             "Raises InputError naming the first parameter that is out of its range or "
             "inconsistent with another one.");
  params.def("ring_mass_kg", &TireParams::ring_mass_kg, "2 pi R rhoA [kg].");
  params.def("prestress_N", &TireParams::prestress_N, py::arg("Omega_rad_s"),
             "Ring prestress resultant at speed Omega, Eq. (2.9) [N].");
  params.def(
      "to_dict",
      [](const TireParams& p) {
        py::dict d;
        for (const ParamInfo& info : param_table()) d[info.key] = p.*info.field;
        return d;
      },
      "The parameters as a dict {key: value in SI units}.");
  params.def("copy", [](const TireParams& p) { return p; });
  params.def("__repr__", [](const TireParams& p) {
    std::string s = "ringtire.Params(";
    bool first = true;
    for (const ParamInfo& info : param_table()) {
      s += (first ? "" : ", ") + std::string(info.key) + "=" +
           py::repr(py::float_(p.*info.field)).cast<std::string>();
      first = false;
    }
    return s + ")";
  });
  params.def(py::pickle(
      [](const TireParams& p) {
        std::vector<double> v;
        for (const ParamInfo& info : param_table()) v.push_back(p.*info.field);
        return v;
      },
      [](const std::vector<double>& v) {
        TireParams p;
        std::size_t i = 0;
        for (const ParamInfo& info : param_table()) p.*info.field = v.at(i++);
        return p;
      }));

  m.def(
      "preset", [](const std::string& name) { return preset(name); }, py::arg("name"),
      "A named tire: 'bohm' (Table 3.1), 'pirelli-heavy', 'pirelli-light' (Tables 8.2/8.3), ...");
  m.def("preset_names", &preset_names, "The names preset() accepts.");
  m.def(
      "_build_params",
      [](const std::string& preset_name, const std::string& file_text, const std::string& file_name,
         const std::vector<ParamOverride>& overrides) {
        return build_params(ParamSource{preset_name, file_text, file_name, overrides});
      },
      py::arg("preset"), py::arg("file_text"), py::arg("file_name"), py::arg("overrides"));
  m.def(
      "param_info",
      [] {
        py::list l;
        for (const ParamInfo& info : param_table()) {
          py::dict d;
          d["key"] = info.key;
          d["unit"] = info.unit;
          d["help"] = info.help;
          d["range"] = param_range_text(info);
          d["lo"] = info.lo;
          d["hi"] = info.hi;
          l.append(d);
        }
        return l;
      },
      "Every parameter: key, unit, help and allowed range.");
  m.def("with_sidewall_correction", &with_sidewall_correction, py::arg("params"),
        "The sidewall-mass correction of the wheel, Eqs. (8.4)/(8.5).");

}

/// Natural frequencies, transfer functions, contact, estimation and in-memory sweeps.
void bind_solvers(py::module_& m) {
  py::class_<NaturalFrequency>(m, "NaturalFrequency",
                               "One natural frequency of order n (Chapter 3).")
      .def_readonly("n", &NaturalFrequency::n)
      .def_property_readonly("set", [](const NaturalFrequency& f) { return to_string(f.set); })
      .def_property_readonly("branch",
                             [](const NaturalFrequency& f) { return to_string(f.branch); })
      .def_readonly("omega_rad_s", &NaturalFrequency::omega_rad_s,
                    "signed natural frequency in the chosen frame [rad/s]")
      .def_readonly("growth_rad_s", &NaturalFrequency::growth_rad_s,
                    "|Im omega| [rad/s], non-zero only for an unstable root")
      .def_property_readonly("f_hz", &NaturalFrequency::f_hz, "omega_rad_s / (2 pi) [Hz]")
      .def("__repr__", [](const NaturalFrequency& f) {
        return "NaturalFrequency(n=" + std::to_string(f.n) + ", set='" + to_string(f.set) +
               "', branch='" + to_string(f.branch) +
               "', omega_rad_s=" + py::repr(py::float_(f.omega_rad_s)).cast<std::string>() + ")";
      });
  m.def(
      "modes",
      [](const TireParams& p, int n, double Omega_rad_s, const std::string& ring,
         const std::string& wheel, const std::string& pressure, const std::string& frame) {
        p.validate();
        ModeOptions opt;
        opt.ring = parse_ring_type(ring);
        opt.wheel = parse_wheel_type(wheel);
        opt.pressure = parse_pressure_term(pressure);
        opt.frame = parse_frame(frame);
        return natural_frequencies(p, opt, n, Omega_rad_s);
      },
      py::arg("params"), py::arg("n"), py::arg("Omega_rad_s") = 0.0,
      py::arg("ring") = "inextensible", py::arg("wheel") = "free", py::arg("pressure") = "follower",
      py::arg("frame") = "rotating",
      "All natural frequencies of order n at speed Omega [rad/s] (Eqs. 3.13-3.15, 3.24).");
  m.def("_frf", &frf, py::arg("params"), py::arg("functions"), py::arg("f_hz"),
        py::arg("omega_rad_s"), py::arg("Omega_rad_s"), py::arg("ring"), py::arg("pressure"),
        py::arg("damping"), py::arg("motion"), py::arg("modes"), py::arg("tail"),
        py::arg("points_deg"));
  m.def("_contact", &contact, py::arg("params"), py::arg("d0_m"), py::arg("Fz_N"),
        py::arg("Omega_rad_s"), py::arg("modes"), py::arg("pressure"));
  m.def("_estimate", &estimate, py::arg("params"), py::arg("measured_hz"), py::arg("pressure"),
        py::arg("max_condition"));
  m.def(
      "_run_sweep",
      [](const std::string& text, const std::string& source, int threads) {
        const auto spec = sweeps::parse_sweep_spec(text, source);
        sweeps::SweepResult res;
        {
          py::gil_scoped_release release;
          res = sweeps::run_in_memory(spec, threads);
        }
        return sweep_result(res);
      },
      py::arg("text"), py::arg("source"), py::arg("threads"));
}

}  // namespace

PYBIND11_MODULE(_ringtire, m) {
  m.doc() = "The flexible-ring tire model of Gong (1993), C++ core of the ringtire package.";
  m.attr("__version__") = kVersion;
  m.attr("git_commit") = kGitCommit;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  bind_params(m);
  bind_solvers(m);
}
