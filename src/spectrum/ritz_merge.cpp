#include "spectrum/ritz_merge.h"

#include <algorithm>
#include <cmath>

namespace mnk::spectrum {

bool same_cluster(double lo, double lo_reach, double hi, double hi_reach, double floor) {
  const double size = std::max({std::abs(lo), std::abs(hi), lo_reach, hi_reach, floor});
  return hi - lo <= kMatchTol * size;
}

RitzSet merge_runs(const RitzSet& a, const RitzSet& b, double floor, bool with_vectors) {
  struct Item {
    double v, reach;
    int src, idx;
  };
  std::vector<Item> all;
  all.reserve(a.values.size() + b.values.size());
  for (int src = 0; src < 2; ++src) {
    const RitzSet& r = src == 0 ? a : b;
    for (std::size_t i = 0; i < r.values.size(); ++i) all.push_back({r.values[i], r.reach[i], src, static_cast<int>(i)});
  }
  std::stable_sort(all.begin(), all.end(), [](const Item& x, const Item& y) { return x.v < y.v; });
  RitzSet out;
  for (std::size_t first = 0; first < all.size();) {
    std::size_t last = first + 1;
    while (last < all.size() && same_cluster(all[last - 1].v, all[last - 1].reach, all[last].v, all[last].reach, floor))
      ++last;
    int count[2] = {0, 0};
    double reach[2] = {0.0, 0.0};
    for (std::size_t q = first; q < last; ++q) {
      ++count[all[q].src];
      reach[all[q].src] = std::max(reach[all[q].src], all[q].reach);
    }
    const int take = count[1] != count[0] ? (count[1] > count[0] ? 1 : 0) : (reach[1] < reach[0] ? 1 : 0);
    const RitzSet& from = take == 0 ? a : b;
    for (std::size_t q = first; q < last; ++q)
      if (all[q].src == take) {
        out.values.push_back(all[q].v);
        out.reach.push_back(all[q].reach);
        if (with_vectors) out.vectors.push_back(from.vectors[static_cast<std::size_t>(all[q].idx)]);
      }
    first = last;
  }
  return out;
}

}  // namespace mnk::spectrum
