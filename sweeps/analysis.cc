#include <ringtire/sweep/analysis.h>

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <ringtire/params.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include "sweeps/files.h"

namespace ringtire::sweeps {
namespace {

const H5::StrType& string_type() {
  static const H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  return t;
}

bool has_attribute(const std::string& path, const std::string& object, const std::string& name) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  if (object == "/") return file.attrExists(name);
  return file.openGroup(object).attrExists(name);
}

/// The names of the members of a group, in HDF5's (alphabetical) order.
std::vector<std::string> members(const std::string& path, const std::string& group) {
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  if (!file.nameExists(group)) return {};
  H5::Group g = file.openGroup(group);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
  return out;
}

void attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  H5::Attribute a = obj.createAttribute(name, string_type(), H5::DataSpace(H5S_SCALAR));
  a.write(string_type(), value);
}
void attr(H5::H5Object& obj, const std::string& name, double value) {
  H5::Attribute a =
      obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}
void attr(H5::H5Object& obj, const std::string& name, const std::vector<std::string>& values) {
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  const hsize_t n = values.size();
  H5::Attribute a = obj.createAttribute(name, string_type(), H5::DataSpace(1, &n));
  a.write(string_type(), ptrs.data());
}
void vector_dataset(H5::Group& g, const std::string& name, const std::vector<double>& v,
                    const std::string& quantity) {
  const hsize_t n = v.size();
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &n));
  if (n > 0) ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  attr(ds, "quantity", quantity);
}

std::string unit_of(const std::string& param) { return axis_unit(param); }

/// The designs whose points sample each range uniformly (the expectation of the DGSM).
bool uniform_design(const std::string& design) {
  return design == "sobol" || design == "halton" || design == "latin-hypercube" ||
         design == "saltelli";
}

/// The prefix of the derivative datasets of a response quantity (analysis.h).
std::string derivative_prefix(const std::string& quantity) { return "d_" + quantity + "_"; }

}  // namespace

std::size_t read_design(const std::string& path, SweepAnalysis& a) {
  files::require_regular_file(path, "sweep file");
  try {
    H5::Exception::dontPrint();
    if (!H5::H5File::isHdf5(path)) throw InputError("'" + path + "' is not an HDF5 file");
  } catch (const H5::Exception&) {
    throw InputError("'" + path + "' is not an HDF5 file");
  }
  if (read_string_attribute(path, "/", "format") != "ringtire-sweep") {
    throw InputError("'" + path +
                     "' is not a ringtire sweep file (no attribute format = "
                     "\"ringtire-sweep\")");
  }
  if (!has_attribute(path, "/", "complete")) {
    throw InputError("'" + path +
                     "' is not complete (an unfinished or failed run): finish it "
                     "with ringtire sweep --resume");
  }
  if (has_attribute(path, "/", "shard_count")) {
    throw InputError("'" + path +
                     "' is one shard of a sweep: join the shards with ringtire "
                     "sweep-merge and analyse the merged file");
  }
  if (!has_attribute(path, "axes", "design_k")) {
    throw InputError("'" + path +
                     "' carries no design structure (/axes attribute design_k): "
                     "it was written by a ringtire before the sensitivity designs; run the "
                     "sweep again");
  }
  a.design = read_string_attribute(path, "axes", "design");
  const auto k = static_cast<std::size_t>(read_number_attribute(path, "axes", "design_k"));
  if (k == 0) throw InputError("'" + path + "': the design has no free axis to analyse");
  a.parameters = read_string_list_attribute(path, "axes", "design_parameters");
  a.spacing = read_string_list_attribute(path, "axes", "design_spacing");
  {
    // design_from / design_to are numeric list attributes.
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group axes = file.openGroup("axes");
    for (const char* name : {"design_from", "design_to"}) {
      H5::Attribute at = axes.openAttribute(name);
      std::vector<double> v(static_cast<std::size_t>(at.getSpace().getSimpleExtentNpoints()));
      at.read(H5::PredType::NATIVE_DOUBLE, v.data());
      (std::string(name) == "design_from" ? a.from : a.to) = v;
    }
  }
  for (const auto& p : a.parameters) a.units.push_back(unit_of(p));
  a.points = read_dataset(path, "points/" + a.parameters.front()).dims.front();
  return k;
}

