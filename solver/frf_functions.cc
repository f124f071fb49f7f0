#include <ringtire/frf_functions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>
#include "solver/frf_extensible.h"
#include "solver/number_text.h"

namespace ringtire {
namespace {

bool finite(cdouble z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

}  // namespace

namespace {

constexpr const char* kRowName[5] = {"v", "w", "theta_r", "x", "z"};
constexpr const char* kColName[5] = {"p_v", "p_w", "T", "f_x", "f_z"};
constexpr const char* kRowUnit[5] = {"m", "m", "rad", "m", "m"};
constexpr const char* kColUnit[5] = {"N", "N", "N m", "N", "N"};

struct NameStore {
  std::vector<std::string> names, units, meanings;
  std::vector<FunctionInfo> table;
  NameStore() {
    constexpr std::array<std::pair<int, int>, 13> h{{{1, 1},
                                                     {1, 2},
                                                     {1, 3},
                                                     {1, 4},
                                                     {2, 1},
                                                     {2, 2},
                                                     {2, 5},
                                                     {3, 1},
                                                     {3, 3},
                                                     {4, 1},
                                                     {4, 4},
                                                     {5, 2},
                                                     {5, 5}}};
    struct CaseDef {
      const char* name;
      CaseFunction f;
      const char* unit;
      const char* meaning;
      bool out_motion;
    };
    const std::array<CaseDef, 8> cases{{
        {"Ha1", CaseFunction::Ha1, "m/m", "Case I: Z / W (V = 0), Eq. (7.15)", true},
        {"Ha2", CaseFunction::Ha2, "m/m", "Case I: X / W (V = 0), Eq. (7.16)", true},
        {"Hb1", CaseFunction::Hb1, "N/m", "Case II: F_z / W (V = X = Z = 0), Eq. (7.17)", false},
        {"Hb2", CaseFunction::Hb2, "N/m", "Case II: F_x / W (V = X = Z = 0), Eq. (7.18)", false},
        {"Hb3", CaseFunction::Hb3, "rad/m", "Case II: Theta_r / W (V = X = Z = 0), Eq. (7.19)",
         true},
        {"Hg1", CaseFunction::Hg1, "m/N", "Case III: Z / F_z (V = W = 0), Eq. (7.20)", true},
        {"Hg2", CaseFunction::Hg2, "m/N", "Case III: X / F_z (V = W = 0), Eq. (7.21)", true},
        {"Hg3", CaseFunction::Hg3, "m/N", "Case III: X / F_x (V = W = 0), Eq. (7.22)", true},
    }};
    const std::size_t total = h.size() + cases.size() + 25 + 2;
    names.reserve(total);
    units.reserve(total);
    meanings.reserve(total);
    // Strings are built by appending (GCC 12 warns falsely on "literal" + std::string&&).
    auto unit = [](int i, int j) {
      std::string u = kRowUnit[i];
      const std::string c = kColUnit[j];
      u += '/';
      if (c.find(' ') != std::string::npos) {
        u += '(';
        u += c;
        u += ')';
      } else {
        u += c;
      }
      return u;
    };
    auto label = [](char prefix, int i, int j) {
      std::string s(1, prefix);
      s += std::to_string(i);
      s += std::to_string(j);
      return s;
    };
    auto meaning = [](int i, int j, const char* at_ring, const char* at_force) {
      std::string s = kRowName[i];
      s += i <= 1 ? at_ring : " at O";
      s += " / ";
      s += kColName[j];
      s += j <= 1 ? at_force : " at O";
      return s;
    };
    for (const auto& [i, j] : h) {
      names.push_back(label('H', i, j));
      units.push_back(unit(i - 1, j - 1));
      meanings.push_back(meaning(i - 1, j - 1, " at G", " at G"));
      table.push_back({nullptr, FunctionKind::free_h, i - 1, j - 1, nullptr, nullptr, true, false});
    }
    for (const auto& c : cases) {
      names.emplace_back(c.name);
      units.emplace_back(c.unit);
      meanings.emplace_back(c.meaning);
      table.push_back({nullptr, FunctionKind::case_fn, static_cast<int>(c.f), 0, nullptr, nullptr,
                       c.out_motion, true});
    }
    // Case III inputs are forces
    for (auto& t : table) {
      if (t.kind == FunctionKind::case_fn && t.row >= static_cast<int>(CaseFunction::Hg1)) {
        t.input_motion = false;
      }
    }
    for (int i = 1; i <= 5; ++i) {
      for (int j = 1; j <= 5; ++j) {
        names.push_back(label('T', i, j));
        units.push_back(unit(i - 1, j - 1));
        meanings.push_back(meaning(i - 1, j - 1, " at phi", " at phi0"));
        table.push_back(
            {nullptr, FunctionKind::free_t, i - 1, j - 1, nullptr, nullptr, true, false});
      }
    }
    // Section 7.5: the determinants whose zeros are the constrained resonances at speed
    names.emplace_back("det");
    units.emplace_back("m^2/N^2");
    meanings.emplace_back("H11 H22 - H12 H21 (zeros: Case I/III resonances), Section 7.5");
    table.push_back({nullptr, FunctionKind::determinant, 0, 0, nullptr, nullptr, true, false});
    names.emplace_back("det_alpha");
    units.emplace_back("m^2/N^2");
    meanings.emplace_back(
        "alpha44 alpha55 - alpha45 alpha54, Eq. (7.14) (zeros: Case II resonances), Section 7.5");
    table.push_back({nullptr, FunctionKind::determinant, 1, 0, nullptr, nullptr, true, false});
    for (std::size_t k = 0; k < table.size(); ++k) {
      table[k].name = names[k].c_str();
      table[k].unit = units[k].c_str();
      table[k].meaning = meanings[k].c_str();
    }
  }
};

const NameStore& names() {
  static const NameStore store;
  return store;
}

}  // namespace

std::span<const FunctionInfo> function_table() { return names().table; }

const FunctionInfo* find_function(std::string_view name) {
  for (const auto& f : names().table) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

std::string function_unit(const FunctionInfo& f, Quantity q) {
  const std::string u = f.unit;
  if (q == Quantity::receptance) return u;
  // a product of two motion-per-force ratios: the rate enters squared
  if (f.kind == FunctionKind::determinant) {
    return q == Quantity::mobility ? "m^2/(N^2 s^2)" : "m^2/(N^2 s^4)";
  }
  const bool out = f.output_motion, in = f.input_motion;
  if (out && in) return u;  // motion/motion: the same ratio for displacement, velocity, accel.
  const std::size_t slash = u.find('/');
  const std::string num_u = u.substr(0, slash), den_u = u.substr(slash + 1);
  const char* rate = q == Quantity::mobility ? "/s" : "/s^2";
  if (out) return "(" + num_u + rate + ")/" + den_u;
  return num_u + "/(" + den_u + rate + ")";
}

std::vector<const FunctionInfo*> resolve_functions(const std::vector<std::string>& list,
                                                   const FrfOptions& options) {
  std::vector<const FunctionInfo*> out;
  for (const auto& name : list) {
    const FunctionInfo* f = find_function(name);
    if (f == nullptr) {
      std::string valid;
      for (const auto& g : function_table()) {
        if (!valid.empty()) valid += ' ';
        valid += g.name;
      }
      throw InputError("functions", "unknown function '" + name + "'; valid names: " + valid);
    }
    if (f->kind != FunctionKind::free_t && !options.at_contact_point()) {
      throw InputError("functions", "'" + name +
                                        "' is defined at the contact point (phi = phi0 = -90 "
                                        "deg); at other points use the T names (T11 ... T55)");
    }
    out.push_back(f);
  }
  return out;
}

bool evaluate_named(const FrfModel& model, FrfWorkspace& ws, double w,
                    std::span<const FunctionInfo* const> fns, Quantity quantity,
                    std::span<cdouble> out) {
  evaluate_transfer(model, ws, w, ws.free);
  return detail::named_from_transfer(model, ws.free, w, fns, quantity, out);
}

bool detail::named_from_transfer(const FrfModel& model, const TransferMatrix& free, double w,
                                 std::span<const FunctionInfo* const> fns, Quantity quantity,
                                 std::span<cdouble> out) {
  bool need_case = false;
  for (const auto* f : fns) need_case = need_case || f->kind == FunctionKind::case_fn;
  CaseValues cv{};
  cdouble dets[2] = {};
  for (const auto* f : fns) {
    if (f->kind == FunctionKind::determinant) {
      dets[0] = contact_determinant(free.T);
      dets[1] = case2_determinant(free.T);  // from the full H: any ring (errata D1)
      break;
    }
  }
  if (need_case) {
    // The closed forms (7.15)-(7.22) assume the zero pattern of Eq. (6.12); the rotating extensible
    // ring has non-zero H15, H23, H24, H45 (docs/errata.md, D1), so it takes the general synthesis.
    cv = model.options().ring == RingType::inextensible ? case_functions_closed_form(free.T)
                                                        : case_functions_generic(free.T);
  }
  bool ok = true;
  for (std::size_t i = 0; i < fns.size() && i < out.size(); ++i) {
    const FunctionInfo& f = *fns[i];
    const cdouble v = f.kind == FunctionKind::case_fn ? cv.get(static_cast<CaseFunction>(f.row))
                      : f.kind == FunctionKind::determinant ? dets[f.row]
                                                            : free.T(f.row, f.col);
    out[i] = apply_quantity(f, quantity, w, v);
    ok = ok && finite(out[i]);
  }
  return ok;
}

cdouble apply_quantity(const FunctionInfo& f, Quantity quantity, double omega_rad_s,
                       cdouble receptance) {
  const cdouble jw{0.0, omega_rad_s};
  const cdouble factor = quantity == Quantity::receptance ? cdouble{1.0}
                         : quantity == Quantity::mobility ? jw
                                                          : jw * jw;
  // A motion per force is multiplied by j omega (mobility) or -omega^2 (accelerance); a force per
  // prescribed motion is divided; a motion per motion is unchanged; a determinant (a product of
  // two motions per force) is multiplied twice.
  if (f.kind == FunctionKind::determinant) return receptance * factor * factor;
  if (f.output_motion && !f.input_motion) return receptance * factor;
  if (!f.output_motion && f.input_motion) return receptance / factor;
  return receptance;
}

char function_family(const FunctionInfo& f) {
  if (f.kind == FunctionKind::determinant) return 'd';
  if (f.kind == FunctionKind::case_fn) return f.name[1];  // Ha., Hb., Hg.
  return 'H';
}

int choose_modes(const TireParams& params, FrfOptions options, std::span<const double> omegas,
                 double rel_tol) {
  if (!(rel_tol > 0.0) || rel_tol > 0.1) {
    throw InputError("tol", "tol (relative accuracy) = " + number_text(rel_tol) +
                                " is out of range: allowed (0, 0.1]");
  }
  std::vector<const FunctionInfo*> fns;
  for (const auto& f : function_table()) {
    if (f.kind == FunctionKind::free_t ||
        (options.at_contact_point() && f.kind == FunctionKind::case_fn)) {
      fns.push_back(&f);
    }
  }
  const std::size_t nf = fns.size();
  auto family = [](const FunctionInfo& f) -> std::size_t {
    switch (function_family(f)) {
      case 'a':
        return 1;
      case 'b':
        return 2;
      case 'g':
        return 3;
      default:
        return 0;  // the T elements (the determinants are not among fns)
    }
  };
  constexpr double kVanishing = 1e-9;
  auto evaluate_all = [&](int N) {
    options.modes = N;
    const FrfModel model(params, options);
    FrfWorkspace ws(model);
    std::vector<cdouble> v(omegas.size() * nf);
    for (std::size_t k = 0; k < omegas.size(); ++k) {
      evaluate_named(model, ws, omegas[k], fns, Quantity::receptance,
                     std::span<cdouble>(v.data() + k * nf, nf));
    }
    return v;
  };
  // The step between the two N compared: the plain series converges as N^-1 (extensible ring) to
  // N^-3, so the pair must be N, 2N for the difference to bound the larger N's error; with the
  // tail it converges faster than N^-7 (docs/transfer-functions.md), so N, 1.25 N suffices
  // (1.25^7 - 1 = 3.8 > 1) and picks N four times finer.
  auto step = [&](int n) {
    return options.tail ? std::max(n + 1, static_cast<int>(std::lround(1.25 * n))) : 2 * n;
  };
  int N = 8;
  std::vector<cdouble> prev = evaluate_all(N);
  while (step(N) <= kMaxModes) {
    const std::vector<cdouble> next = evaluate_all(step(N));
    std::vector<double> peak(nf, 0.0), err(nf, 0.0);
    double family_peak[4] = {};
    for (std::size_t j = 0; j < nf; ++j) {
      for (std::size_t k = 0; k < omegas.size(); ++k) {
        peak[j] = std::max(peak[j], std::abs(next[k * nf + j]));
        err[j] = std::max(err[j], std::abs(next[k * nf + j] - prev[k * nf + j]));
      }
      if (std::isfinite(peak[j])) {
        family_peak[family(*fns[j])] = std::max(family_peak[family(*fns[j])], peak[j]);
      }
    }
    bool ok = true;
    for (std::size_t j = 0; j < nf && ok; ++j) {
      if (!std::isfinite(peak[j])) continue;
      // a function below kVanishing of its family's largest is taken as vanishing (by symmetry:
      // T12 at Omega = 0, H_beta2 and H_beta3 of the non-rotating extensible ring; its values are
      // rounding) and checked against the family's largest instead of its own
      const double fam = family_peak[family(*fns[j])];
      const double scale = peak[j] <= kVanishing * fam ? fam : peak[j];
      if (err[j] > rel_tol * scale) ok = false;
    }
    N = step(N);
    if (ok) return N;
    prev = next;
  }
  throw InputError("tol", "tol (relative accuracy) = " + number_text(rel_tol) +
                              " is not reached with N <= " + std::to_string(kMaxModes) + " modes");
}

}  // namespace ringtire
