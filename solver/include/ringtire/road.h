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
