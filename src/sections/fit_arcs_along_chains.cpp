// Short arcs trusted by agreement along the tube. A single section's circle fit cannot tell a
// short arc of a tube (a branch seen from one scanner position) from a jagged section of a
// sparse scan that happens to fit a wide circle: both have a radius well over the spread of
// their points. Along a tube seen from one side, though, every section is such an arc, and the
// fits of successive sections agree: the same radius and the same offset from barycenter to
// centre. Spurious fits scatter from one level to the next.

#include "sections/fit_arcs_along_chains.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "detail/grouped_indices.hpp"
#include "refine/skeleton_children.hpp"
#include "sections/fit_section_circle.hpp"

namespace geoskel::detail {
namespace {

// Successive fits agree when their radii and their offsets (barycenter to centre) differ by
// at most this share of the radius.
constexpr double kAgreement = 0.25;
// How many nodes up and down the chain must agree.
constexpr int kReach = 2;
// No other section of the arc's level may be this many of its radii from its centre.
constexpr double kNearbySection = 4.0;
// An arc is fitted to every k-th of its crossings, about this many at most: a circle is well
// determined by far fewer, and the sections of a dense cloud are large (a thousand crossings
// on average on the 1M-point benchmark tree, where this stage took 18 ms with all of them and
// 10 ms with this cap).
constexpr std::uint32_t kMaxFitPoints = 256;

struct Fit {
  bool valid = false;
  bool candidate = false;  // an arc fit, not yet trusted
  Vec3 offset;
  double radius = 0.0;
};

/// Whether split_sections trusted the section's own circle (its centre moved off the
/// barycenter).
bool has_trusted_circle(const Section& section) { return section.centre != section.centroid; }

/// The crossings of the sections whose circle split_sections did not trust, grouped by
/// section (rows for all sections; the trusted ones are empty): most sections of a cloud that
/// sees its rings whole are trusted, and so this holds a small share of the crossings.
GroupedIndices untrusted_crossings(const Sections& sections) {
  const std::size_t count = sections.sections.size();
  std::vector<char> untrusted(count);
  for (std::size_t s = 0; s < count; ++s)
    untrusted[s] = has_trusted_circle(sections.sections[s]) ? 0 : 1;
  return GroupedIndices(sections.crossing_section.size(), count, [&](std::size_t c) {
    const std::uint32_t s = sections.crossing_section[c];
    return untrusted[s] != 0 ? std::int64_t{s} : std::int64_t{-1};
  });
}

std::vector<Fit> section_fits(const PointCloud& cloud, const LevelSets& levels,
                              const Sections& sections) {
  const std::size_t count = sections.sections.size();
  const GroupedIndices untrusted = untrusted_crossings(sections);
  std::vector<Fit> fits(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t i = 0; i < signed_count; ++i) {
    const auto s = static_cast<std::size_t>(i);
    const Section& section = sections.sections[s];
    Fit& fit = fits[s];
    if (has_trusted_circle(section)) {
      fit = {true, false, section.centre - section.centroid, section.radius};
      continue;
    }
    const std::span<const std::uint32_t> crossings = untrusted.of(s);
    const std::size_t stride = std::max<std::size_t>(1, crossings.size() / kMaxFitPoints);
    std::vector<Vec3> points;
    points.reserve(crossings.size() / stride + 1);
    for (std::size_t k = 0; k < crossings.size(); k += stride)
      points.push_back(crossing_position(cloud, levels.crossings[crossings[k]]));
    const SectionCircle arc = fit_section_arc(points, section.centroid, section.radius);
    if (arc.fitted) fit = {true, true, arc.centre - section.centroid, arc.radius};
  }
  return fits;
}

/// Whether another section of the same level lies within kNearbySection radii of the arc's
/// centre: the other arcs of a ring cut by a hole, or a branch close by at a junction, where
/// the arc is not the whole of what the level sees of its tube.
bool has_section_nearby(const Sections& sections, std::size_t s, const Fit& fit) {
  const Section& section = sections.sections[s];
  const Vec3 centre = section.centroid + fit.offset;
  for (std::uint32_t t = sections.level_offsets[section.level];
       t < sections.level_offsets[section.level + 1]; ++t) {
    if (t != s && distance(sections.sections[t].centroid, centre) < kNearbySection * fit.radius)
      return true;
  }
  return false;
}

bool agree(const Fit& a, const Fit& b) {
  if (!a.valid || !b.valid) return false;
  const double tolerance = kAgreement * a.radius;
  return std::abs(a.radius - b.radius) <= tolerance && norm(a.offset - b.offset) <= tolerance;
}

/// The chain around each node: its parent and its only child (-1 where the chain ends, at a
/// root, a leaf or a branch node).
struct Chains {
  std::vector<std::int64_t> up;
  std::vector<std::int64_t> down;
};

Chains chains_of(const Skeleton& skeleton) {
  const SkeletonChildren kids(skeleton);
  const std::size_t count = skeleton.size();
  Chains chains{std::vector<std::int64_t>(count, -1), std::vector<std::int64_t>(count, -1)};
  for (std::size_t s = 0; s < count; ++s) {
    if (kids.count(s) == 1) chains.down[s] = kids.of(s)[0];
    const std::int32_t parent = skeleton.nodes[s].parent;
    if (parent >= 0 && kids.count(static_cast<std::size_t>(parent)) == 1) chains.up[s] = parent;
  }
  return chains;
}

/// Whether the fits of at least kReach nodes along the chain, up to kReach each way, all
/// agree with node s's.
bool chain_agrees(std::size_t s, const std::vector<Fit>& fits, const Chains& chains) {
  int neighbours = 0;
  for (const std::vector<std::int64_t>* step : {&chains.up, &chains.down}) {
    std::int64_t next = (*step)[s];
    for (int k = 0; k < kReach && next >= 0; ++k, next = (*step)[static_cast<std::size_t>(next)]) {
      if (!agree(fits[s], fits[static_cast<std::size_t>(next)])) return false;
      ++neighbours;
    }
  }
  return neighbours >= kReach;
}

}  // namespace

std::vector<ArcCentre> fit_arcs_along_chains(const PointCloud& cloud, const LevelSets& levels,
                                             const Sections& sections, const Skeleton& skeleton) {
  const std::size_t count = sections.sections.size();
  std::vector<ArcCentre> arcs(count);
  if (skeleton.size() != count || count == 0) return arcs;  // not link_sections' output
  const std::vector<Fit> fits = section_fits(cloud, levels, sections);
  const Chains chains = chains_of(skeleton);
  for (std::size_t s = 0; s < count; ++s) {
    const Fit& fit = fits[s];
    if (!fit.candidate || has_section_nearby(sections, s, fit) || !chain_agrees(s, fits, chains))
      continue;
    arcs[s] = {true, skeleton.nodes[s].position, sections.sections[s].centroid + fit.offset,
               fit.radius};
  }
  return arcs;
}

void move_nodes_to_arc_centres(const std::vector<ArcCentre>& arcs,
                               const std::vector<std::int32_t>& remap, Skeleton& skeleton) {
  const std::size_t count = std::min(arcs.size(), remap.size());
  std::vector<std::uint32_t> sources(skeleton.size(), 0);
  for (std::size_t s = 0; s < count; ++s) {
    if (remap[s] >= 0) ++sources[static_cast<std::size_t>(remap[s])];
  }
  for (std::size_t s = 0; s < count; ++s) {
    if (!arcs[s].valid || remap[s] < 0) continue;
    const auto target = static_cast<std::size_t>(remap[s]);
    SkeletonNode& node = skeleton.nodes[target];
    if (sources[target] != 1 || node.position != arcs[s].from) continue;
    node.position = arcs[s].centre;
    node.radius = arcs[s].radius;
  }
}

}  // namespace geoskel::detail
