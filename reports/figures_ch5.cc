// Chapter 5 figures: rolling contact with a flat road. Their data come from the contact solver;
// until it is part of this build they are listed as not yet computed (never invented data).
#include "reports/figure.h"

namespace ringtire::report {
namespace {

FigureSpec pending(const std::string& id, const std::string& caption, const std::string& panel,
                   const std::string& why) {
  FigureSpec f;
  f.id = id;
  f.chapter = 5;
  f.caption = caption;
  f.panel = panel;
  f.pending = why;
  return f;
}

}  // namespace

void add_chapter5_figures(std::vector<FigureSpec>& out) {
  const std::string solver = "the contact solver (Ch. 5) is not yet part of this build";
  out.push_back(pending("5.3", "Amplitude-mode number relation", "", solver));
  out.push_back(pending("5.5a", "Convergence of the radial treadband displacement (Ω = 100 rad/s, "
                        "λ = 0.05)", "(a) d0 = 0.015 m", solver));
  out.push_back(pending("5.5b", "Convergence of the radial treadband displacement (Ω = 100 rad/s, "
                        "λ = 0.05)", "(b) d0 = 0.03 m", solver));
  out.push_back(pending("5.6a", "Convergence of the contact pressure distribution",
                        "(a) d0 = 0.015 m", solver));
  out.push_back(pending("5.6b", "Convergence of the contact pressure distribution",
                        "(b) d0 = 0.03 m", solver));
  out.push_back(pending("5.7", "Comparison with measured contact pressure (Yamagishi)", "",
                        "not reproduced: the thesis compares with measurements and tire "
                        "parameters of Yamagishi that it does not print, and the report does not "
                        "invent them"));
  out.push_back(pending("5.8a", "Pressure distribution patterns (R = 0.3 m, b = 0.14 m, "
                        "τ = 0.014 m, kv = 0)", "(a) d0 = 0.04 m", solver));
  out.push_back(pending("5.8b", "Pressure distribution patterns (R = 0.3 m, b = 0.14 m, "
                        "τ = 0.014 m, kv = 0)", "(b) d0 = 0.02 m", solver));
  const std::string c59 = "Influence of rotating speed on the contact pressure (d0 = 0.02 m)";
  out.push_back(pending("5.9a", c59, "(a) λ = 0.05", solver));
  out.push_back(pending("5.9b", c59, "(b) λ = 0.10", solver));
  out.push_back(pending("5.9c", c59, "(c) λ = 0.15", solver));
  out.push_back(pending("5.10", "Influence of rotating speed on the contact angles (d0 = 0.02 m)",
                        "", solver));
  out.push_back(pending("5.11", "Vertical axle force vs tire deflection (λ = 0.10)", "", solver));
  out.push_back(pending("5.12", "Contact angles vs tire deflection (λ = 0.10)", "", solver));
}

}  // namespace ringtire::report
