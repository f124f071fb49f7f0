// Road profiles: cleats and sampled profiles (solver/include/ringtire/road.h).
#include <ringtire/road.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include <ringtire/params.h>
#include "solver/number_text.h"

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;
/// Sub-intervals of mean_height_m: a sample of width dt v of a cleat edge is averaged over 32
/// points, so the sampled road keeps the cleat's area to 1/32 of one sample's.
constexpr int kMeanPoints = 32;

std::string num(double v) { return number_text(v, 6); }

void check_range(const char* field, double v, const char* unit, double lo, double hi,
                 bool lo_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    throw InputError(std::string(field) + " = " + num(v) + " " + unit +
                     " is out of range: allowed " + (lo_open ? "(" : "[") + num(lo) + ", " +
                     num(hi) + "] " + unit);
  }
}

/// A data line "a,b" of two numbers (blanks around them allowed): true and a, b; false otherwise.
bool two_numbers(const std::string& line, double& a, double& b) {
  const auto comma = line.find(',');
  if (comma == std::string::npos) return false;
  const std::string sa = line.substr(0, comma), sb = line.substr(comma + 1);
  char* end_a = nullptr;
  char* end_b = nullptr;
  a = std::strtod(sa.c_str(), &end_a);
  b = std::strtod(sb.c_str(), &end_b);
  const auto rest_blank = [](const char* p) {
    while (*p == ' ' || *p == '\t') ++p;
    return *p == '\0';
  };
  return end_a != sa.c_str() && rest_blank(end_a) && end_b != sb.c_str() && rest_blank(end_b);
}

}  // namespace

const char* to_string(CleatShape s) {
  switch (s) {
    case CleatShape::rectangular:
      return "rectangular";
    case CleatShape::trapezoidal:
      return "trapezoidal";
    case CleatShape::half_cosine:
      return "half-cosine";
  }
  return "?";
}

CleatShape parse_cleat_shape(std::string_view name) {
  for (CleatShape s : {CleatShape::rectangular, CleatShape::trapezoidal, CleatShape::half_cosine}) {
    if (name == to_string(s)) return s;
  }
  throw InputError("--shape '" + std::string(name) +
                   "' is not a cleat shape: valid are rectangular, trapezoidal, half-cosine");
}

void CleatSpec::validate() const {
  check_range("cleat height", height_m, "m", 0.0, kMaxCleatHeight_m, true);
  check_range("cleat length", length_m, "m", 0.0, kMaxCleatLength_m, true);
  if (shape == CleatShape::rectangular) {
    check_range("cleat edge radius", edge_radius_m, "m", 0.0, std::min(height_m, 0.5 * length_m),
                false);
  }
  if (shape == CleatShape::trapezoidal) {
    check_range("cleat ramp length", ramp_m, "m", 0.0, 0.5 * length_m, true);
  }
}

RoadProfile RoadProfile::cleat(const CleatSpec& spec) {
  spec.validate();
  RoadProfile p;
  p.kind_ = Kind::cleat;
  p.spec_ = spec;
  p.start_ = 0.0;
  p.end_ = spec.length_m;
  p.max_height_ = spec.height_m;
  switch (spec.shape) {
    case CleatShape::rectangular:
      p.feature_ = spec.edge_radius_m > 0.0 ? spec.edge_radius_m : spec.length_m;
      break;
    case CleatShape::trapezoidal:
      p.feature_ = spec.ramp_m;
      break;
    case CleatShape::half_cosine:
      p.feature_ = spec.length_m;
      break;
  }
  p.description_ = std::string(to_string(spec.shape)) + " cleat " + num(spec.height_m) + " m x " +
                   num(spec.length_m) + " m";
  return p;
}

