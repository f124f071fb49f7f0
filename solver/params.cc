#include <ringtire/params.h>

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

namespace ringtire {
namespace {

// The ranges are wide physical bounds: every passenger-car, truck or test tire fits, while a
// mistyped exponent (kw = 7.63e15) or a unit slip (R in mm) is caught.
constexpr std::array<ParamInfo, 15> kParams{{
    {"R", &TireParams::R, "m", "ring (treadband) mean radius", 0.0, true, 5.0},
    {"b", &TireParams::b, "m", "ring width", 0.0, true, 2.0},
    {"rhoA", &TireParams::rhoA, "kg/m", "ring mass per unit length", 0.0, true, 1e3},
    {"m", &TireParams::m, "kg", "wheel mass", 0.0, true, 1e4},
    {"Ir", &TireParams::Ir, "kg m^2", "wheel moment of inertia", 0.0, true, 1e4},
    {"EI", &TireParams::EI, "N m^2", "bending stiffness of the ring", 0.0, true, 1e7},
    {"EA", &TireParams::EA, "N", "extensional stiffness of the ring", 0.0, true, 1e13},
    {"kw", &TireParams::kw, "N/m^2", "radial foundation stiffness", 0.0, false, 1e10},
    {"kv", &TireParams::kv, "N/m^2", "tangential foundation stiffness", 0.0, false, 1e10},
    {"p0", &TireParams::p0, "N/m^2", "inflation pressure", 0.0, false, 1e7},
    {"lambda", &TireParams::lambda, "-", "dimensionless damping coefficient", 0.0, false, 1.0},
    {"k2", &TireParams::k2, "N/m^2", "tread stiffness per unit length", 0.0, true, 1e12},
    {"tau", &TireParams::tau, "m", "tread thickness", 0.0, false, 1.0},
    {"mt", &TireParams::mt, "kg", "total tire mass (0 = not given)", 0.0, false, 1e4},
    {"Rr", &TireParams::Rr, "m", "wheel (rim) radius", 0.0, true, 5.0},
}};

std::string format_number(double v, int digits = 12) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

void check_range(const ParamInfo& info, double value) {
  const bool low_ok = info.lo_open ? value > info.lo : value >= info.lo;
  if (!std::isfinite(value) || !low_ok || value > info.hi) {
    throw InputError("parameter '" + std::string(info.key) + "' (" + info.help + ") = " +
                     format_number(value) + " " + info.unit + " is out of range: allowed " +
                     param_range_text(info));
  }
}

}  // namespace

std::span<const ParamInfo> param_table() { return kParams; }

const ParamInfo* find_param(std::string_view key) {
  for (const auto& info : kParams) {
    if (key == info.key) return &info;
  }
  return nullptr;
}

std::string param_keys_list() {
  std::string out;
  for (const auto& info : kParams) {
    if (!out.empty()) out += ", ";
    out += info.key;
  }
  return out;
}

std::string param_range_text(const ParamInfo& info) {
  return std::string(info.lo_open ? "(" : "[") + format_number(info.lo, 6) + ", " +
         format_number(info.hi, 6) + "] " + info.unit;
}

void set_param(TireParams& p, std::string_view key, double value) {
  const ParamInfo* info = find_param(key);
  if (info == nullptr) {
    throw InputError("unknown parameter '" + std::string(key) + "'; valid keys: " +
                     param_keys_list());
  }
  check_range(*info, value);
  p.*(info->field) = value;
}

ParamOverride parse_param_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError("set", "a parameter override expects KEY=VALUE, got '" +
                                std::string(assignment) + "'; valid keys: " + param_keys_list());
  }
  const std::string key(assignment.substr(0, eq));
  const std::string text(assignment.substr(eq + 1));
  const ParamInfo* info = find_param(key);
  if (info == nullptr) {
    throw InputError("unknown parameter '" + key + "'; valid keys: " + param_keys_list());
  }
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last) {
    throw InputError("parameter '" + key + "': '" + text + "' is not a number (unit " +
                     info->unit + ", allowed " + param_range_text(*info) + ")");
  }
  return {key, value};
}

void set_param_assignment(TireParams& p, std::string_view assignment) {
  const auto [key, value] = parse_param_assignment(assignment);
  set_param(p, key, value);
}

