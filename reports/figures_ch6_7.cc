// Chapters 6 and 7 figures: transfer functions of the free tire-wheel system and of the Case
// I/II/III boundary conditions. Their data come from the transfer-function solver; until it is
// part of this build they are listed as not yet computed (never invented data).
#include "reports/figure.h"

namespace ringtire::report {
namespace {

FigureSpec pending(const std::string& id, int chapter, const std::string& caption,
                   const std::string& panel, const std::string& why) {
  FigureSpec f;
  f.id = id;
  f.chapter = chapter;
  f.caption = caption;
  f.panel = panel;
  f.pending = why;
  return f;
}

}  // namespace

void add_chapter6_7_figures(std::vector<FigureSpec>& out) {
  const std::string solver = "the transfer-function solver (Chs. 6, 7) is not yet part of this "
                             "build";
  const std::string c62 = "Transfer functions of a free, non-rotating tire-wheel system";
  const std::string c63 = "Transfer functions of a free, rotating tire-wheel system";
  out.push_back(pending("6.2a", 6, c62, "(a) contact-point functions H11, H22, H12", solver));
  out.push_back(pending("6.2b", 6, c62, "(b) wheel and cross functions", solver));
  out.push_back(pending("6.3a", 6, c63, "(a) contact-point functions, Ω = 100 rad/s", solver));
  out.push_back(pending("6.3b", 6, c63, "(b) wheel and cross functions, Ω = 100 rad/s", solver));
  const std::string c71 = "Transfer functions of the non-rotating tire-wheel system under "
                          "various boundary conditions (Ω = 0)";
  const std::string c72 = "Transfer functions of the rotating tire-wheel system under various "
                          "boundary conditions (Ω = 100 rad/s)";
  const char* cases[] = {"(a) Case I", "(b) Case II", "(c) Case III"};
  const char* letters[] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) out.push_back(pending(std::string("7.1") + letters[i], 7, c71, cases[i], solver));
  for (int i = 0; i < 3; ++i) out.push_back(pending(std::string("7.2") + letters[i], 7, c72, cases[i], solver));
}

}  // namespace ringtire::report
