#pragma once
// Mode-shape figures (Figs. 3.7, 3.8, 8.3): the ring's radial and tangential displacement of a
// natural mode sampled around the circumference, Eqs. (3.22)/(3.23), drawn as the deformed ring
// R (1 + s w) e_r + R s v e_theta over the undeformed one (dimensionless, R = 1).

#include <string>
#include <vector>

#include "reports/figure.h"
#include "solver/modes.h"

namespace ringtire::report {

struct ShapeRequest {
  int n = 1;
  FrequencySet set = FrequencySet::low;
  Branch branch = Branch::forward;
  std::string tag;    ///< column tag: w_<tag>, v_<tag>
  std::string title;  ///< cell title prefix, e.g. "n = 2, forward"
};

/// Columns theta_rad, then w_<tag>, v_<tag> per request; one multiplot cell per request. A
/// request whose root does not exist is an InputError (the figure definitions are fixed).
FigureData mode_shape_figure(const TireParams& p, const ModeOptions& opt, double Omega_rad_s,
                             const std::vector<ShapeRequest>& requests, int rows, int cols,
                             int points);

/// The natural frequency of a request, or nullopt.
std::optional<NaturalFrequency> find_root(const TireParams& p, const ModeOptions& opt, int n,
                                          double Omega_rad_s, FrequencySet set, Branch branch);

}  // namespace ringtire::report
