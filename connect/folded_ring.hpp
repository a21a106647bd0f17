#pragma once
// The folded order of a ring of n blocks, 0, n - 1, 1, n - 2, 2, ...: neighbours around the ring
// end up at most two places apart, so a system coupling blocks up to d apart around the ring is
// banded, about 2d blocks wide, in that order, with nothing to fill outside the band (the order
// reverse Cuthill-McKee finds for a ring, without searching for it). Taken in pairs (positions
// 2q, 2q + 1), the ring becomes a band of pairs d wide, for BlockBandCholesky.

#include <vector>

namespace brep::connect {

// The position of block `k` (0 <= k < n) in the folded order.
inline int folded_position(int k, int n) { return k < (n + 1) / 2 ? 2 * k : 2 * (n - 1 - k) + 1; }

// The sizes of the pairs of folded positions, each block `block` unknowns (the last alone when n is odd).
inline std::vector<int> folded_pair_sizes(int n, int block) {
  std::vector<int> sizes(static_cast<std::size_t>(n / 2), 2 * block);
  if (n % 2 == 1) sizes.push_back(block);
  return sizes;
}

}  // namespace brep::connect
