#pragma once
// The model options shared by the quantities of the direct finite-difference solver
// (frf with solver = "direct" in quantity_frf.cc, frf_patch in quantity_patch.cc).

#include <string>

#include <ringtire/direct.h>
#include <ringtire/sweep/quantity.h>

namespace ringtire::sweeps {

/// Grid range for sweeps: below 16 the stencils are meaningless; above 20000 one point costs
/// minutes per frequency (docs/direct-solver.md, cost table).
inline constexpr int kDirectGridMin = 16;
inline constexpr int kDirectGridMax = 20000;

/// The direct solver's options of a quantity: checks ring = "extensible" and [model] damping =
/// "local" (failing with a message that names `what`, e.g. "solver = \"direct\""), reads
/// `grid` (M) and takes the pressure term of [model].
DirectOptions direct_options(QuantityOptions& o, const std::string& what);

}  // namespace ringtire::sweeps
