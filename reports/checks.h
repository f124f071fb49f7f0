#pragma once
// Small predicates on data series for the "must show" checks of the figures.

#include <string>
#include <vector>

#include "reports/data_table.h"

namespace ringtire::report::checks {

/// |values| of a column.
std::vector<double> abs_column(const DataTable& t, const std::string& name);
/// True when v never decreases by more than rel_tol * max|v| from one point to the next.
bool non_decreasing(const std::vector<double>& v, double rel_tol);
/// (v.back() - v.front()) / v.back()
double relative_rise(const std::vector<double>& v);
/// Slope d log(y) / d log(x) between points i and j.
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t i,
                    std::size_t j);
/// Index of the minimum.
std::size_t argmin(const std::vector<double>& v);
/// Number of sign changes around a closed curve (periodic samples; the duplicate end point, if
/// equal to the first, is ignored).
int periodic_sign_changes(const std::vector<double>& v, double zero_tol);
/// max |v| and max |v - mean| / max |v|.
double max_abs(const std::vector<double>& v);
double relative_spread(const std::vector<double>& v);
/// "%.4g" formatting for details.
std::string num(double v);

}  // namespace ringtire::report::checks
