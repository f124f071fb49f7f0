#pragma once
// Road profiles for the cleat and road-input responses (Gong 1993, Sections 7.3.2 and 9.2): a
// cleat on a drum or a flat road, or a measured profile from samples, as the height z(x) of the
// road surface [m] (upward positive) along the travel coordinate x [m]. Outside its support a
// profile is flat (z = 0): the tire stands on the level road before and after it.
//
//   rectangular   z = h on [0, L], corners rounded with the edge radius r (0 <= r <= min(h, L/2))
//   trapezoidal   ramps of length a up and down, the flat top in between (2 a <= L)
//   half_cosine   z = h/2 (1 - cos(2 pi x / L)) on [0, L]: the smooth bump of the same length
//   samples       (x_i, z_i) linear in between, with a cosine taper of the given length at both
//                 ends so that the record starts and ends on the level road

#include <string>
#include <string_view>
#include <vector>

namespace ringtire {

enum class CleatShape { rectangular, trapezoidal, half_cosine };
const char* to_string(CleatShape s);
/// InputError naming --shape and the valid names for anything else.
CleatShape parse_cleat_shape(std::string_view name);

/// The largest cleat accepted, in height and length [m].
inline constexpr double kMaxCleatHeight_m = 0.5;
inline constexpr double kMaxCleatLength_m = 100.0;

struct CleatSpec {
  CleatShape shape = CleatShape::rectangular;
  double height_m = 0.01;      ///< h, (0, kMaxCleatHeight_m] [m]
  double length_m = 0.02;      ///< L, the base length, (0, kMaxCleatLength_m] [m]
  double edge_radius_m = 0.0;  ///< r of the rectangular cleat's corners, [0, min(h, L/2)] [m]
  double ramp_m = 0.005;       ///< a of the trapezoidal cleat's ramps, (0, L/2] [m]
  /// Throws InputError naming the field, its value, unit and allowed range.
  void validate() const;
};

/// ISO 8608 road classes A..H: the displacement PSD G_d(n) = G_d(n0) (n / n0)^-2, n0 = 0.1
/// cycles/m, G_d(n0) = 16e-6 4^k m^3 for class k = 0 (A) .. 7 (H) (the geometric means of the
/// classes, ISO 8608:2016 Table 1).
inline constexpr double kIsoN0_cycles_per_m = 0.1;
/// G_d(n0) of class 'A'..'H' [m^3]; InputError naming the class otherwise.
double iso8608_gd0_m3(char road_class);
/// G_d(n) of a class [m^3] at spatial frequency n [cycles/m] > 0.
double iso8608_psd_m3(char road_class, double n_cycles_per_m);

/// A road's one-sided spatial displacement PSD G_d(n) [m^3] (ISO 8608 units: n in cycles/m): an
/// ISO 8608 class, or a table of points (n_i, G_d_i), n_i > 0 strictly increasing, G_d_i >= 0, at
/// least 2, interpolated log-log (a straight line in log G_d over log n, exact for a power law)
/// between points where both G_d are positive, linearly where one is 0, and 0 outside
/// [n_first, n_last]: a measured PSD says nothing beyond its band.
class RoadPsd {
 public:
  /// The ISO 8608 class 'A'..'H' (iso8608_psd_m3); InputError naming the class otherwise.
  static RoadPsd iso8608(char road_class);
  /// The table; InputError naming the point (1-based), its value, unit and the rule otherwise.
  static RoadPsd table(std::vector<double> n_cycles_per_m, std::vector<double> gd_m3,
                       std::string description);
  /// Reads "n_cycles_per_m,Gd_m3" lines (a header line and '#' comments allowed): InputError
  /// naming the file, the line, the value and the rule for anything else.
  static RoadPsd from_csv_text(const std::string& text, const std::string& name);
  /// G_d(n) [m^3] at n [cycles/m] > 0.
  [[nodiscard]] double gd_m3(double n_cycles_per_m) const;
  /// The band of a table [n_first, n_last] [cycles/m]; an ISO class: (0, infinity).
  [[nodiscard]] double n_first_cycles_per_m() const;
  [[nodiscard]] double n_last_cycles_per_m() const;
  [[nodiscard]] const std::string& description() const { return description_; }