RoadProfile RoadProfile::samples(std::vector<double> x_m, std::vector<double> z_m, double taper_m) {
  if (x_m.size() < 2 || x_m.size() != z_m.size()) {
    throw InputError("road profile: " + std::to_string(x_m.size()) + " x and " +
                     std::to_string(z_m.size()) +
                     " z samples: allowed at least 2 of each, as many");
  }
  double spacing = INFINITY;
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    if (!std::isfinite(x_m[i]) || !std::isfinite(z_m[i]) || std::abs(z_m[i]) > kMaxCleatHeight_m) {
      throw InputError("road profile sample " + std::to_string(i + 1) + ": (" + num(x_m[i]) +
                       " m, " + num(z_m[i]) +
                       " m): allowed finite x and |z| <= " + num(kMaxCleatHeight_m) + " m");
    }
    if (i > 0) {
      if (!(x_m[i] > x_m[i - 1])) {
        throw InputError("road profile sample " + std::to_string(i + 1) + ": x = " + num(x_m[i]) +
                         " m is not above the previous x = " + num(x_m[i - 1]) +
                         " m: x must increase strictly");
      }
      spacing = std::min(spacing, x_m[i] - x_m[i - 1]);
    }
  }
  const double span = x_m.back() - x_m.front();
  check_range("--taper", taper_m, "m", 0.0, 0.5 * span, false);
  RoadProfile p;
  p.kind_ = Kind::samples;
  p.start_ = x_m.front();
  p.end_ = x_m.back();
  p.feature_ = spacing;
  p.taper_ = taper_m;
  p.x_ = std::move(x_m);
  p.z_ = std::move(z_m);
  double hmax = 0.0;
  for (double z : p.z_) hmax = std::max(hmax, z);
  p.max_height_ = hmax;
  p.description_ =
      "road profile of " + std::to_string(p.x_.size()) + " samples over " + num(span) + " m";
  return p;
}

RoadProfile RoadProfile::from_csv_text(const std::string& text, const std::string& name,
                                       double taper_m) {
  std::istringstream in(text);
  std::string line;
  std::vector<double> x, z;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    double xv = 0.0, zv = 0.0;
    const bool ok = two_numbers(line, xv, zv);
    if (!ok) {
      if (x.empty() && line.find("x") != std::string::npos) continue;  // the header line
      throw InputError(name + " line " + std::to_string(line_no) + ": '" + line +
                       "' is not 'x_m,z_m' (two numbers in m)");
    }
    x.push_back(xv);
    z.push_back(zv);
  }
  try {
    return samples(std::move(x), std::move(z), taper_m);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

double RoadProfile::raw_height(double x) const {
  if (x <= start_ || x >= end_) return 0.0;
  if (kind_ == Kind::samples) {
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - x_.begin());  // x_[i-1] <= x < x_[i]
    const double t = (x - x_[i - 1]) / (x_[i] - x_[i - 1]);
    double z = z_[i - 1] + t * (z_[i] - z_[i - 1]);
    if (taper_ > 0.0) {
      // cosine (Tukey) taper: the measured profile fades in and out over taper_m
      const double d = std::min(x - start_, end_ - x);
      if (d < taper_) z *= 0.5 * (1.0 - std::cos(kPi * d / taper_));
    }
    return z;
  }
  const double h = spec_.height_m, L = spec_.length_m;
  switch (spec_.shape) {
    case CleatShape::rectangular: {
      const double r = spec_.edge_radius_m;
      const double d = std::min(x, L - x);  // distance from the nearer edge
      if (r <= 0.0 || d >= r) return h;
      // a quarter circle of radius r at the corner: z = h - r + sqrt(r^2 - (r - d)^2)
      return h - r + std::sqrt(std::max(0.0, r * r - (r - d) * (r - d)));
    }
    case CleatShape::trapezoidal: {
      const double d = std::min(x, L - x);
      return d >= spec_.ramp_m ? h : h * d / spec_.ramp_m;
    }
    case CleatShape::half_cosine:
      return 0.5 * h * (1.0 - std::cos(2.0 * kPi * x / L));
  }
  return 0.0;
}

double RoadProfile::height_m(double x) const {
  return scale_ * raw_height(reversed_ ? start_ + end_ - x : x);
}

double RoadProfile::mean_height_m(double a, double b) const {
  if (b <= start_ || a >= end_) return 0.0;
  // midpoint rule on kMeanPoints sub-intervals
  double sum = 0.0;
  const double w = (b - a) / kMeanPoints;
  for (int k = 0; k < kMeanPoints; ++k) sum += height_m(a + (k + 0.5) * w);
  return sum / kMeanPoints;
}

RoadProfile RoadProfile::reversed() const {
  RoadProfile p = *this;
  p.reversed_ = !reversed_;
  return p;
}

RoadProfile RoadProfile::described(std::string text) const {
  RoadProfile p = *this;
  p.description_ = std::move(text);
  return p;
}

