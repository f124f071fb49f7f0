#pragma once
// Sweeps: any solver quantity over grids of frequency, Omega and the tire parameters, or over a
// design of experiments, evaluated in parallel (OpenMP) and deterministic in the thread count.
//
//   sweep/spec.h      the problem: a typed SweepSpec, parsed from the TOML of `ringtire sweep`
//   sweep/design.h    the points of a spec: factorial grid, one-at-a-time, Latin hypercube
//   sweep/quantity.h  what is evaluated at a point: natural frequencies, FRFs, contact, ...
//   sweep/engine.h    the plan of a run (chunks, checkpoints) and the evaluation of a chunk
//   sweep/memory.h    a whole run into memory, for callers that want the numbers, not a file
//   sweep/output.h    the HDF5 file and the CSV export of a run
//
//   #include <ringtire/sweep.h>
//   auto spec = ringtire::sweeps::parse_sweep_spec(toml_text, "my.toml");
//   auto result = ringtire::sweeps::run_in_memory(spec, /*threads=*/2);

#include <ringtire/sweep/design.h>
#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/quantity.h>
#include <ringtire/sweep/spec.h>
