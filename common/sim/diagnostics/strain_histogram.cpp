// Strain histogram (Sec. V.B): reference-area-weighted distribution of element area change.
#include "sim/diagnostics/strain_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {

StrainHistogram strain_histogram(const std::vector<double>& area_now,
                                 const std::vector<double>& area_ref, double bin_width) {
  if (!(bin_width > 0)) throw std::invalid_argument("strain_histogram: bin_width must be > 0");
  if (area_now.size() != area_ref.size())
    throw std::invalid_argument("strain_histogram: area_now and area_ref differ in size");
  StrainHistogram h;
  h.bin_width = bin_width;
  if (area_ref.empty()) return h;
  double A0 = 0;
  for (double a : area_ref) A0 += a;
  if (!(A0 > 0)) throw std::invalid_argument("strain_histogram: reference area must be > 0");
  // Bin k covers [(k - 1/2) w, (k + 1/2) w): round half up, so a bin is centred on k w.
  std::vector<long> bin(area_now.size());
  for (std::size_t e = 0; e < area_now.size(); ++e) {
    const double strain = area_now[e] / area_ref[e] - 1.0;
    if (!std::isfinite(strain)) throw std::invalid_argument("strain_histogram: non-finite area ratio");
    bin[e] = static_cast<long>(std::floor(strain / bin_width + 0.5));
  }
  const auto [lo, hi] = std::minmax_element(bin.begin(), bin.end());
  const long kmin = *lo, kmax = *hi;
  // A blown-up mesh (E/E0 in the thousands) would ask for millions of bins: refuse, don't allocate.
  if (kmax - kmin > 10'000'000) throw std::invalid_argument("strain_histogram: strain range too wide");
  h.centres.resize(kmax - kmin + 1);
  h.weights.assign(kmax - kmin + 1, 0.0);  // empty bins between kmin and kmax stay, with weight 0
  for (long k = kmin; k <= kmax; ++k) h.centres[k - kmin] = static_cast<double>(k) * bin_width;
  for (std::size_t e = 0; e < bin.size(); ++e) h.weights[bin[e] - kmin] += area_ref[e] / A0;
  return h;
}

}  // namespace ghostflow::sim
