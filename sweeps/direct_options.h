#pragma once
// The model options shared by the quantities of the direct finite-difference solver
// (frf with solver = "direct" in quantity_frf.cc, frf_patch in quantity_patch.cc).

#include <string>

#include <ringtire/direct.h>
#include <ringtire/sweep/quantity.h>

namespace ringtire::sweeps {

/// The direct solver's options of a quantity: checks ring = "extensible" and [model] damping =
/// "local" (failing with a message that names `what`, e.g. "solver = \"direct\""), reads
/// `grid` (M, kDirectGridMin..kDirectGridMax) and takes the pressure term and the ring's
/// Kelvin-Voigt time constant (ring_damping) of [model].
DirectOptions direct_options(QuantityOptions& o, const std::string& what);

/// The options of one point: its speed, the local dashpots of its lambda (relative_damping)
/// and the ring's time constant of `base`.
DirectOptions direct_options_at(const DirectOptions& base, const PointParams& point);

}  // namespace ringtire::sweeps