SweepAnalysis analyze_sweep_file(const std::string& path, const AnalysisOptions& options) {
  SweepAnalysis a;
  const std::size_t k = read_design(path, a);
  const auto& spacing = a.spacing;

  // The method: the design decides (auto), or the user asks for one the design supports.
  const std::string& m = options.method;
  if (m != "auto" && m != "morris" && m != "sobol" && m != "surface" && m != "dgsm") {
    throw InputError("--method '" + m + "' is not one of: auto, morris, sobol, surface, dgsm");
  }
  a.method = m;
  if (m == "auto") {
    a.method = a.design == "morris" ? "morris" : a.design == "saltelli" ? "sobol" : "surface";
  }
  if (a.method == "morris" && a.design != "morris") {
    throw InputError("--method morris needs a morris design; '" + path + "' holds a " + a.design +
                     " design (use --method surface, or sweep with [design] type = \"morris\")");
  }
  if (a.method == "sobol" && a.design != "saltelli") {
    throw InputError("--method sobol needs a saltelli design; '" + path + "' holds a " + a.design +
                     " design (use --method surface, or sweep with [design] type = \"saltelli\")");
  }

  if (a.method == "dgsm" && !uniform_design(a.design)) {
    throw InputError(
        "--method dgsm needs a random or quasi-random design (sobol, halton, "
        "latin-hypercube, saltelli); '" +
        path + "' holds a " + a.design + " design");
  }

  // The points in unit coordinates: u = (v - from) / (to - from), log axes in log space.
  std::vector<std::vector<double>> values;
  for (const auto& p : a.parameters) values.push_back(read_dataset(path, "points/" + p).values);
  a.points = values.front().size();
  std::vector<double> unit_x(a.points * k);
  for (std::size_t i = 0; i < k; ++i) {
    const bool log = spacing[i] == "log";
    const double lo = log ? std::log(a.from[i]) : a.from[i];
    const double hi = log ? std::log(a.to[i]) : a.to[i];
    for (std::size_t p = 0; p < a.points; ++p) {
      const double v = log ? std::log(values[i][p]) : values[i][p];
      unit_x[p * k + i] = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    }
  }
  std::size_t trajectories = 0, samples = 0;
  if (a.method == "morris") {
    trajectories =
        static_cast<std::size_t>(read_number_attribute(path, "axes", "design_trajectories"));
  }
  if (a.method == "sobol") {
    samples = static_cast<std::size_t>(read_number_attribute(path, "axes", "design_samples"));
  }

  bool matched = options.response.empty();
  std::vector<std::string> available;
  const std::vector<std::string> quantities = members(path, "quantities");
  const auto exists = [&](const std::string& name) {
    return std::find(quantities.begin(), quantities.end(), name) != quantities.end();
  };
  // dgsm: the derivative datasets are no responses of their own; a response without them is
  // left out unless it was asked for by name.
  const auto is_derivative = [&](const std::string& q) {
    for (const auto& other : quantities) {
      const std::string prefix = derivative_prefix(other);
      if (q.size() > prefix.size() && q.compare(0, prefix.size(), prefix) == 0) return true;
    }
    return false;
  };
  std::size_t without_derivatives = 0;
  for (const std::string& q : quantities) {
    if (a.method == "dgsm" && is_derivative(q)) continue;
    const DatasetValues d = read_dataset(path, "quantities/" + q);
    if (d.is_complex || d.dims.empty() || d.dims[0] != a.points) continue;
    const std::size_t cols = d.dims.size() > 1 ? static_cast<std::size_t>(d.dims[1]) : 1;
    std::vector<std::string> labels;
    H5::Exception::dontPrint();
    try {
      labels = read_string_list_attribute(path, "quantities/" + q, "columns");
    } catch (const H5::Exception&) {
    }
    const std::string unit = read_string_attribute(path, "quantities/" + q, "unit");
    for (std::size_t c = 0; c < cols; ++c) {
      const std::string label = c < labels.size() ? labels[c] : std::to_string(c);
      const std::string full = q + "[" + label + "]";
      available.push_back(full);
      if (!options.response.empty() && options.response != q && options.response != full) continue;
      matched = true;
      ResponseAnalysis r;
      r.quantity = q;
      r.column = c;
      r.label = label;
      r.unit = unit;
      std::vector<double> y(a.points);
      for (std::size_t p = 0; p < a.points; ++p) y[p] = d.values[p * cols + c];
      if (a.method == "morris") {
        r.morris = morris_indices(unit_x, y, k, trajectories);
      } else if (a.method == "sobol") {
        if (y.size() != samples * (k + 2)) {
          throw InputError(
              "'" + path + "': " + std::to_string(y.size()) +
              " points are not design_samples x (k + 2) = " + std::to_string(samples * (k + 2)));
        }
        r.sobol = sobol_indices(y, k, options.bootstrap);
      } else if (a.method == "dgsm") {
        std::vector<std::string> missing;
        for (const auto& p : a.parameters) {
          if (!exists(derivative_prefix(q) + p)) missing.push_back(derivative_prefix(q) + p);
        }
        if (!missing.empty()) {
          ++without_derivatives;
          if (options.response.empty()) continue;
          std::string list;
          for (const auto& s : missing) list += (list.empty() ? "" : ", ") + s;
          throw InputError("--method dgsm: response '" + full + "' of '" + path +
                           "' has no derivative datasets " + list +
                           " (sweep a natural_frequency_derivatives quantity named \"d_" + q +
                           "\" with wrt = the design's parameters)");
        }
        // d f / d x_i per unit of x_i; a log axis is uniform in ln x_i, so its derivative is
        // x_i d f / d x_i and its range ln(b_i / a_i).
        std::vector<double> gradient(a.points * k), range(k);
        for (std::size_t i = 0; i < k; ++i) {
          const std::string name = derivative_prefix(q) + a.parameters[i];
          const DatasetValues dd = read_dataset(path, "quantities/" + name);
          const std::size_t dcols = dd.dims.size() > 1 ? static_cast<std::size_t>(dd.dims[1]) : 1;
          std::vector<std::string> dlabels;
          try {
            dlabels = read_string_list_attribute(path, "quantities/" + name, "columns");
          } catch (const H5::Exception&) {
          }
          const auto at = std::find(dlabels.begin(), dlabels.end(), label);
          if (dd.is_complex || dd.dims.empty() || dd.dims[0] != a.points || at == dlabels.end()) {
            throw InputError("--method dgsm: the derivative dataset '" + name + "' of '" + path +
                             "' has no real column '" + label + "' of " + std::to_string(a.points) +
                             " points");
          }
          const auto dc = static_cast<std::size_t>(at - dlabels.begin());
          const bool log = spacing[i] == "log";
          range[i] = log ? std::log(a.to[i] / a.from[i]) : a.to[i] - a.from[i];
          for (std::size_t p = 0; p < a.points; ++p) {
            const double g = dd.values[p * dcols + dc];
            gradient[p * k + i] = log ? values[i][p] * g : g;
          }
          r.derivatives.push_back(name);
        }
        r.dgsm = dgsm_indices(gradient, y, range, options.bootstrap);
      } else {
        std::size_t finite = 0;
        for (double v : y) finite += std::isfinite(v) ? 1 : 0;
        if (finite < k + 1) continue;  // too few points for a plane
        r.linear = fit_response_surface(unit_x, y, k, 1);
        if (finite > (k + 1) * (k + 2) / 2) {
          r.quadratic = fit_response_surface(unit_x, y, k, 2);
          r.has_quadratic = true;
        }
      }
      a.responses.push_back(std::move(r));
    }
  }
  if (!matched) {
    std::string list;
    for (const auto& s : available) list += (list.empty() ? "" : ", ") + s;
    throw InputError("--response '" + options.response + "' is not a real quantity of '" + path +
                     "'; valid: a quantity name or one of " + list);
  }
  if (a.responses.empty() && a.method == "dgsm" && without_derivatives > 0) {
    throw InputError("--method dgsm: no response of '" + path +
                     "' has its derivative datasets d_QUANTITY_P for every design parameter P "
                     "(sweep a natural_frequency_derivatives quantity named \"d_QUANTITY\" with "
                     "wrt = the design's parameters)");
  }
  if (a.responses.empty()) {
    throw InputError("'" + path + "' holds no real scalar quantity to analyse");
  }
  return a;
}

