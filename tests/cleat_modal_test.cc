// The enveloping cleat test with the modal ring (cleat_patch_contact_modal, Eq. 6.10 between the
// patch cells): the rotational symmetry its n-series rest on, the point-contact limit of one stiff
// cell (Eqs. 7.17-7.19), the direct solver's patch route on the same cells converging to it at the
// second order of its scheme, and the enveloping property.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include <ringtire/cleat.h>
#include <ringtire/direct.h>
#include <ringtire/road.h>
#include <ringtire/transfer.h>
#include "tests/cleat_test_support.h"
#include "tests/test_support.h"

namespace ringtire {
namespace {

double peak_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    m = std::max(m, std::abs(a[i] - b[i]));
  }
  return m;
}

// The route evaluates the ring block of T(phi_i, phi_j) once per offset phi_i - phi_j, the wheel
// rows at phi = phi0 = phi_j and the wheel columns at phi = phi0 = phi_i: the free tire-wheel
// system is symmetric under a rotation of both points, the wheel's response to a ring force
// depends on the force's point only, the ring's response to a wheel force on the response's
// point only, and the wheel block on neither. Each must hold to the rounding of the n-series.
TEST(CleatModal, BlocksOfTBetweenTwoCellsDependOnlyOnWhatTheRouteAssumes) {
  const TireParams p = preset("bohm");
  constexpr double kSymmetryTol = 1e-11;  // relative to the block's largest element
  const auto at = [&](FrfOptions o, double phi, double phi0) {
    o.phi_rad = phi;
    o.phi0_rad = phi0;
    return FrfModel(p, o);
  };
  const auto expect_block = [&](const Matrix5c& a, const Matrix5c& b, int r, int c, int rows,
                                int cols, const std::string& what) {
    const double scale = a.block(r, c, rows, cols).cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0) << what;
    EXPECT_LT((a.block(r, c, rows, cols) - b.block(r, c, rows, cols)).cwiseAbs().maxCoeff(),
              kSymmetryTol * scale)
        << what;
  };
  for (const RingType ring : {RingType::inextensible, RingType::extensible}) {
    FrfOptions o;
    o.ring = ring;
    o.Omega_rad_s = 40.0;
    o.damping = ring == RingType::extensible ? DampingModel::local : DampingModel::thesis;
    const double phi_i = kContactPointRad + 0.07, phi_j = kContactPointRad - 0.12;
    const FrfModel pair = at(o, phi_i, phi_j);
    const FrfModel offset = at(o, kContactPointRad + (phi_i - phi_j), kContactPointRad);
    const FrfModel cell_i = at(o, phi_i, phi_i), cell_j = at(o, phi_j, phi_j);
    FrfWorkspace ws(pair);
    for (const double w : {3.0, 400.0, 1500.0}) {
      TransferMatrix tp, to, ti, tj;
      evaluate_transfer(pair, ws, w, tp);
      evaluate_transfer(offset, ws, w, to);
      evaluate_transfer(cell_i, ws, w, ti);
      evaluate_transfer(cell_j, ws, w, tj);
      const std::string at_w = std::string(to_string(ring)) + " at " + std::to_string(w);
      expect_block(tp.T, to.T, 0, 0, 2, 2, "ring block, " + at_w);
      expect_block(tp.T, ti.T, 0, 3, 2, 2, "ring rows, wheel columns (phi_i), " + at_w);
      expect_block(tp.T, tj.T, 2, 0, 3, 2,
                   "wheel rows (theta, x, z), ring columns (phi_j), " + at_w);
      expect_block(tp.T, ti.T, 2, 3, 3, 2, "wheel block, " + at_w);
    }
  }
}

