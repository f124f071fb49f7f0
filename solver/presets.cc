// Concrete tires of the thesis. Each preset states where its numbers come from.
#include <ringtire/params.h>

namespace ringtire {
namespace {

// Tables 8.2 and 8.3: Pirelli P4 175/70R13 at p0 = 2 bar. EI, kw, kv were estimated from the
// fixed-wheel frequencies n = 0, 5, 6 of Table 8.1 with Eq. (8.3). The thesis gives no EA for this
// tire (it uses the in-extensible ring); Table 3.1's 6e5 N stands in for the extensible ring.
TireParams pirelli_common() {
  TireParams p;
  p.R = 0.280;
  p.b = 0.130;
  p.rhoA = 2.500;
  p.EI = 1.571;
  p.EA = 6e5;
  p.kw = 1.156e6;
  p.kv = 4.699e5;
  p.p0 = 2e5;
  p.mt = 6.900;
  p.Rr = 0.160;  // not printed; 0.160 m reproduces the thesis (docs/errata.md, Eq. 8.4)
  return p;
}

}  // namespace

std::vector<std::string> preset_names() {
  return {"bohm", "pirelli-heavy", "pirelli-light", "fig-5-8"};
}

std::string preset_description(std::string_view name) {
  if (name == "bohm") return "Table 3.1 of the thesis: the tire of Chapters 3-7";
  if (name == "pirelli-heavy") {
    return "Pirelli P4 175/70R13 at p0 = 2 bar on the heavy steel wheel, Tables 8.2 and 8.3";
  }
  if (name == "pirelli-light") {
    return "Pirelli P4 175/70R13 at p0 = 2 bar on the light alloy wheel, Tables 8.2 and 8.3";
  }
  if (name == "fig-5-8") return "the tire of Fig. 5.8 (contact pressure patterns), docs/contact.md";
  (void)preset(name);  // InputError listing the presets
  return "";
}

TireParams preset(std::string_view name) {
  if (name == "bohm") return TireParams{};  // Table 3.1 (the defaults of TireParams)
  if (name == "pirelli-heavy") {
    TireParams p = pirelli_common();
    p.m = 24.900;  // Table 8.2, heavy steel wheel
    p.Ir = 0.319;
    return p;
  }
  if (name == "pirelli-light") {
    TireParams p = pirelli_common();
    p.m = 3.550;  // Table 8.2, light alloy wheel
    p.Ir = 0.045;
    return p;
  }
  if (name == "fig-5-8") {
    // Fig. 5.8 (contact pressure patterns): the thesis prints R, b, tau and kv = 0 only; its other
    // values come from a paper it cites without printing them. Chosen (docs/contact.md): with
    // EI = 8 N m^2 and kw = 4 p0 the patterns of Fig. 5.8 appear (a central dip at d0 = 0.04 m
    // that deepens as p0 falls, none at d0 = 0.02 m). k2 = E b / tau with E = 7 MPa tread rubber.
    TireParams p;  // Table 3.1 for m, Ir, EA, lambda, which the contact solution does not use
    p.R = 0.300;   // Fig. 5.8
    p.b = 0.140;   // Fig. 5.8
    p.tau = 0.014; // Fig. 5.8
    p.kv = 0.0;    // Fig. 5.8
    p.rhoA = 2.5;  // chosen: a belt of the Pirelli tire's mass per length (Table 8.3)
    p.EI = 8.0;    // chosen: a stiff belt, needed for the concave pattern
    p.p0 = 2e5;    // chosen: the middle of the three pressures 1.5, 2.0, 2.5 bar
    p.kw = 8e5;    // chosen: kw = 4 p0
    p.k2 = 7e7;    // chosen: 7e6 N/m^2 * 0.14 m / 0.014 m
    return p;
  }
  std::string list;
  for (const auto& n : preset_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown preset '" + std::string(name) + "'; valid presets: " + list);
}

}  // namespace ringtire
