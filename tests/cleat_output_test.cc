// The outputs of `ringtire cleat`: the HDF5 history read back with h5py against the CSV of the
// same run, the refusals that leave no file, the figure (written, linted, refused for an unknown
// extension), and the quarter car's spectra against its transfer function by a second
// formulation (the constrained free system solved as one linear system).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli/cleat_output.h"
#include "reports/data_table.h"
#include "reports/lint.h"
#include "tests/test_support.h"
#include <ringtire/cleat.h>
#include <ringtire/contact.h>
#include <ringtire/frf_functions.h>
#include <ringtire/road.h>

namespace ringtire {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
// Debian's interpreter, where python3-h5py installs (a python3 earlier in PATH may lack it).
constexpr const char* kPython = "/usr/bin/python3";
// The CSV carries 12 significant digits: a value read back from it differs from the double by at
// most half a unit in the 12th digit, 5e-12 relative; twice that for the comparison.
constexpr double kCsvDigitsTol = 1e-11;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// Runs a Python script (argv: the script's own arguments) and returns its standard output.
test::RunResult run_python(const std::string& dir, const std::string& script,
                           const std::string& args) {
  const std::string py = dir + "/check.py";
  std::ofstream(py) << script;
  const std::string out = dir + "/py.out", err = dir + "/py.err";
  test::RunResult r;
  r.exit_code = std::system(
      (std::string(kPython) + " " + py + " " + args + " >" + out + " 2>" + err).c_str());
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// Reads the HDF5 file and the CSV files of the same run: for each CSV column the largest
// |h5 - csv| / max(|csv|, tiny) and whether the dataset has a unit; the scalars of /grid,
// /validity and /inputs, the root attributes.
constexpr const char* kCompareScript = R"PY(
import h5py, json, numpy as np, sys
h5, hist, spec = sys.argv[1:4]
def read_csv(p):
    with open(p) as f:
        lines = [l for l in f if not l.startswith('#')]
    names = lines[0].strip().split(',')
    data = np.array([[float(x) for x in l.strip().split(',')] for l in lines[1:]])
    return names, data
out = {'columns': {}, 'units': {}, 'missing': []}
with h5py.File(h5, 'r') as f:
    for group, path in (('history', hist), ('spectra', spec)):
        if path == '-':
            continue
        names, data = read_csv(path)
        for i, n in enumerate(names):
            key = group + '/' + n
            if key not in f:
                out['missing'].append(key)
                continue
            a = f[key][...]
            b = data[:, i]
            if a.shape != b.shape:
                out['missing'].append(key + ' shape ' + str(a.shape) + ' vs ' + str(b.shape))
                continue
            out['columns'][key] = float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300)))
            out['units'][key] = f[key].attrs['unit'].decode() if isinstance(f[key].attrs['unit'], bytes) else str(f[key].attrs['unit'])
    out['scalars'] = {g + '/' + k: float(v[()]) for g in ('grid', 'validity', 'inputs')
                      for k, v in f[g].items() if v.shape == ()}
    out['intervals'] = len(f['validity/t1_s'])
    out['attrs'] = {k: (v.decode() if isinstance(v, bytes) else str(v)) for k, v in f.attrs.items()}
    out['inputs_attrs'] = {k: (v.decode() if isinstance(v, bytes) else str(v))
                           for k, v in f['inputs'].attrs.items()}
    out['parameters'] = sorted(f['parameters'].keys())
print(json.dumps(out))
)PY";

struct Compared {
  nlohmann::json summary;  ///< the run's --format json
  nlohmann::json h5;       ///< kCompareScript's output
};

/// Runs the command twice, once with --history FILE.h5 (and the summary as JSON), once with the
/// CSV history and spectra, and compares the two files with h5py.
Compared run_and_compare(const std::string& tag, const std::string& args) {
  const std::string dir = test::temp_dir(tag);
  const test::RunResult a =
      test::run_cli("cleat " + args + " --format json --history " + dir + "/h.h5");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  const test::RunResult b = test::run_cli("cleat " + args + " --history " + dir + "/h.csv" +
                                          " --spectra " + dir + "/s.csv --output /dev/null");
  EXPECT_EQ(b.exit_code, 0) << b.err;
  const test::RunResult py =
      run_python(dir, kCompareScript, dir + "/h.h5 " + dir + "/h.csv " + dir + "/s.csv");
  EXPECT_EQ(py.exit_code, 0) << py.err;
  Compared c;
  c.summary = nlohmann::json::parse(a.out);
  c.h5 = nlohmann::json::parse(py.out);
  return c;
}