// One cell under the contact point on a tread much stiffer than the ring holds the ring's v and w
// there to the road's: Case II's point contact V = 0, W = -z (Eqs. 7.17-7.19).
TEST(CleatModal, OneStiffCellUnderTheContactPointGivesThePointContactOfCaseTwo) {
  const TireParams p = preset("bohm");
  constexpr int kGrid = 360;
  const double h = 2.0 * std::numbers::pi / kGrid;
  ContactPatch cell;
  cell.phi_f_rad = -0.4 * h;
  cell.phi_r_rad = 0.4 * h;
  const double L = p.R * 0.8 * h;
  // the tread against the ring's point stiffness ~2e5 N/m: a compliance ratio of 2e-8
  cell.k2 = 1e13 / L;
  cell.kt = 1e13 / L;
  CleatSpec c;
  c.height_m = 0.01;
  c.length_m = 0.02;
  CleatOptions o;
  o.speed_m_s = 10.0;
  o.f_max_hz = 2000.0;
  const RoadProfile road = RoadProfile::cleat(c);
  const CleatResponse env = cleat_patch_contact_modal(p, road, o, cell, kGrid);
  const CleatResponse point = cleat_point_contact(p, road, o);
  ASSERT_TRUE(env.finite && point.finite);
  ASSERT_EQ(env.t_s.size(), point.t_s.size());
  // the tread's compliance and the conditioning of the stiff cell system (1e7) each ~1e-8
  constexpr double kPointLimitTol = 1e-6;
  const double peak = peak_abs(point.Fz_N);
  EXPECT_LT(max_diff(env.Fz_N, point.Fz_N), kPointLimitTol * peak);
  EXPECT_LT(max_diff(env.Fx_N, point.Fx_N), kPointLimitTol * peak);
  EXPECT_LT(max_diff(env.dOmega_rad_s, point.dOmega_rad_s),
            kPointLimitTol * peak_abs(point.dOmega_rad_s));
}

/// The largest difference of F_z, F_x, dOmega between the direct patch route on grid M and the
/// modal one on the same cells (extensible ring, local damping: the direct solver's model),
/// relative to the direct route's peak of each.
struct RouteDifference {
  double Fz = 0.0, Fx = 0.0, dOmega = 0.0;
};
/// The case both route comparisons run: a 10 mm x 0.1 m half-cosine at 10 m/s on the 3000 N
/// patch; the direct solver on grid M with relative damping, the modal one (options_modal) on the
/// extensible ring with local damping, the same model.
struct SmoothBump {
  TireParams p = preset("bohm");
  CleatOptions o, o_modal;
  ContactPatch cp;
  RoadProfile road = RoadProfile::cleat(CleatSpec{});
  DirectOptions d;
};
SmoothBump smooth_bump(int grid) {
  SmoothBump b;
  b.o.speed_m_s = 10.0;
  b.o.f_max_hz = 1000.0;  // the bump's spectrum ends near 300 Hz
  b.o_modal = b.o;
  b.o_modal.frf.ring = RingType::extensible;
  b.o_modal.frf.damping = DampingModel::local;
  b.cp = contact_patch_from_load(b.p, b.o.Omega_rad_s(b.p), 3000.0);
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.height_m = 0.01;
  c.length_m = 0.1;
  b.road = RoadProfile::cleat(c);
  b.d.grid = grid;
  b.d.damping = relative_damping(b.p);
  return b;
}

RouteDifference direct_against_modal(int grid) {
  const auto [p, o, o_modal, cp, road, d] = smooth_bump(grid);
  const CleatResponse dir = cleat_patch_contact(p, road, o, d, cp);
  const CleatResponse mod = cleat_patch_contact_modal(p, road, o_modal, cp, grid);
  EXPECT_TRUE(dir.finite && mod.finite);
  EXPECT_EQ(dir.t_s.size(), mod.t_s.size());
  return {max_diff(dir.Fz_N, mod.Fz_N) / peak_abs(dir.Fz_N),
          max_diff(dir.Fx_N, mod.Fx_N) / peak_abs(dir.Fx_N),
          max_diff(dir.dOmega_rad_s, mod.dOmega_rad_s) / peak_abs(dir.dOmega_rad_s)};
}

