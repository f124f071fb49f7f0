#pragma once
// Designs of experiments over the axes of a sweep spec:
//   factorial        every combination of the axis values (last axis fastest);
//   latin-hypercube  `samples` points, each axis range cut into `samples` equal strata (in log
//                    space for log axes) with exactly one point per stratum and axis; the strata
//                    are paired by independent random permutations, the position inside a stratum
//                    is random; reproducible from the seed on every platform (own generator);
//   one-at-a-time    the base point, then each free axis over its values with the others at base;
//   sobol            `samples` (= 2^m) points of the Sobol' sequence, Owen-scrambled unless
//                    scramble = false (sequences.h);
//   halton           `samples` points of the Halton sequence, scrambled by nested random digit
//                    shifts unless scramble = false;
//   morris           r = `trajectories` one-factor-at-a-time trajectories of k + 1 points on a
//                    grid of p = `levels` levels per axis (Morris 1991), step delta = p / (2 (p -
//                    1)) of the unit range (Campolongo et al. 2007): point j of a trajectory moves
//                    the j-th axis of a random order by +delta or -delta;
//   saltelli         the matrices A, B and AB_i of Saltelli et al. (2010) for k free axes from a
//                    2k-dimensional Sobol' sample of N = `samples` points (A: dimensions 1..k,
//                    B: k+1..2k), stored as blocks of N points: A, B, AB_1, ..., AB_k (N (k + 2)).
// The range designs map a unit coordinate u in [0, 1) to from + (to - from) u (log axes: in log
// space); the unit coordinates are integer-derived and the same bits on every platform.
// Coupled axes follow their target in every design. A point is computed from its index on
// demand, so a design of 1e7 points costs no memory beyond the permutations of the hypercube.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {

/// The parameters of one point.
struct PointParams {
  TireParams params;
  double Omega_rad_s = 0.0;  ///< rotating speed [rad/s]
};

class Design {
 public:
  /// Counts the design's points in O(axes) and refuses (InputError) a design larger than
  /// spec.max_points before anything is allocated.
  explicit Design(const SweepSpec& spec);

  std::size_t size() const { return size_; }
  /// The value of every axis (spec.axes order) at point i [SI units].
  void axis_values(std::size_t i, std::span<double> out) const;
  /// The full parameter set of point i.
  PointParams point(std::size_t i) const;
  /// Factorial: the number of values of each free axis (the shape of the point index); empty for
  /// the other designs.
  const std::vector<std::size_t>& factorial_shape() const { return shape_; }

  /// The extreme points of the design: every combination of each free axis at its smallest and
  /// largest value (factorial, latin-hypercube: the corners of the box; one-at-a-time: each axis
  /// at both ends with the others at the base), coupled axes following. Every rule on the
  /// parameters is monotone in each parameter (ranges, tau < R, d0 < R + tau), so checking these
  /// points checks the whole design, at a cost of O(2^free axes), independent of its size.
  std::vector<PointParams> extreme_points() const;
  /// Checks the extreme points (ranges and cross-field rules) and, for each, `check` (a
  /// quantity's own rules, may throw InputError); InputError naming the point's axis values and
  /// the line of the first axis.
  void validate(const std::function<void(const PointParams&)>& check = {}) const;

  /// The range designs: the unit coordinate in [0, 1] of every free axis (free_axes() order) at
  /// point i, from which axis_values() maps to the ranges.
  void unit_values(std::size_t i, std::span<double> out) const;
  /// Indices into spec.axes of the free (not coupled) axes, the design's factors in order.
  const std::vector<std::size_t>& free_axes() const { return free_axes_; }

  /// The generator of the hypercube, exposed for its tests: SplitMix64 of (seed, stream, index)
  /// mapped to [0, 1) with 53 bits.
  static double unit_random(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

 private:
  double free_value(std::size_t axis, std::size_t i) const;
  double unit_value(std::size_t axis, std::size_t i) const;

  const SweepSpec* spec_;
  std::size_t size_ = 0;
  std::vector<std::size_t> free_axes_;             ///< indices into spec.axes
  std::vector<std::size_t> shape_;                 ///< factorial
  std::vector<std::vector<std::uint32_t>> perm_;   ///< latin-hypercube, per free axis
  std::vector<std::size_t> oat_offset_;            ///< one-at-a-time: first point of each axis
};

}  // namespace ringtire::sweeps