void expect_columns_match_the_csv(const Compared& c, std::size_t expected_columns) {
  EXPECT_TRUE(c.h5.at("missing").empty()) << c.h5.at("missing").dump();
  EXPECT_EQ(c.h5.at("columns").size(), expected_columns);
  for (const auto& [name, err] : c.h5.at("columns").items()) {
    EXPECT_LE(err.get<double>(), kCsvDigitsTol) << name;
    EXPECT_FALSE(c.h5.at("units").at(name).get<std::string>().empty()) << name;
  }
}

TEST(CleatHdf5, HistoryFileHoldsEveryColumnOfTheCsvAndTheRecordOfTheSameRun) {
  // f_max = 1000 Hz: a record of 2048 samples keeps the CSV writing short
  const Compared c = run_and_compare(
      "cleat_h5", "--preset bohm --height 0.01 --length 0.02 --speed 10 --f-max 1000");
  // t_s road_m Fz_N Fx_N dOmega_rad_s valid, f_hz omega_rad_s road_m_s Fz_N_s Fx_N_s
  expect_columns_match_the_csv(c, 11);
  EXPECT_EQ(c.h5.at("units").at("history/Fz_N"), "N");
  EXPECT_EQ(c.h5.at("units").at("history/dOmega_rad_s"), "rad/s");
  EXPECT_EQ(c.h5.at("units").at("spectra/f_hz"), "Hz");
  // the record's grid and the validity as the summary prints them
  const nlohmann::json& s = c.h5.at("scalars");
  for (const char* k : {"samples", "dt_s", "f_max_hz", "omega_max_rad_s", "df_hz", "domega_rad_s",
                        "t_arrival_s", "t_passed_s", "settle_residual", "duration_s"}) {
    EXPECT_DOUBLE_EQ(s.at(std::string("grid/") + k).get<double>(), c.summary.at(k).get<double>())
        << k;
  }
  for (const char* k : {"static_load_N", "static_deflection_m", "Fz_total_min_N",
                        "deflection_change_abs_max_m", "invalid_samples"}) {
    EXPECT_DOUBLE_EQ(s.at(std::string("validity/") + k).get<double>(),
                     c.summary.at(k).get<double>())
        << k;
  }
  EXPECT_DOUBLE_EQ(s.at("inputs/speed_m_s").get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(s.at("inputs/Omega_rad_s").get<double>(), c.summary.at("Omega_rad_s"));
  EXPECT_DOUBLE_EQ(s.at("inputs/load_N").get<double>(), 3000.0);
  EXPECT_EQ(c.h5.at("intervals"), 0);
  // provenance: version, the command line, the preset, the cleat and the contact
  const nlohmann::json& at = c.h5.at("attrs");
  EXPECT_EQ(at.at("format"), "ringtire-cleat");
  EXPECT_FALSE(at.at("ringtire_version").get<std::string>().empty());
  EXPECT_THAT(at.at("command_line").get<std::string>(), HasSubstr("cleat --preset bohm"));
  EXPECT_EQ(at.at("preset"), "bohm");
  const nlohmann::json& in = c.h5.at("inputs_attrs");
  EXPECT_THAT(in.at("road").get<std::string>(), HasSubstr("rectangular cleat 0.01 m x 0.02 m"));
  EXPECT_THAT(in.at("contact").get<std::string>(), HasSubstr("Case II"));
  EXPECT_THAT(c.h5.at("parameters").dump(), HasSubstr("\"EA\""));
}

TEST(CleatHdf5, QuarterCarFileHoldsItsOwnColumnsAndTheIntervalsNotValid) {
  // the quarter car on a light load: its columns, and the intervals the summary counts
  const Compared c = run_and_compare(
      "cleat_h5_qc",
      "--case 3 --shape half-cosine --height 0.03 --length 0.3 --speed 10 --load 300");
  // t_s road_m Fz_road_N Fz_suspension_N Fx_N z_axle_m z_body_m valid, f_hz omega_rad_s
  // road_m_s Fz_road_N_s Fz_suspension_N_s Fx_N_s z_axle_m_s z_body_m_s
  expect_columns_match_the_csv(c, 16);
  EXPECT_EQ(c.h5.at("units").at("history/z_body_m"), "m");
  EXPECT_GT(c.summary.at("invalid_intervals").get<double>(), 0.0);
  EXPECT_EQ(c.h5.at("intervals").get<double>(), c.summary.at("invalid_intervals").get<double>());
  EXPECT_THAT(c.h5.at("inputs_attrs").at("case").get<std::string>(), HasSubstr("quarter car"));
}

TEST(CleatHdf5, RefusedRunLeavesNoFileBehind) {
  const std::string dir = test::temp_dir("cleat_h5_refused");
  // a folder that does not exist
  const test::RunResult a =
      test::run_cli("cleat --height 0.01 --length 0.02 --history " + dir + "/none/h.h5");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_THAT(a.err, HasSubstr("--history"));
  // a figure of an unknown kind refuses the run before the HDF5 file is written
  const test::RunResult b = test::run_cli("cleat --height 0.01 --length 0.02 --history " + dir +
                                          "/h.h5 --plot " + dir + "/f.jpg");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr("--plot"));
  // a spectra file in a missing folder: refused before the HDF5 history is written
  const test::RunResult d = test::run_cli("cleat --height 0.01 --length 0.02 --history " + dir +
                                          "/h.h5 --spectra " + dir + "/none/s.csv");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_THAT(d.err, HasSubstr("--spectra"));
  // bad input found after the parsing (the quarter car's mass) also before any file
  const test::RunResult c = test::run_cli("cleat --case 3 --sprung-mass -1 --history " + dir +
                                          "/h.h5 --plot " + dir + "/f.png");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("--sprung-mass"));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << ::testing::PrintToString(left);
}

