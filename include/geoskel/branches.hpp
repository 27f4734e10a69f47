#pragma once

// The skeleton cut into branches: the unit in which tree (QSM) and vessel tools report.

#include <cstdint>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel {

/// One branch: a maximal chain of skeleton nodes with no branch node inside it. It runs from a
/// root or a branch node to a tip or the next branch node; a branch node is the last node of
/// the branch coming into it and the first node of each branch leaving it.
struct Branch {
  /// Node indices in order along the branch, starting at its end nearest the root.
  std::vector<std::uint32_t> nodes;
  /// The branch this one leaves from (the branch whose last node is this one's first), -1 for a
  /// branch that starts at a root.
  std::int32_t parent = -1;
  /// 0 for a branch that starts at a root (the stem, as in TreeQSM), parent's order + 1.
  std::uint32_t order = 0;
  std::uint32_t component = 0;  ///< the skeleton tree (input component) it belongs to
};

/// Cuts every tree of `skeleton` into branches, numbered breadth-first from the roots so that a
/// branch's parent has a smaller index than the branch.
///
/// A root with exactly two children lies in the middle of one curve (the source was chosen
/// there): its two sides form one branch, which then starts at the tip of its first side. A lone
/// node is a branch of one node. Every edge of the skeleton lies in exactly one branch.
std::vector<Branch> split_into_branches(const Skeleton& skeleton);

/// Length of a branch's polyline, in cloud units.
double branch_length(const Skeleton& skeleton, const Branch& branch);

/// Strahler order of every branch of split_into_branches' output (parents before children):
/// 1 for a branch without children, else the largest of its children's orders, plus 1 when two
/// or more children have that largest order.
std::vector<std::uint32_t> strahler_orders(const std::vector<Branch>& branches);

}  // namespace geoskel
