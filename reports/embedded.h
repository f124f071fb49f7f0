#pragma once
// The report's templates (templates/) and the errata (docs/errata.md), compiled into the library
// at build time (reports/embed.cmake), so that `ringtire report` needs no data files at run time.

#include <string>
#include <string_view>

namespace ringtire::report {

/// The content of an embedded file by its path in the source tree ("templates/report.css").
/// Throws std::out_of_range naming the path when it was not embedded.
std::string_view embedded_file(std::string_view path);

}  // namespace ringtire::report