RoadProfile RoadProfile::scaled(double factor) const {
  RoadProfile p = *this;
  p.scale_ *= factor;
  p.max_height_ *= factor;
  return p;
}

double iso8608_gd0_m3(char road_class) {
  if (road_class < 'A' || road_class > 'H') {
    throw InputError(std::string("ISO 8608 road class '") + road_class +
                     "' is not a class: allowed A, B, C, D, E, F, G, H");
  }
  return 16e-6 * std::pow(4.0, road_class - 'A');  // ISO 8608 Table 1, geometric means
}

double iso8608_psd_m3(char road_class, double n) {
  const double r = n / kIsoN0_cycles_per_m;
  return iso8608_gd0_m3(road_class) / (r * r);  // G_d(n) = G_d(n0) (n / n0)^-2
}

RoadPsd RoadPsd::iso8608(char road_class) {
  iso8608_gd0_m3(road_class);
  RoadPsd r;
  r.road_class_ = road_class;
  r.description_ = std::string("ISO 8608 class ") + road_class;
  return r;
}

RoadPsd RoadPsd::table(std::vector<double> n, std::vector<double> gd, std::string description) {
  if (n.size() < 2 || n.size() != gd.size()) {
    throw InputError("road PSD: " + std::to_string(n.size()) + " n and " +
                     std::to_string(gd.size()) +
                     " G_d values: allowed at least 2 points (n, G_d), as many of each");
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string point = "road PSD point " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(n[i]) || !(n[i] > 0.0)) {
      throw InputError(point + "n = " + num(n[i]) +
                       " cycles/m is not a positive finite spatial frequency");
    }
    if (i > 0 && !(n[i] > n[i - 1])) {
      throw InputError(point + "n = " + num(n[i]) + " cycles/m is not above the previous n = " +
                       num(n[i - 1]) + " cycles/m: n must increase strictly");
    }
    if (!std::isfinite(gd[i]) || gd[i] < 0.0) {
      throw InputError(point + "G_d = " + num(gd[i]) +
                       " m^3 is out of range: allowed G_d >= 0 m^3");
    }
  }
  RoadPsd r;
  r.n_ = std::move(n);
  r.gd_ = std::move(gd);
  r.description_ = std::move(description);
  return r;
}

RoadPsd RoadPsd::from_csv_text(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::vector<double> n, gd;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    double nv = 0.0, gv = 0.0;
    const bool ok = two_numbers(line, nv, gv);
    const std::string where = name + " line " + std::to_string(line_no) + ": ";
    if (!ok) {
      if (n.empty() && line.find('n') != std::string::npos) continue;  // the header line
      throw InputError(where + "'" + line +
                       "' is not 'n_cycles_per_m,Gd_m3' (two numbers: cycles/m, m^3)");
    }
    if (!std::isfinite(nv) || !(nv > 0.0)) {
      throw InputError(where + "n = " + num(nv) +
                       " cycles/m is out of range: allowed a positive finite spatial frequency");
    }
    if (!n.empty() && !(nv > n.back())) {
      throw InputError(where + "n = " + num(nv) + " cycles/m is not above the previous n = " +
                       num(n.back()) + " cycles/m: n must increase strictly");
    }
    if (!std::isfinite(gv) || gv < 0.0) {
      throw InputError(where + "G_d = " + num(gv) + " m^3 is out of range: allowed G_d >= 0 m^3");
    }
    n.push_back(nv);
    gd.push_back(gv);
  }
  if (n.size() < 2) {
    throw InputError(name + ": " + std::to_string(n.size()) +
                     " line(s) of 'n_cycles_per_m,Gd_m3': allowed at least 2");
  }
  return table(std::move(n), std::move(gd), "road PSD " + name);
}

double RoadPsd::gd_m3(double n) const {
  if (road_class_ != 0) return iso8608_psd_m3(road_class_, n);
  if (!(n >= n_.front() && n <= n_.back())) return 0.0;  // outside the table's band
  const auto it = std::upper_bound(n_.begin(), n_.end(), n);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - n_.begin()),
                                              n_.size() - 1);  // n_[i-1] <= n <= n_[i]
  const double g0 = gd_[i - 1], g1 = gd_[i];
  if (g0 > 0.0 && g1 > 0.0) {
    // log-log: G_d = G_0 (n / n_0)^s, s = ln(G_1 / G_0) / ln(n_1 / n_0)
    const double s = std::log(g1 / g0) / std::log(n_[i] / n_[i - 1]);
    return g0 * std::pow(n / n_[i - 1], s);
  }
  return g0 + (g1 - g0) * (n - n_[i - 1]) / (n_[i] - n_[i - 1]);  // next to a zero: linear
}

