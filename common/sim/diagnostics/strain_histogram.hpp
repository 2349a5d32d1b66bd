#pragma once
// Strain histogram of Sec. V.B / Fig 8 / Table IV: per element E_h = E/E0 - 1, bins of width
// `bin_width` centred at zero (bin k covers [(k-1/2)w, (k+1/2)w)), each element adds E0/A0, so
// the weights sum to 1.
#include <vector>

namespace ghostflow::sim {

struct StrainHistogram {
  double bin_width = 0;
  std::vector<double> centres;  // k * bin_width for k = kmin..kmax
  std::vector<double> weights;  // same length, sums to 1
  int capsule = 0;              // which capsule of the run it describes
};

StrainHistogram strain_histogram(const std::vector<double>& area_now,
                                 const std::vector<double>& area_ref, double bin_width);

}  // namespace ghostflow::sim