 private:
  char road_class_ = 0;  ///< 'A'..'H', or 0 for a table
  std::vector<double> n_, gd_;
  std::string description_;
};

/// A realisation of an ISO 8608 road: z(x) = sum_i sqrt(2 G_d(n_i) dn) cos(2 pi n_i x + phi_i)
/// with n_i = i / length in [n_min, n_max] (dn = 1 / length, whole periods over the length) and
/// phases phi_i uniform in [0, 2 pi) from a 64-bit Mersenne twister of the seed.
struct IsoRoadSpec {
  char road_class = 'B';
  double length_m = 100.0;            ///< (0, 1e5] [m]
  double spacing_m = 0.01;            ///< sample spacing, (0, length / 4] [m], below 1 / (2 n_max)
  double n_min_cycles_per_m = 0.011;  ///< (0, n_max) [cycles/m] (ISO 8608's lowest band)
  double n_max_cycles_per_m = 2.83;   ///< (n_min, 1 / (2 spacing)) [cycles/m] (its highest)
  unsigned long long seed = 1;        ///< the phases' seed [-]
  /// The class, the band and the samples; InputError naming the field, value, unit and range.
  void validate() const;
  /// The same without the class (a road of another RoadPsd).
  void validate_band() const;
};
/// The realisation's samples (x_i = i spacing, i = 0..length / spacing), with the cosine taper.
class RoadProfile;
RoadProfile iso8608_profile(const IsoRoadSpec& spec, double taper_m);
/// The mean square of the realisation without taper, sum_i G_d(n_i) dn [m^2].
double iso8608_mean_square_m2(const IsoRoadSpec& spec);
/// The same realisation of any G_d(n): the band, length, spacing and seed of `band` (its class
/// is not used), the amplitudes from `psd`. iso8608_profile is this with RoadPsd::iso8608.
RoadProfile random_road_profile(const IsoRoadSpec& band, const RoadPsd& psd, double taper_m);
/// Its mean square without taper, sum_i G_d(n_i) dn [m^2].
double random_road_mean_square_m2(const IsoRoadSpec& band, const RoadPsd& psd);

/// An immutable road profile z(x): a cleat, or samples.
class RoadProfile {
 public:
  static RoadProfile cleat(const CleatSpec& spec);
  /// Samples x_m (strictly increasing, at least 2) and z_m; a cosine taper of taper_m at both
  /// ends, [0, (x_last - x_first) / 2] [m]. InputError naming the sample or the taper otherwise.
  static RoadProfile samples(std::vector<double> x_m, std::vector<double> z_m, double taper_m);
  /// Reads "x_m,z_m" lines (a header line and '#' comments allowed): InputError naming the file
  /// and the line for anything else.
  static RoadProfile from_csv_text(const std::string& text, const std::string& name,
                                   double taper_m);

  /// The height at x [m] (0 outside the support).
  [[nodiscard]] double height_m(double x_m) const;
  /// The mean height over [x_a, x_b] (x_a < x_b) [m]: what a sample of that width sees.
  [[nodiscard]] double mean_height_m(double x_a_m, double x_b_m) const;
  /// The support [start, end] of the profile [m].
  [[nodiscard]] double start_m() const { return start_; }
  [[nodiscard]] double end_m() const { return end_; }
  /// The shortest length over which the profile changes (a cleat's ramp or edge radius, else its
  /// length; a sampled profile's smallest spacing) [m]: it sets the highest road frequency.
  [[nodiscard]] double shortest_feature_m() const { return feature_; }
  /// The highest point of the profile [m].
  [[nodiscard]] double max_height_m() const { return max_height_; }
  /// The profile mirrored in x (z(start + end - x)): the same road driven the other way.
  [[nodiscard]] RoadProfile reversed() const;
  /// The profile scaled in height.
  [[nodiscard]] RoadProfile scaled(double factor) const;
  [[nodiscard]] const std::string& description() const { return description_; }
  /// The same profile with another description (for the output's provenance).
  [[nodiscard]] RoadProfile described(std::string text) const;

 private:
  enum class Kind { cleat, samples };
  Kind kind_ = Kind::cleat;
  CleatSpec spec_;
  bool reversed_ = false;
  double scale_ = 1.0;
  std::vector<double> x_, z_;
  double taper_ = 0.0;
  double start_ = 0.0, end_ = 0.0, feature_ = 0.0, max_height_ = 0.0;
  std::string description_;
  [[nodiscard]] double raw_height(double x_m) const;
};

}  // namespace ringtire
