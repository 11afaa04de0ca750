#include "analysis/equilibration.h"

#include <cmath>
#include <cstddef>
#include <limits>

#include "math/error.h"

namespace fpk {

EquilibrationCut mser_cut(const std::vector<double>& x, size_t batch, double max_fraction) {
  if (batch < 1) throw Error("mser_cut: batch must be >= 1");
  if (!(max_fraction > 0.0) || !(max_fraction < 1.0)) throw Error("mser_cut: max_fraction must lie in (0, 1)");
  EquilibrationCut cut;
  cut.batch = batch;
  const size_t m = x.size() / batch;
  if (m < 4) {
    cut.mser = std::numeric_limits<double>::quiet_NaN();
    return cut;
  }
  std::vector<double> z(m, 0.0);
  for (size_t j = 0; j < m; ++j) {
    double s = 0.0;
    for (size_t i = j * batch; i < (j + 1) * batch; ++i) s += x[i];
    z[j] = s / static_cast<double>(batch);
  }
  size_t dmax = static_cast<size_t>(max_fraction * static_cast<double>(m));
  if (dmax > m - 2) dmax = m - 2;  // keep at least two batches
  // Welford's update from the back: after adding z_d, (mean, m2) describe the suffix z_d .. z_{m-1}.
  std::vector<double> score(dmax + 1, 0.0);
  double mean = 0.0, m2 = 0.0;
  size_t count = 0;
  for (size_t j = m; j-- > 0;) {
    ++count;
    const double delta = z[j] - mean;
    mean += delta / static_cast<double>(count);
    m2 += delta * (z[j] - mean);
    if (j <= dmax) score[j] = m2 / (static_cast<double>(count) * static_cast<double>(count));
  }
  size_t best = 0;
  for (size_t d = 1; d <= dmax; ++d)
    if (score[d] < score[best]) best = d;
  cut.discarded = best * batch;
  cut.mser = score[best];
  cut.at_limit = dmax > 0 && best == dmax;
  return cut;
}

EquilibratedMean equilibrated_average(const std::vector<double>& x, size_t blocks, size_t batch, double max_fraction) {
  EquilibratedMean r;
  r.cut = mser_cut(x, batch, max_fraction);
  const std::vector<double> kept(x.begin() + static_cast<std::ptrdiff_t>(r.cut.discarded), x.end());
  r.kept = kept.size();
  r.stat = block_average(kept, blocks);
  return r;
}

}  // namespace fpk
