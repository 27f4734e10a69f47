// Cuts a skeleton into branches between roots, branch nodes and tips.

#include <algorithm>
#include <deque>

#include "geoskel/branches.hpp"
#include "refine/skeleton_children.hpp"

namespace geoskel {
namespace {

/// A branch to be traced: it starts at `start` (a root or branch node) and goes on to `next`.
struct PendingBranch {
  std::uint32_t start;
  std::uint32_t next;
  std::int32_t parent;
};

/// The nodes from `next` down its one-child chain, ending at a tip or a branch node.
std::vector<std::uint32_t> trace_chain(const detail::SkeletonChildren& children,
                                       std::uint32_t next) {
  std::vector<std::uint32_t> chain{next};
  while (children.count(chain.back()) == 1) chain.push_back(children.of(chain.back())[0]);
  return chain;
}

class BranchSplitter {
 public:
  explicit BranchSplitter(const Skeleton& skeleton) : skeleton_(skeleton), children_(skeleton) {}

  std::vector<Branch> split() {
    for (std::uint32_t node = 0; node < skeleton_.size(); ++node) {
      if (skeleton_.nodes[node].parent < 0) start_tree(node);
    }
    return std::move(branches_);
  }

 private:
  void start_tree(std::uint32_t root) {
    const auto roots_children = children_.of(root);
    if (roots_children.size() == 2) {
      add_root_through_branch(root, roots_children[0], roots_children[1]);
    } else if (roots_children.empty()) {
      add_branch({root}, -1);
    } else {
      for (const std::uint32_t child : roots_children) pending_.push_back({root, child, -1});
    }
    trace_pending();
  }

  /// The two sides of a root with two children, joined into one branch through the root.
  void add_root_through_branch(std::uint32_t root, std::uint32_t first, std::uint32_t second) {
    std::vector<std::uint32_t> nodes = trace_chain(children_, first);
    std::reverse(nodes.begin(), nodes.end());
    nodes.push_back(root);
    const std::vector<std::uint32_t> other = trace_chain(children_, second);
    nodes.insert(nodes.end(), other.begin(), other.end());
    const std::uint32_t front = nodes.front();
    const std::uint32_t back = nodes.back();
    const std::int32_t index = add_branch(std::move(nodes), -1);
    queue_children_of(front, index);
    queue_children_of(back, index);
  }

  void trace_pending() {
    while (!pending_.empty()) {
      const PendingBranch pending = pending_.front();
      pending_.pop_front();
      std::vector<std::uint32_t> nodes{pending.start};
      const std::vector<std::uint32_t> chain = trace_chain(children_, pending.next);
      nodes.insert(nodes.end(), chain.begin(), chain.end());
      const std::uint32_t end = nodes.back();
      const std::int32_t index = add_branch(std::move(nodes), pending.parent);
      queue_children_of(end, index);
    }
  }

  void queue_children_of(std::uint32_t node, std::int32_t branch) {
    if (children_.count(node) < 2) return;
    for (const std::uint32_t child : children_.of(node)) pending_.push_back({node, child, branch});
  }

  std::int32_t add_branch(std::vector<std::uint32_t> nodes, std::int32_t parent) {
    Branch branch;
    branch.component = skeleton_.nodes[nodes.front()].component;
    branch.nodes = std::move(nodes);
    branch.parent = parent;
    branch.order = parent < 0 ? 0 : branches_[static_cast<std::size_t>(parent)].order + 1;
    branches_.push_back(std::move(branch));
    return static_cast<std::int32_t>(branches_.size() - 1);
  }

  const Skeleton& skeleton_;
  detail::SkeletonChildren children_;
  std::deque<PendingBranch> pending_;
  std::vector<Branch> branches_;
};

}  // namespace

std::vector<Branch> split_into_branches(const Skeleton& skeleton) {
  return BranchSplitter(skeleton).split();
}

double branch_length(const Skeleton& skeleton, const Branch& branch) {
  double length = 0.0;
  for (std::size_t i = 1; i < branch.nodes.size(); ++i) {
    length += norm(skeleton.nodes[branch.nodes[i]].position -
                   skeleton.nodes[branch.nodes[i - 1]].position);
  }
  return length;
}

}  // namespace geoskel