TEST(CleatModal, DirectPatchRouteConvergesToTheModalOneAtSecondOrder) {
  const RouteDifference coarse = direct_against_modal(360), fine = direct_against_modal(720);
  // the central differences of the direct ring err by O(h^2): halving h divides the difference
  // by 4 (measured 3.9-4.0); 3.5 leaves room for the O(h^4) term
  constexpr double kMinRatio = 3.5;
  EXPECT_GT(coarse.Fz / fine.Fz, kMinRatio) << coarse.Fz << " " << fine.Fz;
  EXPECT_GT(coarse.Fx / fine.Fx, kMinRatio) << coarse.Fx << " " << fine.Fx;
  EXPECT_GT(coarse.dOmega / fine.dOmega, kMinRatio) << coarse.dOmega << " " << fine.dOmega;
  // and on the fine grid (a cell of 2.4 mm) the routes agree within 0.2 % of the peak
  constexpr double kFineGridTol = 2e-3;
  EXPECT_LT(fine.Fz, kFineGridTol);
  EXPECT_LT(fine.Fx, kFineGridTol);
  EXPECT_LT(fine.dOmega, kFineGridTol);
}

// The thesis's in-extensible ring through the patch: a cleat shorter than the patch is enveloped
// (a lower peak than the point contact of the same ring) over the length of patch + cleat.
TEST(CleatModal, CleatShorterThanThePatchGivesALowerPeakOverTheLengthOfPatchPlusCleat) {
  const ShortCleat s = short_cleat();
  constexpr int kGrid = 180;  // a cell of 9.5 mm
  expect_enveloped(s, cleat_patch_contact_modal(s.p, s.road, s.o, s.patch, kGrid),
                   cleat_point_contact(s.p, s.road, s.o));
}

/// The quarter car's counterpart of direct_against_modal: the largest difference of the road
/// force, F_x and the axle's displacement, relative to the direct route's peak of each.
struct QuarterCarDifference {
  double Fz_road = 0.0, Fz_suspension = 0.0, Fx = 0.0, z_axle = 0.0, z_body = 0.0;
};
QuarterCarDifference quarter_car_direct_against_modal(int grid) {
  SmoothBump b = smooth_bump(grid);
  // the body settles slowly: both routes on the same periodic record
  b.o.max_samples = b.o_modal.max_samples = 4096;
  const auto& [p, o, o_modal, cp, road, d] = b;
  const QuarterCar car;
  const QuarterCarResponse dir = quarter_car_patch_contact(p, road, o, d, cp, car);
  const QuarterCarResponse mod = quarter_car_patch_contact_modal(p, road, o_modal, cp, grid, car);
  EXPECT_TRUE(dir.finite && mod.finite);
  EXPECT_EQ(dir.t_s.size(), mod.t_s.size());
  return {max_diff(dir.Fz_road_N, mod.Fz_road_N) / peak_abs(dir.Fz_road_N),
          max_diff(dir.Fz_suspension_N, mod.Fz_suspension_N) / peak_abs(dir.Fz_suspension_N),
          max_diff(dir.Fx_N, mod.Fx_N) / peak_abs(dir.Fx_N),
          max_diff(dir.z_axle_m, mod.z_axle_m) / peak_abs(dir.z_axle_m),
          max_diff(dir.z_body_m, mod.z_body_m) / peak_abs(dir.z_body_m)};
}