void write_analysis(const std::string& path, const SweepAnalysis& a, const AnalysisOptions& options,
                    const std::string& command) {
  // On a copy beside the file, renamed onto it when complete: a failure or a kill leaves the
  // original file as it was.
  const std::string tmp = files::temp_path(path);
  struct Remove {
    std::string p;
    bool keep = false;
    ~Remove() {
      if (!keep) std::filesystem::remove(p);
    }
  } guard{tmp};
  std::filesystem::copy_file(path, tmp, std::filesystem::copy_options::overwrite_existing);
  try {
    H5::Exception::dontPrint();
    H5::H5File file(tmp, H5F_ACC_RDWR);
    if (!file.nameExists("analysis")) file.createGroup("analysis");
    const std::string base = "analysis/" + a.method;
    if (file.nameExists(base)) H5Ldelete(file.getId(), base.c_str(), H5P_DEFAULT);
    H5::Group g = file.createGroup(base);
    attr(g, "method", a.method);
    attr(g, "design", a.design);
    attr(g, "parameters", a.parameters);
    attr(g, "command_line", command);
    if (a.method == "sobol") {
      attr(g, "estimators", "S1: Saltelli et al. 2010 Table 2 (b); ST: Jansen 1999");
      attr(g, "bootstrap_resamples", static_cast<double>(options.bootstrap.resamples));
      attr(g, "confidence", options.bootstrap.confidence);
      attr(g, "bootstrap_seed", std::to_string(options.bootstrap.seed));
    } else if (a.method == "morris") {
      attr(g, "estimators",
           "elementary effects per unit range: Morris 1991; mu*: Campolongo et "
           "al. 2007");
    } else if (a.method == "dgsm") {
      attr(g, "estimators",
           "nu = E[(df/dx)^2]: Sobol' & Kucherenko 2009; bound of ST: (b - a)^2 nu / (pi^2 D), "
           "Lamboni et al. 2013; log axes in ln x");
      attr(g, "bootstrap_resamples", static_cast<double>(options.bootstrap.resamples));
      attr(g, "confidence", options.bootstrap.confidence);
      attr(g, "bootstrap_seed", std::to_string(options.bootstrap.seed));
    } else {
      attr(g, "estimators", "least squares in unit coordinates (0..1 over each range)");
    }
    for (const ResponseAnalysis& r : a.responses) {
      H5::Group q = file.nameExists(base + "/" + r.quantity)
                        ? file.openGroup(base + "/" + r.quantity)
                        : g.createGroup(r.quantity);
      H5::Group c = q.createGroup(std::to_string(r.column));
      attr(c, "column", r.label);
      attr(c, "unit", r.unit);
      if (a.method == "sobol") {
        vector_dataset(c, "S1", r.sobol.S1, "first-order index");
        vector_dataset(c, "S1_low", r.sobol.S1_low, "bootstrap percentile, lower");
        vector_dataset(c, "S1_high", r.sobol.S1_high, "bootstrap percentile, upper");
        vector_dataset(c, "ST", r.sobol.ST, "total index");
        vector_dataset(c, "ST_low", r.sobol.ST_low, "bootstrap percentile, lower");
        vector_dataset(c, "ST_high", r.sobol.ST_high, "bootstrap percentile, upper");
        attr(c, "variance", r.sobol.variance);
        attr(c, "rows", static_cast<double>(r.sobol.rows));
      } else if (a.method == "dgsm") {
        vector_dataset(c, "nu", r.dgsm.nu, "E[(df/dx)^2], x the parameter (log axis: ln of it)");
        vector_dataset(c, "nu_low", r.dgsm.nu_low, "bootstrap percentile, lower");
        vector_dataset(c, "nu_high", r.dgsm.nu_high, "bootstrap percentile, upper");
        vector_dataset(c, "bound", r.dgsm.bound, "upper bound of the total index");
        vector_dataset(c, "bound_low", r.dgsm.bound_low, "bootstrap percentile, lower");
        vector_dataset(c, "bound_high", r.dgsm.bound_high, "bootstrap percentile, upper");
        attr(c, "derivatives", r.derivatives);
        attr(c, "variance", r.dgsm.variance);
        attr(c, "points", static_cast<double>(r.dgsm.points));
      } else if (a.method == "morris") {
        vector_dataset(c, "mu_star", r.morris.mu_star, "mean |elementary effect| per range");
        vector_dataset(c, "mu", r.morris.mu, "mean elementary effect per range");
        vector_dataset(c, "sigma", r.morris.sigma, "standard deviation of the effects");
      } else {
        vector_dataset(c, "linear", r.linear.coefficients, "coefficients of 1, x1 .. xk");
        attr(c, "r2_linear", r.linear.r2);
        if (r.has_quadratic) {
          vector_dataset(c, "quadratic", r.quadratic.coefficients, "coefficients");
          H5::DataSet quadratic = c.openDataSet("quadratic");
          attr(quadratic, "terms", r.quadratic.terms);
          attr(c, "r2_quadratic", r.quadratic.r2);
        }
      }
    }
    file.close();
  } catch (const H5::Exception& e) {
    throw std::runtime_error("writing the analysis into '" + path +
                             "' failed: " + e.getDetailMsg());
  }
  files::sync_file(tmp, path);
  files::commit_temp(tmp, path);
  guard.keep = true;
}

