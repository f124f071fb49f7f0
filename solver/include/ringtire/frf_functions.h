#pragma once
// The transfer functions by name, as the CLI, the sweep engine and the report ask for them: the
// elements of H and T of Eq. (6.12), the Case I/II/III functions of Eqs. (7.15)-(7.22) and the
// constraint determinants of Section 7.5, each with its unit, meaning and quantity (receptance,
// mobility, accelerance). Built on transfer.h (the free system) and synthesis.h (the cases).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

namespace ringtire {

/// free_h: an element of H (contact point); free_t: an element of T(phi, phi0); case_fn: a
/// Case I/II/III function of Chapter 7 (contact point); determinant: a constraint determinant of
/// Section 7.5 whose zeros are the constrained resonances (row 0: H11 H22 - H12 H21 of Cases I and
/// III, row 1: alpha44 alpha55 - alpha45 alpha54 of Case II), a product of two receptances.
enum class FunctionKind { free_h, free_t, case_fn, determinant };

struct FunctionInfo {
  const char* name;  ///< H22, T13, Hb1, ...
  FunctionKind kind;
  int row, col;         ///< element of H / T (free_h, free_t); row = CaseFunction (case_fn)
  const char* unit;     ///< unit as receptance: m/N, rad/(N m), N/m, m/m, ...
  const char* meaning;  ///< e.g. "w at G / p_w at G"
  bool output_motion;   ///< the numerator is a displacement (v, w, theta_r, x, z)
  bool input_motion;    ///< the denominator is a displacement (W of Cases I, II)
};
/// All names: H11 H12 H13 H14 H21 H22 H25 H31 H33 H41 H44 H52 H55, Ha1 Ha2 Hb1 Hb2 Hb3 Hg1 Hg2
/// Hg3, T11 ... T55, det (H11 H22 - H12 H21), det_alpha (alpha44 alpha55 - alpha45 alpha54).
std::span<const FunctionInfo> function_table();
/// The family a function is compared within when its own values vanish by symmetry: 'H' for the
/// H and T elements, 'a', 'b', 'g' for H_alpha, H_beta, H_gamma, 'd' for the determinants.
char function_family(const FunctionInfo& f);

/// The entry for a name, or nullptr.
const FunctionInfo* find_function(std::string_view name);
/// The unit of a function for a quantity ("m/N" -> "m/(N s)" for mobility, ...).
std::string function_unit(const FunctionInfo& f, Quantity q);
/// Resolves names for a model; InputError for an unknown name (listing the valid ones) or an H/Case
/// name with points other than the contact point (or a T name at the contact point is fine).
std::vector<const FunctionInfo*> resolve_functions(const std::vector<std::string>& names,
                                                   const FrfOptions& options);
/// Evaluates the functions at one frequency into out (out.size() == fns.size()). Returns false when
/// any value is not finite. Thread-safe with one workspace per thread; no allocation.
bool evaluate_named(const FrfModel& model, FrfWorkspace& ws, double omega_rad_s,
                    std::span<const FunctionInfo* const> fns, Quantity quantity,
                    std::span<cdouble> out);

/// The instruction-set paths of the batched kernel (evaluate_named_block): the generic x86-64
/// code (SSE2), AVX2 with FMA, AVX-512 (F, DQ, VL) with FMA. All paths give the same values to
/// 1e-13 relative (tests/frf_block_test.cc); the wider ones use fused multiply-adds.
enum class SimdPath { generic, avx2, avx512 };
const char* to_string(SimdPath p);
/// InputError naming RINGTIRE_SIMD for a name that is not a path or not supported here.
SimdPath parse_simd_path(std::string_view name);
/// The paths this processor runs, generic first, the widest last.
std::vector<SimdPath> supported_simd_paths();
/// The widest supported path, or the one the environment variable RINGTIRE_SIMD names
/// (generic, avx2, avx512).
SimdPath default_simd_path();

/// Scratch of evaluate_named_block: one per thread and model; no allocation per call.
class FrfBlockWorkspace {
 public:
  explicit FrfBlockWorkspace(const FrfModel& model, SimdPath path = default_simd_path());
  [[nodiscard]] SimdPath path() const { return path_; }
  FrfWorkspace scalar;        ///< for the functions the kernel does not cover
  std::vector<double> slots;  ///< the kernel's output block
  std::vector<double> omega;  ///< the block's frequencies

 private:
  SimdPath path_;
};

/// evaluate_named at every frequency of omega_rad_s: out[k * fns.size() + i] is function i at
/// omega_rad_s[k]. The in-extensible ring's functions (H, T, Case I/II/III) come from the
/// batched kernel, blocks of frequencies at a time, its determinants from evaluate_named per
/// frequency; the extensible ring's n-series over |n| >= 2 and its tail come from the batched
/// kernel, its orders n = -1, 0, 1 and all its functions from T per frequency. Returns false when
/// any value is not finite.
bool evaluate_named_block(const FrfModel& model, FrfBlockWorkspace& ws,
                          std::span<const double> omega_rad_s,
                          std::span<const FunctionInfo* const> fns, Quantity quantity,
                          std::span<cdouble> out);

/// Converts a receptance value of function f at omega to the requested quantity (mobility: motions
/// per force times j omega; accelerance: times -omega^2; forces per prescribed motion divided).
cdouble apply_quantity(const FunctionInfo& f, Quantity quantity, double omega_rad_s,
                       cdouble receptance);

/// Smallest N (from 8; N, 1.25 N with the tail, N, 2N without) such that the tail-corrected (or
/// plain) functions of the model change between the pair by at most rel_tol times each function's
/// maximum over the grid; returns the larger N of the last pair. A function whose maximum is below
/// 1e-9 of the largest of its family (T elements, H_alpha, H_beta, H_gamma) is taken as vanishing
/// (by symmetry: its values are rounding) and checked against that largest instead. All 25 T
/// elements and, at the contact point, the case functions are checked. InputError when rel_tol is
/// not in (0, 0.1] or no N <= kMaxModes meets it.
int choose_modes(const TireParams& params, FrfOptions options, std::span<const double> omega_rad_s,
                 double rel_tol);

}  // namespace ringtire
