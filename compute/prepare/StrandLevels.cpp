#include "StrandLevels.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

#include "HairLayout.h"

namespace hs::compute {

namespace {

// i with its lowest `bits` bits in reverse order.
std::uint32_t reversed(std::uint32_t i, int bits) {
  std::uint32_t r = 0;
  for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1u) << (bits - 1 - b);
  return r;
}

} // namespace

StrandLevels strandLevels(const HairLayout& layout) {
  StrandLevels levels;
  const std::size_t n = layout.strands.size();
  levels.key.assign(n, 0.0f);
  levels.rank.assign(n, 0);
  for (const gpu::WispGpu& w : layout.wisps) {
    if (w.strandCount == 0) continue;
    // The imitators 1 .. count-1 by the bit reversal of k - 1 over the bits that hold count - 2.
    const std::uint32_t imitators = w.strandCount - 1;
    const int bits = imitators > 1 ? std::bit_width(imitators - 1) : 0;
    std::vector<std::uint32_t> byRank(imitators);
    std::iota(byRank.begin(), byRank.end(), 0u);
    std::sort(byRank.begin(), byRank.end(),
              [&](std::uint32_t a, std::uint32_t b) { return reversed(a, bits) < reversed(b, bits); });
    levels.rank[w.firstStrand] = 0;
    for (std::uint32_t r = 0; r < imitators; ++r) levels.rank[w.firstStrand + 1 + byRank[r]] = r + 1;
    for (std::uint32_t s = 0; s < w.strandCount; ++s)
      levels.key[w.firstStrand + s] = levelKey(levels.rank[w.firstStrand + s], w.strandCount);
  }
  levels.order.resize(n);
  std::iota(levels.order.begin(), levels.order.end(), 0u);
  std::stable_sort(levels.order.begin(), levels.order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return levels.key[a] < levels.key[b]; });
  return levels;
}

std::uint32_t StrandLevels::drawnAt(float fraction) const {
  if (fraction >= 1.0f) return static_cast<std::uint32_t>(order.size());
  const auto end = std::partition_point(order.begin(), order.end(), [&](std::uint32_t s) { return key[s] < fraction; });
  return static_cast<std::uint32_t>(end - order.begin());
}

std::uint32_t drawnInWisp(std::uint32_t strands, float level) {
  if (level >= 1.0f) return strands;
  // The keys rise with the rank: count from the estimate to the exact boundary.
  auto drawn = static_cast<std::uint32_t>(std::min<double>(strands, std::ceil(static_cast<double>(level) * strands)));
  while (drawn > 0 && levelKey(drawn - 1, strands) >= level) --drawn;
  while (drawn < strands && levelKey(drawn, strands) < level) ++drawn;
  return drawn;
}

float levelFraction(std::uint64_t strands, std::uint64_t total) {
  if (total == 0 || strands >= total) return 1.0f;
  return std::max(static_cast<float>(static_cast<double>(strands) / static_cast<double>(total)), 1e-6f);
}

} // namespace hs::compute
