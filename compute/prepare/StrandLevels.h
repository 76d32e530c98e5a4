// Strand level of detail: the order in which a hairstyle's strands are drawn when fewer than all
// are. Each wisp orders its strands once, the skeleton first, then its imitators in bit-reversed
// spiral order (van der Corput), so that every prefix spreads over the whole wisp, centre to
// rim, instead of filling it from the centre out. A strand's key is its rank over its wisp's
// strand count; drawing a fraction f of the hair draws the strands with key < f, in every wisp
// the same prefix of its order: drawing more adds strands, never moves one (no popping).
#pragma once

#include <cstdint>
#include <vector>

namespace hs::compute {

struct HairLayout;

struct StrandLevels {
  std::vector<float> key;           // per strand of the layout: rank in its wisp / its wisp's strands
  std::vector<std::uint32_t> order; // the strands by key, then by index
  std::vector<std::uint32_t> rank;  // per strand: its place in its wisp's order (0: the skeleton)

  // How many of `order` a fraction in (0, 1] draws (every skeleton at any fraction above 0).
  std::uint32_t drawnAt(float fraction) const;
};

StrandLevels strandLevels(const HairLayout& layout);

// The key of rank `rank` in a wisp of `strands` strands.
inline float levelKey(std::uint32_t rank, std::uint32_t strands) {
  return static_cast<float>(rank) / static_cast<float>(strands);
}
// How many strands of a wisp of `strands` a level draws: the ranks whose key is below it.
std::uint32_t drawnInWisp(std::uint32_t strands, float level);

// The fraction of the hair's strands `strands` of `total` is, in (0, 1] (1 for none or more).
float levelFraction(std::uint64_t strands, std::uint64_t total);

} // namespace hs::compute