double RoadPsd::n_first_cycles_per_m() const { return road_class_ != 0 ? 0.0 : n_.front(); }
double RoadPsd::n_last_cycles_per_m() const { return road_class_ != 0 ? INFINITY : n_.back(); }

void IsoRoadSpec::validate() const {
  iso8608_gd0_m3(road_class);
  validate_band();
}

void IsoRoadSpec::validate_band() const {
  check_range("road length", length_m, "m", 0.0, 1e5, true);
  check_range("road sample spacing", spacing_m, "m", 0.0, 0.25 * length_m, true);
  check_range("n_min", n_min_cycles_per_m, "cycles/m", 0.0, 1e3, true);
  check_range("n_max", n_max_cycles_per_m, "cycles/m", n_min_cycles_per_m,
              std::nextafter(0.5 / spacing_m, 0.0), true);
  if (length_m / spacing_m > 5e7) {
    throw InputError("road length / sample spacing = " + num(length_m / spacing_m) +
                     " samples is out of range: allowed at most 5e7");
  }
}

namespace {
/// The harmonics i of an ISO road: n_i = i / length in [n_min, n_max].
std::pair<long, long> iso_harmonics(const IsoRoadSpec& s) {
  return {std::max(1L, static_cast<long>(std::ceil(s.n_min_cycles_per_m * s.length_m))),
          static_cast<long>(std::floor(s.n_max_cycles_per_m * s.length_m))};
}
}  // namespace

double iso8608_mean_square_m2(const IsoRoadSpec& spec) {
  spec.validate();
  return random_road_mean_square_m2(spec, RoadPsd::iso8608(spec.road_class));
}

double random_road_mean_square_m2(const IsoRoadSpec& spec, const RoadPsd& psd) {
  spec.validate_band();
  const auto [i0, i1] = iso_harmonics(spec);
  const double dn = 1.0 / spec.length_m;
  double ms = 0.0;
  for (long i = i1; i >= i0; --i) ms += psd.gd_m3(i * dn) * dn;
  return ms;
}

RoadProfile iso8608_profile(const IsoRoadSpec& spec, double taper_m) {
  spec.validate();
  return random_road_profile(spec, RoadPsd::iso8608(spec.road_class), taper_m)
      .described(std::string("ISO 8608 class ") + spec.road_class + " road of " +
                 num(spec.length_m) + " m, seed " + std::to_string(spec.seed));
}

RoadProfile random_road_profile(const IsoRoadSpec& spec, const RoadPsd& psd, double taper_m) {
  spec.validate_band();
  const auto [i0, i1] = iso_harmonics(spec);
  const double dn = 1.0 / spec.length_m;
  const long n_samples = static_cast<long>(std::floor(spec.length_m / spec.spacing_m)) + 1;
  std::vector<double> x(n_samples), z(n_samples, 0.0);
  for (long k = 0; k < n_samples; ++k) x[k] = k * spec.spacing_m;
  std::mt19937_64 rng(spec.seed);
  for (long i = i0; i <= i1; ++i) {
    // a phase in [0, 2 pi) from the top 53 bits: the same numbers on every platform
    const double phase = 2.0 * kPi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double n = i * dn;
    // z(x) = sum_i sqrt(2 G_d(n_i) dn) cos(2 pi n_i x + phi_i) (each harmonic carries G_d(n_i) dn)
    const double amp = std::sqrt(2.0 * psd.gd_m3(n) * dn);
    if (amp == 0.0) continue;  // outside a table's band: the phase is drawn all the same
    for (long k = 0; k < n_samples; ++k) z[k] += amp * std::cos(2.0 * kPi * n * x[k] + phase);
  }
  return RoadProfile::samples(std::move(x), std::move(z), taper_m)
      .described("road of " + psd.description() + " of " + num(spec.length_m) + " m, seed " +
                 std::to_string(spec.seed));
}

}  // namespace ringtire
