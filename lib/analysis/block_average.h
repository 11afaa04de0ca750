// Mean with a standard error from block averages: the series is cut into
// equal blocks, long enough to decorrelate, and the spread of the block means
// gives the error of the mean.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace fpk {

struct MeanError {
  double mean = 0.0;
  double error = 0.0;  // standard error of the mean; NaN with fewer than 2 blocks
};

inline MeanError block_average(const std::vector<double>& x, size_t blocks = 10) {
  MeanError r;
  const size_t len = blocks > 0 ? x.size() / blocks : 0;
  if (len == 0 || blocks < 2) {
    double s = 0.0;
    for (double v : x) s += v;
    r.mean = x.empty() ? std::nan("") : s / x.size();
    r.error = std::nan("");
    return r;
  }
  std::vector<double> means(blocks, 0.0);
  for (size_t b = 0; b < blocks; ++b) {
    for (size_t i = b * len; i < (b + 1) * len; ++i) means[b] += x[i];
    means[b] /= len;
  }
  double s = 0.0;
  for (double m : means) s += m;
  r.mean = s / blocks;
  double v = 0.0;
  for (double m : means) v += (m - r.mean) * (m - r.mean);
  r.error = std::sqrt(v / (blocks - 1) / blocks);
  return r;
}

}  // namespace fpk
