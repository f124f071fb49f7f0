"""ringtire: the flexible-ring tire model of S. Gong, *A Study of In-Plane Dynamics of Tires*
(TU Delft, 1993), from Python.

A circular ring on radial and tangential springs around a rigid wheel with three in-plane degrees
of freedom, rotating at speed Omega. SI units throughout: frequencies in rad/s unless a name ends
in ``_hz``, angles in rad unless it ends in ``_deg``.

    >>> import ringtire, numpy as np
    >>> p = ringtire.params("bohm", kw=8e5)          # Table 3.1 with a stiffer sidewall
    >>> [round(f.omega_rad_s, 2) for f in ringtire.modes(p, n=2)]
    >>> r = ringtire.frf(p, ["H22", "Hb1"], f_hz=np.linspace(1, 300, 600), Omega_rad_s=50)
    >>> r["H22"]                                     # complex NumPy array over r.f_hz

Errors of the input raise ``ringtire.InputError`` (a ``ValueError``) with the library's message,
naming the parameter, its value, the unit and the allowed range.
"""

from __future__ import annotations

import os
from typing import Iterable, Mapping, Sequence

import numpy as np

from ._ringtire import (  # noqa: F401  (re-exported)
    InputError,
    NaturalFrequency,
    Params,
    __version__,
    git_commit,
    param_info,
    preset,
    preset_names,
    with_sidewall_correction,
)
from . import _ringtire

InputError.__module__ = "ringtire"  # raised as ringtire.InputError, whichever part raised it

__all__ = [
    "InputError", "NaturalFrequency", "Params", "FrfResult", "__version__", "params", "preset",
    "preset_names", "param_info", "with_sidewall_correction", "modes", "frf", "contact",
    "estimate", "run_sweep", "read_sweep",
]


def params(preset: str = "bohm", file: str | os.PathLike | None = None,
           **overrides: float) -> Params:
    """A parameter set: the preset, then a parameter file (TOML, ``KEY = VALUE`` in SI units,
    optionally its own ``preset = "NAME"``), then the keyword overrides (``kw=8e5``), validated.
    The same order as the ``ringtire`` command's ``--preset``, ``--params`` and ``--set``."""
    text, name = "", ""
    if file is not None:
        name = os.fspath(file)
        with open(name, encoding="utf-8") as f:
            text = f.read()
    return _ringtire._build_params(preset, text, name,
                                   [(k, float(v)) for k, v in overrides.items()])


def modes(params: Params, n: int, Omega_rad_s: float = 0.0, *, ring: str = "inextensible",
          wheel: str = "free", pressure: str = "follower",
          frame: str = "rotating") -> list[NaturalFrequency]:
    """All natural frequencies of order ``n`` at rotating speed ``Omega_rad_s`` [rad/s]
    (thesis Ch. 3): rigid roots first, then the flexible roots in ascending order.

    ring: "inextensible" (the thesis's, EA -> inf) or "extensible"; wheel: "free" or "fixed";
    pressure: "follower" or "omitted" (the -p0 b/R (1 - n^2) term of k_n; Table 3.2's rows
    n >= 2 use "omitted"); frame: "rotating" (the thesis's definition) or "nonrotating".
    Each result has n, set ("low", "high", "rigid"), branch ("forward", "backward"),
    omega_rad_s (signed), f_hz and growth_rad_s."""
    return _ringtire.modes(params, n, Omega_rad_s, ring, wheel, pressure, frame)


class FrfResult(Mapping):
    """Transfer functions over a frequency grid: ``result["H22"]`` is a complex NumPy array over
    ``result.omega_rad_s`` [rad/s] (``result.f_hz`` [Hz]); ``result.units["H22"]`` its unit."""

    def __init__(self, raw: dict):
        self.omega_rad_s: np.ndarray = raw["omega_rad_s"]
        self.f_hz: np.ndarray = raw["f_hz"]
        self.values: dict[str, np.ndarray] = raw["values"]
        self.units: dict[str, str] = raw["units"]
        self.quantity: str = raw["quantity"]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[name]

    def __iter__(self):
        return iter(self.values)

    def __len__(self) -> int:
        return len(self.values)

    def __repr__(self) -> str:
        names = ", ".join(f"{k} [{self.units[k]}]" for k in self.values)
        return (f"FrfResult({self.quantity}: {names}; {len(self.omega_rad_s)} frequencies "
                f"{self.f_hz[0]:g}..{self.f_hz[-1]:g} Hz)")