TEST(CleatModal, DirectQuarterCarPatchRouteConvergesToTheModalOneAtSecondOrder) {
  const QuarterCarDifference coarse = quarter_car_direct_against_modal(360),
                             fine = quarter_car_direct_against_modal(720);
  constexpr double kMinRatio = 3.5;  // O(h^2), as for the fixed axle
  EXPECT_GT(coarse.Fz_road / fine.Fz_road, kMinRatio) << coarse.Fz_road << " " << fine.Fz_road;
  EXPECT_GT(coarse.Fx / fine.Fx, kMinRatio) << coarse.Fx << " " << fine.Fx;
  EXPECT_GT(coarse.z_axle / fine.z_axle, kMinRatio) << coarse.z_axle << " " << fine.z_axle;
  EXPECT_GT(coarse.Fz_suspension / fine.Fz_suspension, kMinRatio)
      << coarse.Fz_suspension << " " << fine.Fz_suspension;
  EXPECT_GT(coarse.z_body / fine.z_body, kMinRatio) << coarse.z_body << " " << fine.z_body;
  // the road force is the tread's, set by the ring's local deformation under the cells, which
  // the grid resolves less well than the axle's force (measured 2.8e-3 against 1.1e-3)
  constexpr double kFineGridTol = 4e-3;
  EXPECT_LT(fine.Fz_road, kFineGridTol);
  EXPECT_LT(fine.Fx, kFineGridTol);
  EXPECT_LT(fine.z_axle, kFineGridTol);
  EXPECT_LT(fine.Fz_suspension, kFineGridTol);
  EXPECT_LT(fine.z_body, kFineGridTol);
}

/// v less its mean over the record.
std::vector<double> demeaned(std::vector<double> v) {
  double mean = 0.0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  for (double& x : v) x -= mean;
  return v;
}

// A huge sprung mass on a stiff spring holds the axle: the force the suspension carries and F_x
// are the fixed axle's (D_s -> infinity in S). The record's zero bins differ (the free quarter
// car follows the mean road as a rigid body, the fixed axle carries it), which shifts each
// history by a constant: compared about their means.
TEST(CleatModal, QuarterCarOnAHugeStiffSuspensionGivesTheFixedAxleForces) {
  const TireParams p = preset("bohm");
  CleatSpec c;
  c.height_m = 0.01;
  c.length_m = 0.02;
  const RoadProfile road = RoadProfile::cleat(c);
  CleatOptions o;
  o.speed_m_s = 10.0;
  o.f_max_hz = 2000.0;
  const ContactPatch cp = contact_patch_from_load(p, o.Omega_rad_s(p), 3000.0);
  constexpr int kGrid = 180;
  const CleatResponse fixed = cleat_patch_contact_modal(p, road, o, cp, kGrid);
  const QuarterCar car = axle_holding_car();
  o.max_samples = fixed.grid.samples;  // the body does not settle: the fixed axle's record
  const QuarterCarResponse qc = quarter_car_patch_contact_modal(p, road, o, cp, kGrid, car);
  ASSERT_TRUE(qc.finite && fixed.finite);
  ASSERT_EQ(qc.t_s.size(), fixed.t_s.size());
  // as for point contact (HugeSprungMassOnAStiffSpringGivesTheFixedAxleForces): the body's
  // bounce on the tire, sqrt(k_tire / m_b) ~ 0.35 rad/s, stays below 1e-3 of the peak
  const double peak = peak_abs(fixed.Fz_N);
  constexpr double kFixedAxleTol = 1e-3;
  EXPECT_LT(max_diff(demeaned(qc.Fz_suspension_N), demeaned(fixed.Fz_N)), kFixedAxleTol * peak);
  EXPECT_LT(max_diff(demeaned(qc.Fx_N), demeaned(fixed.Fx_N)), kFixedAxleTol * peak);
  constexpr double kAxleTol_m = 1e-6;  // against the cleat's 1e-2 m
  EXPECT_LT(peak_abs(demeaned(qc.z_axle_m)), kAxleTol_m);
}

