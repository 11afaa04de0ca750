#include "neighbor/size_collections.h"

#include <algorithm>
#include <cmath>

namespace fpk {

SizeCollections group_by_range(const std::vector<double>& list_cut2, int ntypes, const std::vector<size_t>& per_type) {
  SizeCollections col;
  col.of_type.assign(ntypes, -1);
  auto self_range = [&](int t) { return std::sqrt(list_cut2[static_cast<size_t>(t) * ntypes + t]); };
  std::vector<int> present;
  for (int t = 0; t < ntypes; ++t)
    if (per_type[t] > 0) present.push_back(t);
  std::stable_sort(present.begin(), present.end(), [&](int a, int b) { return self_range(a) < self_range(b); });
  double first = 0.0;
  for (int t : present) {
    if (col.range.empty() || self_range(t) > kCollectionRangeRatio * first) {
      first = self_range(t);
      col.range.push_back(0.0);
      col.count.push_back(0);
    }
    col.of_type[t] = static_cast<int>(col.range.size()) - 1;
    col.count.back() += per_type[t];
  }
  for (size_t c = 0; c < col.size(); ++c) col.range[c] = collection_pair_range(col, list_cut2, ntypes, static_cast<int>(c), static_cast<int>(c));
  return col;
}

double collection_pair_range(const SizeCollections& col, const std::vector<double>& list_cut2, int ntypes, int c, int d) {
  double r2 = 0.0;
  for (int a = 0; a < ntypes; ++a)
    for (int b = 0; b < ntypes; ++b)
      if (col.of_type[a] == c && col.of_type[b] == d) r2 = std::max(r2, list_cut2[static_cast<size_t>(a) * ntypes + b]);
  return std::sqrt(r2);
}

}  // namespace fpk
