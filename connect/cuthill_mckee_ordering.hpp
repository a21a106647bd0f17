#pragma once
// A fill-reducing ordering for band-like sparse systems: reverse Cuthill-McKee, a breadth-first
// numbering from a pseudo-peripheral unknown, reversed. The connection's systems are bands along
// the curves, closed into rings; breadth-first search numbers a ring from both sides at once,
// which turns the ring into a band of about three times its half width and leaves the factor nothing to
// fill outside it. It takes one pass over the pattern: the approximate minimum degree ordering
// took longer than the factorisation it served (2 ms against 0.3 on the example's blends).

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace brep::connect {

// `pattern`: square with a symmetric pattern (values ignored). The order as a permutation P with
// P.indices()[new] = old, the convention of Eigen's orderings (each component of the graph
// numbered in turn).
Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> reverse_cuthill_mckee(const Eigen::SparseMatrix<double>& pattern);

// The ordering as an Eigen ordering method, for Eigen::SimplicialLDLT and its kin.
struct CuthillMcKeeOrdering {
  template <typename Matrix>
  void operator()(const Matrix& a, Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& perm) const {
    perm = reverse_cuthill_mckee(a);  // no copy when `a` is already a compressed SparseMatrix<double>
  }
};

}  // namespace brep::connect