// `ringtire cleat --contact patch` (the modal solver by default) prints the library's modal
// enveloping peaks, on the fixed axle and on the quarter car.
TEST(CleatModalCli, PatchContactOnTheModalSolverIsTheLibrarysModalEnveloping) {
  const CliBump b;
  const std::string args = std::string("cleat --contact patch ") + b.cli_args +
                           " --format json --history " + test::temp_dir("cleat_modal_cli") +
                           "/h.csv";
  const test::RunResult two = test::run_cli(args);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const auto j2 = nlohmann::json::parse(two.out);
  const CleatResponse ref2 = cleat_patch_contact_modal(b.p, b.road, b.o, b.patch, b.grid);
  ASSERT_TRUE(ref2.finite);
  EXPECT_DOUBLE_EQ(j2.at("Fz_max_N").get<double>(),
                   *std::max_element(ref2.Fz_N.begin(), ref2.Fz_N.end()));
  EXPECT_DOUBLE_EQ(j2.at("Fx_max_N").get<double>(),
                   *std::max_element(ref2.Fx_N.begin(), ref2.Fx_N.end()));
  const test::RunResult three = test::run_cli(args + " --case 3");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  const auto j3 = nlohmann::json::parse(three.out);
  const QuarterCarResponse ref3 =
      quarter_car_patch_contact_modal(b.p, b.road, b.o, b.patch, b.grid, QuarterCar{});
  ASSERT_TRUE(ref3.finite);
  EXPECT_DOUBLE_EQ(j3.at("Fz_road_max_N").get<double>(),
                   *std::max_element(ref3.Fz_road_N.begin(), ref3.Fz_road_N.end()));
  EXPECT_DOUBLE_EQ(j3.at("Fz_suspension_max_N").get<double>(),
                   *std::max_element(ref3.Fz_suspension_N.begin(), ref3.Fz_suspension_N.end()));
}

// `--solver direct` keeps the direct solver's enveloping on the fixed axle.
TEST(CleatModalCli, PatchContactOnTheDirectSolverIsTheLibrarysDirectEnveloping) {
  const CliBump b;
  const test::RunResult r =
      test::run_cli(std::string("cleat --contact patch --solver direct ") + b.cli_args +
                    " --format json --history " + test::temp_dir("cleat_direct_cli") + "/h.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  DirectOptions d;
  d.grid = b.grid;
  d.damping = relative_damping(b.p);
  const CleatResponse ref = cleat_patch_contact(b.p, b.road, b.o, d, b.patch);
  ASSERT_TRUE(ref.finite);
  EXPECT_DOUBLE_EQ(j.at("Fz_max_N").get<double>(),
                   *std::max_element(ref.Fz_N.begin(), ref.Fz_N.end()));
  EXPECT_DOUBLE_EQ(j.at("Fx_max_N").get<double>(),
                   *std::max_element(ref.Fx_N.begin(), ref.Fx_N.end()));
}

// A grid that puts more cells on the patch than the dense modal system takes is refused before
// any n-series is built, naming the grid and the way out.
TEST(CleatModalCli, GridWithTooManyPatchCellsForTheModalRouteIsRefused) {
  const test::RunResult r = test::run_cli("cleat --contact patch --grid 20000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("option 'grid' (number of grid points M) = 20000 puts"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("at most 500"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("direct solver"), std::string::npos) << r.err;
}

TEST(CleatModalCli, MaxSamplesOutsideItsRangeIsRefusedNamingIt) {
  const test::RunResult r = test::run_cli("cleat --max-samples 100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-samples"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("max samples = 100 is out of range: allowed [1024, 16777216] samples"),
            std::string::npos)
      << r.err;
}

TEST(CleatModal, GridOutsideItsRangeIsRefusedNamingIt) {
  const TireParams p = preset("bohm");
  const ContactPatch patch = contact_patch_from_load(p, 0.0, 3000.0);
  CleatSpec c;
  try {
    (void)cleat_patch_contact_modal(p, RoadProfile::cleat(c), CleatOptions{}, patch, 8);
    FAIL() << "grid 8 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'grid'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[16, 2000000]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ringtire
