#pragma once
// Polynomial baseline correction of an acceleration record (Boore & Bommer 2005, Soil Dyn.
// Earthq. Eng. 25, §4): a small offset in the digitised acceleration integrates into a velocity
// that drifts and a displacement that grows without bound. The polynomial q(t) of `degree`
// (0: a constant, 1: linear, 2: quadratic) whose integral best fits the record's velocity in
// least squares, v(t) ~ integral_0^t q, is subtracted from the acceleration:
//   a_c(t_i) = a(t_i) - q(t_i),  min_q sum_i (v(t_i) - Q(t_i))^2,  Q(t) = integral_{t_0}^t q.
#include <string>
#include <vector>

#include "seismic/record.hpp"

namespace seiche::seismic {

// "none" (-1), "constant" (0), "linear" (1), "quadratic" (2); InputError for other names.
int baseline_degree(const std::string& name);
std::vector<std::string> baseline_names();

// Subtracts the fitted polynomial (degree < 0: nothing).
void correct_baseline(Record& r, int degree);

}  // namespace seiche::seismic
