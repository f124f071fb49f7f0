#pragma once
// Mode-shape figures (Figs. 3.7, 3.8, 8.3): the ring's radial and tangential displacement of a
// natural mode sampled around the circumference, Eqs. (3.22)/(3.23), drawn as the deformed ring
// R (1 + s w) e_r + R s v e_theta over the undeformed one (dimensionless, R = 1). The data come
// from the sweep engine: one `mode_shape` and one `natural_frequencies` quantity per request
// (docs/sweeps.md), so `ringtire sweep` reproduces them.

#include <optional>
#include <string>
#include <vector>

#include "reports/figure.h"
#include <ringtire/modes.h>
#include <ringtire/sweep/memory.h>

namespace ringtire::report {

struct ShapeRequest {
  int n = 1;
  FrequencySet set = FrequencySet::low;
  Branch branch = Branch::forward;
  std::string tag;    ///< column tag: w_<tag>, v_<tag> (letters, digits and _)
  std::string title;  ///< cell title prefix, e.g. "n = 2, forward"
};

/// The engine spec of a mode-shape figure: base preset with the overrides `set`, model ring,
/// wheel, pressure, frame and Omega from opt and Omega_rad_s, no axes (one point), and per
/// request a quantity mode_shape (name = tag; n, set, branch, points) and natural_frequencies
/// (name = tag_omega) for the cell title.
sweeps::SweepSpec mode_shape_sweep(const std::string& preset, const std::vector<Assignment>& set,
                                   const ModeOptions& opt, double Omega_rad_s,
                                   const std::vector<ShapeRequest>& requests, int points);

/// The figure from the result of mode_shape_sweep(): columns theta_rad, then w_<tag>, v_<tag> per
/// request; one multiplot cell per request. A missing root is NaN in the table.
FigureData mode_shape_data(const sweeps::SweepResult& result,
                           const std::vector<ShapeRequest>& requests, int rows, int cols);

/// The natural frequency of a request, or nullopt.
std::optional<NaturalFrequency> find_root(const TireParams& p, const ModeOptions& opt, int n,
                                          double Omega_rad_s, FrequencySet set, Branch branch);

}  // namespace ringtire::report