/// The static deflection at a load, as the command computes it (Ch. 5).
double static_deflection(const TireParams& p, double Omega, double load) {
  ContactOptions co;
  co.Omega_rad_s = Omega;
  return solve_contact_load(p, co, load).d0_m;
}

/// Lints a figure in a folder of its own.
std::vector<report::LintFinding> lint(const report::FigureData& d, const std::string& tag) {
  const std::string dir = test::temp_dir(tag);
  std::ofstream(dir + "/cleat.csv") << report::to_csv(d.table, {});
  return report::lint_figure(dir, "cleat", "cleat", d);
}

TEST(CleatPlot, FigureOfALightLoadShadesTheIntervalsNotValidAndPassesTheLint) {
  const TireParams p = preset("bohm");
  CleatOptions o;
  o.speed_m_s = 10.0;
  const CleatResponse r = cleat_point_contact(p, RoadProfile::cleat(CleatSpec{}), o);
  const CleatValidity v = cleat_validity(r, 300.0, static_deflection(p, r.Omega_rad_s, 300.0));
  ASSERT_FALSE(v.all_valid());
  cli::CleatRun run = cli::case2_run(r, v);
  run.tire = "bohm";
  run.road = "rectangular cleat 0.01 m x 0.02 m";
  run.contact = "point (Case II, fixed axle, modal n-series)";
  run.speed_m_s = 10.0;
  run.load_N = 300.0;
  const report::FigureData d = cli::cleat_figure(run);
  ASSERT_EQ(d.plots.size(), 4u);  // road, F_z, F_x, angular speed
  EXPECT_EQ(d.plots.back().xlabel, "time t [s]");
  // the window covers the passage, the key names the shading
  EXPECT_GE(d.table.rows.back()[0], r.grid.t_passed_s);
  EXPECT_THAT(d.plots.back().curves.back().title, HasSubstr("not valid"));
  EXPECT_THAT(d.plots.front().extra, HasSubstr("set object rect"));
  const auto findings = lint(d, "cleat_plot_lint");
  for (const auto& f : findings) ADD_FAILURE() << f.plot << ": " << f.check << ": " << f.detail;
}

TEST(CleatPlot, QuarterCarFigurePassesTheLint) {
  const TireParams p = preset("bohm");
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.height_m = 0.01;
  c.length_m = 0.5;
  CleatOptions o;
  o.speed_m_s = 5.0;
  const QuarterCarResponse r = quarter_car_point_contact(p, RoadProfile::cleat(c), o, {});
  std::vector<double> change(r.t_s.size());
  for (std::size_t i = 0; i < r.t_s.size(); ++i) change[i] = r.road_m[i] - r.z_axle_m[i];
  const CleatValidity v = cleat_validity(r.t_s, change, r.Fz_road_N, 3000.0, 0.0188);
  cli::CleatRun run = cli::quarter_car_run(r, v);
  run.tire = "bohm";
  run.road = "half-cosine cleat 0.01 m x 0.5 m";
  run.speed_m_s = 5.0;
  run.load_N = 3000.0;
  const report::FigureData d = cli::cleat_figure(run);
  ASSERT_EQ(d.plots.size(), 3u);  // road, forces, displacements
  const auto findings = lint(d, "cleat_plot_lint_qc");
  for (const auto& f : findings) ADD_FAILURE() << f.plot << ": " << f.check << ": " << f.detail;
}