std::vector<SweepAnalysis> read_analyses(const std::string& path) {
  SweepAnalysis design;
  read_design(path, design);
  std::vector<SweepAnalysis> out;
  const std::size_t k = design.parameters.size();
  const auto vec = [&](const std::string& name) {
    std::vector<double> v = read_dataset(path, name).values;
    if (v.size() != k) {
      throw InputError("'" + path + "': " + name + " holds " + std::to_string(v.size()) +
                       " values, not one per design parameter (" + std::to_string(k) + ")");
    }
    return v;
  };
  for (const std::string& method : members(path, "analysis")) {
    if (method != "sobol" && method != "morris" && method != "dgsm" && method != "surface") {
      continue;
    }
    SweepAnalysis a = design;
    a.method = method;
    const std::string base = "analysis/" + method;
    for (const std::string& q : members(path, base)) {
      for (const std::string& col : members(path, base + "/" + q)) {
        const std::string g = base + "/" + q + "/" + col;
        ResponseAnalysis r;
        r.quantity = q;
        r.column = static_cast<std::size_t>(std::stoul(col));
        r.label = read_string_attribute(path, g, "column");
        r.unit = read_string_attribute(path, g, "unit");
        if (method == "sobol") {
          r.sobol.S1 = vec(g + "/S1");
          r.sobol.S1_low = vec(g + "/S1_low");
          r.sobol.S1_high = vec(g + "/S1_high");
          r.sobol.ST = vec(g + "/ST");
          r.sobol.ST_low = vec(g + "/ST_low");
          r.sobol.ST_high = vec(g + "/ST_high");
          r.sobol.variance = read_number_attribute(path, g, "variance");
        } else if (method == "morris") {
          r.morris.mu_star = vec(g + "/mu_star");
          r.morris.mu = vec(g + "/mu");
          r.morris.sigma = vec(g + "/sigma");
        } else if (method == "dgsm") {
          r.dgsm.nu = vec(g + "/nu");
          r.dgsm.nu_low = vec(g + "/nu_low");
          r.dgsm.nu_high = vec(g + "/nu_high");
          r.dgsm.bound = vec(g + "/bound");
          r.dgsm.bound_low = vec(g + "/bound_low");
          r.dgsm.bound_high = vec(g + "/bound_high");
          r.dgsm.variance = read_number_attribute(path, g, "variance");
          r.derivatives = read_string_list_attribute(path, g, "derivatives");
        } else {
          r.linear.coefficients = read_dataset(path, g + "/linear").values;
          r.linear.r2 = read_number_attribute(path, g, "r2_linear");
        }
        a.responses.push_back(std::move(r));
      }
    }
    // columns in their dataset order (HDF5 lists "10" before "2")
    std::stable_sort(a.responses.begin(), a.responses.end(), [](const auto& x, const auto& y) {
      return x.quantity != y.quantity ? x.quantity < y.quantity : x.column < y.column;
    });
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace ringtire::sweeps