void check_Omega(double Omega_rad_s) {
  if (!std::isfinite(Omega_rad_s) || std::abs(Omega_rad_s) > kMaxAbsOmega_rad_s) {
    std::ostringstream os;
    os.precision(12);
    static_assert(kMaxAbsOmega_rad_s == 1e4, "the message below states the bound");
    os << "Omega (rotating speed) = " << Omega_rad_s
       << " rad/s is out of range: allowed [-1e4, 1e4] rad/s";
    throw InputError("Omega", os.str());
  }
}

TireParams build_params(const ParamSource& source) {
  TireParams p = preset(source.preset);
  if (!source.file_text.empty() || !source.file_name.empty()) {
    p = parse_params_toml(source.file_text, source.file_name, p);
  }
  for (const auto& [key, value] : source.overrides) set_param(p, key, value);
  p.validate();
  return p;
}

double get_param(const TireParams& p, std::string_view key) {
  const ParamInfo* info = find_param(key);
  if (info == nullptr) {
    throw InputError("unknown parameter '" + std::string(key) + "'; valid keys: " +
                     param_keys_list());
  }
  return p.*(info->field);
}

double TireParams::ring_mass_kg() const { return 2.0 * std::numbers::pi * R * rhoA; }

void TireParams::validate() const {
  for (const auto& info : kParams) check_range(info, this->*(info.field));
  if (tau >= R) {
    throw InputError("parameter 'tau' (tread thickness) = " + format_number(tau) +
                     " m must be smaller than the ring radius R = " + format_number(R) + " m");
  }
}

TireParams with_sidewall_correction(const TireParams& p) {
  const double extra_kg = p.mt - p.ring_mass_kg();
  if (!(extra_kg > 0.0)) {
    throw InputError("the sidewall correction (Eqs. 8.4/8.5) needs the total tire mass 'mt' "
                     "larger than the ring mass 2 pi R rhoA = " +
                     format_number(p.ring_mass_kg()) + " kg; mt = " + format_number(p.mt) +
                     " kg");
  }
  if (p.Rr >= p.R) {
    throw InputError("parameter 'Rr' (wheel radius) = " + format_number(p.Rr) +
                     " m must be smaller than the ring radius R = " + format_number(p.R) + " m");
  }
  TireParams out = p;
  out.Ir = p.Ir + extra_kg * p.Rr * p.Rr;  // Eq. (8.4): I'r = Ir + (mt - 2 pi R rhoA) Rr^2
  out.m = p.m + extra_kg;                  // Eq. (8.5): m' = m + (mt - 2 pi R rhoA)
  return out;
}

// ---- model switches -----------------------------------------------------------------------------

const char* to_string(RingType v) {
  return v == RingType::extensible ? "extensible" : "inextensible";
}
const char* to_string(WheelType v) { return v == WheelType::free ? "free" : "fixed"; }
const char* to_string(PressureTerm v) {
  return v == PressureTerm::follower ? "follower" : "omitted";
}
const char* to_string(Frame v) { return v == Frame::rotating ? "rotating" : "nonrotating"; }

RingType parse_ring_type(std::string_view s) {
  if (s == "extensible") return RingType::extensible;
  if (s == "inextensible") return RingType::inextensible;
  throw InputError("ring type '" + std::string(s) + "' is not one of: extensible, inextensible");
}
WheelType parse_wheel_type(std::string_view s) {
  if (s == "free") return WheelType::free;
  if (s == "fixed") return WheelType::fixed;
  throw InputError("wheel '" + std::string(s) + "' is not one of: free, fixed");
}
PressureTerm parse_pressure_term(std::string_view s) {
  if (s == "follower") return PressureTerm::follower;
  if (s == "omitted") return PressureTerm::omitted;
  throw InputError("pressure term '" + std::string(s) + "' is not one of: follower, omitted");
}
Frame parse_frame(std::string_view s) {
  if (s == "rotating") return Frame::rotating;
  if (s == "nonrotating") return Frame::nonrotating;
  throw InputError("frame '" + std::string(s) + "' is not one of: rotating, nonrotating");
}

}  // namespace ringtire
