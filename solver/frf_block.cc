// evaluate_named_block: the batched kernel (frf_kernel.h) behind the named functions, with the
// choice of its instruction-set path at run time.
#include <ringtire/frf_functions.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "solver/frf_extensible.h"
#include "solver/frf_kernel.h"

namespace ringtire {
namespace {

bool cpu_runs(SimdPath p) {
  switch (p) {
    case SimdPath::generic:
      return true;
    case SimdPath::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdPath::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("fma");
  }
  return false;
}

kernel::InextensibleBlockFn kernel_of(SimdPath p) {
  switch (p) {
    case SimdPath::avx2:
      return &kernel::inextensible_block_avx2;
    case SimdPath::avx512:
      return &kernel::inextensible_block_avx512;
    case SimdPath::generic:
      break;
  }
  return &kernel::inextensible_block_generic;
}

kernel::ExtensibleBlockFn extensible_kernel_of(SimdPath p) {
  switch (p) {
    case SimdPath::avx2:
      return &kernel::extensible_block_avx2;
    case SimdPath::avx512:
      return &kernel::extensible_block_avx512;
    case SimdPath::generic:
      break;
  }
  return &kernel::extensible_block_generic;
}

kernel::ExtensibleInput extensible_input(const FrfModel& model) {
  const detail::FrfCoefficients& d = model.coefficients();
  kernel::ExtensibleInput in;
  in.orders = d.ext_kernel_.data();
  in.count = d.ext_kernel_.size() / kernel::kExtRecord;
  in.tail = model.options().tail;
  for (int e = 0; e < kernel::kExtSlots; ++e) {
    for (int p = 0; p < kTailPowers; ++p) {
      const cdouble c =
          d.ext_tail_[static_cast<std::size_t>(p)](kernel::kExtRow[e], kernel::kExtCol[e]);
      in.tail_w[e][p][0] = c.real();
      in.tail_w[e][p][1] = c.imag();
    }
  }
  return in;
}

kernel::InextensibleInput kernel_input(const FrfModel& model) {
  const detail::FrfCoefficients& d = model.coefficients();
  const FrfOptions& opt = model.options();
  kernel::InextensibleInput in;
  in.n = d.n_.data();
  in.n2 = d.n2_.data();
  in.m = d.m_.data();
  in.g = d.g_.data();
  in.k = d.k_.data();
  in.c = d.c_.data();
  in.co = d.cos_.data();
  in.si = d.sin_.data();
  in.count = d.n_.size();
  in.same_point = opt.phi_rad == opt.phi0_rad;
  const auto& a = d.o0;
  const double o0[13] = {a.m0,  a.k0,     a.c0,     a.mr,     a.kr,     a.cr,    a.k0r,
                         a.c0r, a.det.p0, a.det.p2, a.det.p4, a.det.q1, a.det.q3};
  const auto& b = d.o1;
  const double o1[13] = {b.m1,  b.k1,     b.c1,     b.ma,     b.ka,     b.ca,    b.k12,
                         b.c12, b.det.p0, b.det.p2, b.det.p4, b.det.q1, b.det.q3};
  for (int i = 0; i < 13; ++i) {
    in.o0[i] = o0[i];
    in.o1[i] = o1[i];
  }
  in.cos1 = d.cos1_;
  in.sin1 = d.sin1_;
  in.tail = opt.tail;
  static_assert(kernel::kTailPowers == kTailPowers);
  const std::array<cdouble, kTailPowers>* sums[3] = {&d.tail_.s11, &d.tail_.s12, &d.tail_.s22};
  for (int q = 0; q < 3; ++q) {
    for (int o = 0; o < kTailPowers; ++o) {
      in.tail_s[q][o][0] = (*sums[q])[static_cast<std::size_t>(o)].real();
      in.tail_s[q][o][1] = (*sums[q])[static_cast<std::size_t>(o)].imag();
    }
  }
  in.piR = std::numbers::pi * model.params().R;
  in.sp = std::sin(opt.phi_rad);
  in.cp = std::cos(opt.phi_rad);
  in.sp0 = std::sin(opt.phi0_rad);
  in.cp0 = std::cos(opt.phi0_rad);
  return in;
}

/// The kernel's slot of a function, or -1 when the kernel does not give it.
int slot_of(const FunctionInfo& f) {
  switch (f.kind) {
    case FunctionKind::free_h:
    case FunctionKind::free_t:
      return 5 * f.row + f.col;
    case FunctionKind::case_fn:
      return kernel::kTransferSlots + f.row;
    case FunctionKind::determinant:
      break;
  }
  return -1;
}

/// apply_quantity written out for a value v at omega w (the same numbers to rounding).
cdouble to_quantity(const FunctionInfo& f, Quantity q, double w, double re, double im) {
  if (q == Quantity::receptance) return {re, im};
  const bool out = f.output_motion, in = f.input_motion;
  if (out == in) return {re, im};  // motion per motion
  if (q == Quantity::mobility) {
    // motion per force times j omega; force per motion divided by j omega
    return out ? cdouble{-w * im, w * re} : cdouble{im / w, -re / w};
  }
  const double w2 = -(w * w);  // (j omega)^2
  return out ? cdouble{w2 * re, w2 * im} : cdouble{re / w2, im / w2};
}

/// The extensible ring: the kernel sums the orders |n| >= 2 and the tail of a block, then per
/// frequency the orders n = -1, 0, 1 complete T and the functions come from T.
bool extensible_named_block(const FrfModel& model, FrfBlockWorkspace& ws,
                            std::span<const double> omega, std::span<const FunctionInfo* const> fns,
                            Quantity quantity, std::span<cdouble> out) {
  const std::size_t nf = fns.size();
  const kernel::ExtensibleInput in = extensible_input(model);
  const kernel::ExtensibleBlockFn fn = extensible_kernel_of(ws.path());
  constexpr std::size_t B = kernel::kBlock;
  TransferMatrix& t = ws.scalar.free;
  bool ok = true;
  for (std::size_t k0 = 0; k0 < omega.size(); k0 += B) {
    const std::size_t nw = std::min(B, omega.size() - k0);
    fn(in, omega.data() + k0, nw, ws.slots.data());
    for (std::size_t k = 0; k < nw; ++k) {
      const double* s = ws.slots.data() + k;
      cdouble ring[2][2];
      for (int e = 0; e < kernel::kExtSlots; ++e) {
        ring[kernel::kExtRow[e]][kernel::kExtCol[e]] = {s[(2 * e) * B], s[(2 * e + 1) * B]};
      }
      detail::extensible_transfer_from_ring_sum(model, omega[k0 + k], ring, t);
      ok = detail::named_from_transfer(model, t, omega[k0 + k], fns, quantity,
                                       out.subspan((k0 + k) * nf, nf)) &&
           ok;
    }
  }
  return ok;
}

}  // namespace

const char* to_string(SimdPath p) {
  switch (p) {
    case SimdPath::generic:
      return "generic";
    case SimdPath::avx2:
      return "avx2";
    case SimdPath::avx512:
      return "avx512";
  }
  return "?";
}

SimdPath parse_simd_path(std::string_view name) {
  for (SimdPath p : {SimdPath::generic, SimdPath::avx2, SimdPath::avx512}) {
    if (name != to_string(p)) continue;
    if (!cpu_runs(p)) {
      throw InputError("RINGTIRE_SIMD", "RINGTIRE_SIMD = " + std::string(name) +
                                            ": this processor does not support that path");
    }
    return p;
  }
  throw InputError("RINGTIRE_SIMD", "RINGTIRE_SIMD = '" + std::string(name) +
                                        "' is not one of: generic, avx2, avx512");
}

std::vector<SimdPath> supported_simd_paths() {
  std::vector<SimdPath> out;
  for (SimdPath p : {SimdPath::generic, SimdPath::avx2, SimdPath::avx512}) {
    if (cpu_runs(p)) out.push_back(p);
  }
  return out;
}

SimdPath default_simd_path() {
  if (const char* env = std::getenv("RINGTIRE_SIMD"); env != nullptr && *env != '\0') {
    return parse_simd_path(env);
  }
  return supported_simd_paths().back();
}

FrfBlockWorkspace::FrfBlockWorkspace(const FrfModel& model, SimdPath path)
    : scalar(model),
      slots(2 * kernel::kSlots * kernel::kBlock),
      omega(kernel::kBlock),
      path_(path) {
  if (!cpu_runs(path)) {
    throw InputError("simd", std::string("SIMD path ") + to_string(path) +
                                 " is not supported by this processor");
  }
}

bool evaluate_named_block(const FrfModel& model, FrfBlockWorkspace& ws,
                          std::span<const double> omega, std::span<const FunctionInfo* const> fns,
                          Quantity quantity, std::span<cdouble> out) {
  const std::size_t nf = fns.size();
  if (model.options().ring == RingType::extensible) {
    return extensible_named_block(model, ws, omega, fns, quantity, out);
  }
  bool batched = true;
  bool cases = false;
  for (const auto* f : fns) {
    batched = batched && slot_of(*f) >= 0;
    cases = cases || f->kind == FunctionKind::case_fn;
  }
  bool ok = true;
  if (!batched) {
    for (std::size_t k = 0; k < omega.size(); ++k) {
      ok = evaluate_named(model, ws.scalar, omega[k], fns, quantity, out.subspan(k * nf, nf)) && ok;
    }
    return ok;
  }
  const kernel::InextensibleInput in = kernel_input(model);
  const kernel::InextensibleBlockFn fn = kernel_of(ws.path());
  constexpr std::size_t B = kernel::kBlock;
  for (std::size_t k0 = 0; k0 < omega.size(); k0 += B) {
    const std::size_t nw = std::min(B, omega.size() - k0);
    fn(in, omega.data() + k0, nw, cases, ws.slots.data());
    bool finite = true;
    for (std::size_t i = 0; i < nf; ++i) {
      const FunctionInfo& f = *fns[i];
      const auto s = static_cast<std::size_t>(slot_of(f));
      const double* re = ws.slots.data() + (2 * s) * B;
      const double* im = re + B;
      cdouble* to = out.data() + k0 * nf + i;
      const double* w = omega.data() + k0;
      for (std::size_t k = 0; k < nw; ++k) {
        const cdouble v = to_quantity(f, quantity, w[k], re[k], im[k]);
        // |x| <= max is false for inf and NaN
        finite = finite && std::abs(v.real()) <= std::numeric_limits<double>::max() &&
                 std::abs(v.imag()) <= std::numeric_limits<double>::max();
        to[k * nf] = v;
      }
    }
    ok = ok && finite;
  }
  return ok;
}

}  // namespace ringtire