TEST(CleatPlot, CommandWritesThePngAndTheSvgItIsAskedFor) {
  const std::string dir = test::temp_dir("cleat_plot");
  for (const std::string kind : {"png", "svg"}) {
    const std::string fig = dir + "/f." + kind;
    const test::RunResult r = test::run_cli(
        "cleat --height 0.01 --length 0.02 --speed 10 --f-max 1000 --history /dev/null "
        "--output /dev/null --plot " +
        fig);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string bytes = read_file(fig);
    if (kind == "png") {
      EXPECT_EQ(bytes.substr(1, 3), "PNG");
    } else {
      EXPECT_THAT(bytes, HasSubstr("<svg"));
      EXPECT_THAT(bytes, HasSubstr("rad/s"));
    }
  }
  // nothing else is left beside the figures (the rendering folder is removed)
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"f.png", "f.svg"}));
}

TEST(CleatPlot, UnknownFigureExtensionIsRefusedNamingTheAllowedOnes) {
  const test::RunResult r = test::run_cli("cleat --history /dev/null --plot fig.pdf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--plot 'fig.pdf'"));
  EXPECT_THAT(r.err, HasSubstr(".png, .svg"));
}

TEST(QuarterCarSpectra, SpectrumOfTheRoadForceIsTheQuarterCarFunctionTimesTheRoadSpectrum) {
  const TireParams p = preset("bohm");
  CleatOptions o;
  o.speed_m_s = 10.0;
  const QuarterCar car;
  const QuarterCarResponse r =
      quarter_car_point_contact(p, RoadProfile::cleat(CleatSpec{}), o, car);
  ASSERT_TRUE(r.finite);
  ASSERT_EQ(r.f_hz.size(), r.t_s.size() / 2 + 1);
  FrfOptions fo = o.frf;
  fo.Omega_rad_s = r.Omega_rad_s;
  const FrfModel model(p, fo);
  FrfWorkspace ws(model);
  // the free system of Eq. (6.12), (V, W, Theta_r, X, Z) from (P_v, P_w, T, F_x, F_z); the
  // elements not named vanish
  const std::array<const char*, 13> names = {"H11", "H12", "H13", "H14", "H21", "H22", "H25",
                                             "H31", "H33", "H41", "H44", "H52", "H55"};
  std::vector<const FunctionInfo*> fns;
  for (const char* n : names) fns.push_back(find_function(n));
  for (std::size_t k : {std::size_t{20}, std::size_t{100}, std::size_t{500}, std::size_t{2000}}) {
    const double omega = 2.0 * std::numbers::pi * r.f_hz[k];
    std::vector<cdouble> h(names.size());
    ASSERT_TRUE(evaluate_named(model, ws, omega, fns, Quantity::receptance, h));
    Eigen::Matrix<cdouble, 5, 5> H = Eigen::Matrix<cdouble, 5, 5>::Zero();
    for (std::size_t i = 0; i < names.size(); ++i) H(names[i][1] - '1', names[i][2] - '1') = h[i];
    // the suspension's impedance at the wheel centre, F_z = -D_s Z (docs/cleat.md)
    const cdouble Ks(car.stiffness_N_per_m, omega * car.damping_N_s_per_m);
    const cdouble mw2 = omega * omega * car.sprung_mass_kg;
    const cdouble Ds = -mw2 * Ks / (Ks - mw2);
    // unknowns (P_v, P_w, F_x, F_z), T = 0, per unit road height (W = -1): V = 0, W = -1,
    // X = 0 and Z = -F_z / D_s, the rows of H on the force columns 0, 1, 3, 4
    const std::array<int, 4> force = {0, 1, 3, 4};
    Eigen::Matrix<cdouble, 4, 4> A;
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 4; ++col) A(row, col) = H(force[row], force[col]);
    }
    A(3, 3) += 1.0 / Ds;
    Eigen::Matrix<cdouble, 4, 1> b(0.0, -1.0, 0.0, 0.0);
    const Eigen::Matrix<cdouble, 4, 1> f = A.fullPivLu().solve(b);
    // the batched kernel against the scalar path (1e-13) through a 4 x 4 solve of the
    // constrained system and the receptance coupling of the command (measured: 1e-15 N s)
    constexpr double kSpectrumTol = 1e-9;
    const double road = r.road_spectrum_m_s[k];
    EXPECT_NEAR(r.Fz_road_spectrum_N_s[k], std::abs(f(1)) * road,
                kSpectrumTol * r.Fz_road_spectrum_N_s[k])
        << "f = " << r.f_hz[k] << " Hz";
    EXPECT_NEAR(r.Fz_suspension_spectrum_N_s[k], std::abs(f(3)) * road,
                kSpectrumTol * r.Fz_suspension_spectrum_N_s[k])
        << "f = " << r.f_hz[k] << " Hz";
  }
}

}  // namespace
}  // namespace ringtire