def frf(params: Params, functions: str | Sequence[str] = "H22", *,
        f_hz: float | Iterable[float] | None = None,
        omega_rad_s: float | Iterable[float] | None = None, Omega_rad_s: float = 0.0,
        ring: str = "inextensible", pressure: str = "follower", damping: str = "thesis",
        motion: str = "receptance", modes: int = 100, tail: bool = True,
        points_deg: tuple[float, float] | None = None) -> FrfResult:
    """Transfer functions of the tire-wheel system by the modal n-series (thesis Ch. 6 and 7),
    the same as ``ringtire frf`` and the sweep quantity ``frf``.

    functions: names such as "H22" (free system at the contact point, Eq. 6.12), "Ha1" .. "Hg3"
    (Cases I-III, Eqs. 7.15-7.22), "det", "det_alpha" (Section 7.5), or "T11" .. "T55" with
    ``points_deg=(phi, phi0)``. Give the grid as ``f_hz`` [Hz] or ``omega_rad_s`` [rad/s].
    damping: "thesis" (Eq. 4.9), "relative" or "local"; motion: "receptance", "mobility" or
    "accelerance"; modes: the highest order N summed explicitly; tail: add the residual of the
    orders n > N."""
    if isinstance(functions, str):
        functions = [functions]
    if f_hz is not None:
        f_hz = np.atleast_1d(np.asarray(f_hz, dtype=float))
    if omega_rad_s is not None:
        omega_rad_s = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    return FrfResult(_ringtire._frf(params, list(functions), f_hz, omega_rad_s, Omega_rad_s, ring,
                                    pressure, damping, motion, modes, tail, points_deg))


def contact(params: Params, *, d0_m: float | None = None, Fz_N: float | None = None,
            Omega_rad_s: float = 0.0, modes: int = 100, pressure: str = "follower") -> dict:
    """Rolling contact with a flat road, fixed wheel centre (thesis Ch. 5), for a deflection
    ``d0_m`` [m] or a vertical load ``Fz_N`` [N]: the contact angles phi_f_rad, phi_r_rad [rad],
    d0_m, Fz_N, Fx_N, contact_length_m, and a status ("converged" or what failed)."""
    return _ringtire._contact(params, d0_m, Fz_N, Omega_rad_s, modes, pressure)


def estimate(params: Params, measured_hz: Mapping[int, float], *, pressure: str = "follower",
             max_condition: float = 1e3) -> dict:
    """EI [N m^2], kw, kv [N/m^2] from measured fixed-wheel natural frequencies
    ``{n: f_hz}`` at Omega = 0, Eq. (8.3) (thesis Ch. 8), all other parameters from ``params``;
    with the condition number of the fit and its rms relative residual."""
    return _ringtire._estimate(params, {int(n): float(f) for n, f in measured_hz.items()},
                               pressure, max_condition)


def run_sweep(spec: str | os.PathLike, *, threads: int = 0) -> dict:
    """Runs a sweep spec (the TOML of ``ringtire sweep``, docs/sweeps.md) in memory, with the
    same numbers as the HDF5 file of ``ringtire sweep``. ``spec`` is a path to a ``.toml`` file
    or the TOML text itself; ``threads`` = 0 uses every core.

    Returns {"points": P, "axes": {PARAM: array[P]}, "frequency_rad_s": array,
    "datasets": {NAME: {"values": array[P, entries] (complex for FRFs), "status": uint8[P],
    "unit", "description", "columns", "coordinates" (the entries' angle [rad] where they
    sample one, else empty), "notes" (per point: why it failed, the solver's warnings),
    "on_frequency_grid"}}}."""
    text, source = _spec_text(spec)
    return _ringtire._run_sweep(text, source, threads)


def read_sweep(path: str | os.PathLike) -> dict:
    """Reads the HDF5 file of ``ringtire sweep`` (or of ``run_sweep``'s spec run by the
    command) into the structure that ``run_sweep`` returns, plus "attrs" (the file's provenance
    attributes). Needs h5py (Debian: python3-h5py)."""
    import h5py  # only this function needs it

    with h5py.File(os.fspath(path), "r") as f:
        if f.attrs.get("format") != "ringtire-sweep":
            raise InputError(f"{os.fspath(path)}: not a ringtire sweep file (attribute 'format')")
        if int(f.attrs.get("complete", 0)) != 1:
            raise InputError(f"{os.fspath(path)}: the sweep is not complete (attribute 'complete' "
                             "is not 1): resume it with ringtire sweep")
        points = {k: np.asarray(v) for k, v in f["points"].items()} if "points" in f else {}
        datasets = {}
        for name, d in f["quantities"].items():
            values = np.asarray(d)
            if values.dtype.names == ("r", "i"):
                values = values["r"] + 1j * values["i"]
            columns = d.attrs.get("columns")
            datasets[name] = {
                "values": values,
                "status": np.asarray(f["status"][name]) if name in f.get("status", {}) else None,
                "unit": _text(d.attrs.get("unit", "")),
                "description": _text(d.attrs.get("quantity", "")),
                "columns": [_text(c) for c in columns] if columns is not None else [],
            }
        freq = np.asarray(f["axes/frequency"]) if "axes/frequency" in f else np.zeros(0)
        attrs = {k: _text(v) for k, v in f.attrs.items()}
        return {"points": int(f.attrs["n_points"]), "axes": points, "frequency_rad_s": freq,
                "datasets": datasets, "attrs": attrs}


def _text(v):
    return v.decode() if isinstance(v, bytes) else v


def _spec_text(spec: str | os.PathLike) -> tuple[str, str]:
    if isinstance(spec, os.PathLike) or (isinstance(spec, str) and "\n" not in spec
                                         and spec.endswith(".toml")):
        path = os.fspath(spec)
        with open(path, encoding="utf-8") as f:
            return f.read(), path
    return str(spec), "<spec>"
