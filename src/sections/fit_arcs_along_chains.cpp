// Axis points from cylinders fitted along the linked chains. A section's barycenter is its
// tube's axis point only where the level cuts a whole ring straight across. On a tube seen
// from one side (a single scanner position) the barycenter of the half ring is 0.64 r off the
// axis, and where the geodesic front runs obliquely (one-sided tubes, bends, twists) a circle
// in the section's own plane is an ellipse's best circle: on the one-sided helix of the suite
// that plane was 30-55 degrees off the tube's axis and its circle 0.2-0.6 r off the axis.
// Along a chain, though, the barycenters run parallel to the axis, which gives its direction,
// and a cylinder through the section and its neighbours finds the axis however the level cuts
// it. Fits that disagree with their neighbours along the chain are dropped: spurious fits
// scatter from one level to the next.

#include "sections/fit_arcs_along_chains.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "detail/grouped_indices.hpp"
#include "refine/skeleton_children.hpp"
#include "sections/fit_section_circle.hpp"
#include "sections/fit_section_cylinder.hpp"

namespace geoskel::detail {
namespace {

// Successive fits agree when their radii differ by at most this share of the radius, and the
// neighbour's centre lies as close to the section's axis.
constexpr double kAgreement = 0.25;
// How many nodes up and down the chain must agree.
constexpr int kReach = 2;
// No other section of the level may be this many of the fit's radii from its centre: there
// the level holds another piece of the same ring (a ring cut by a hole, whose pieces all have
// their barycenters inside it), and the section is not the whole of what the level sees of its
// tube. Branches nearby at a junction do not count: the cylinder through the section and its
// neighbours finds the axis beside them (at 4 r, which excluded them too, the one-sided rows
// were 0.01-0.03 r worse and T 0.02 r).
constexpr double kNearbySection = 1.0;
// A fit takes every k-th crossing of a section, about this many at most (and as many from its
// neighbours together): the sections of a dense cloud are large, a thousand crossings on
// average on the 1M-point benchmark tree. At 128 the U at 200k points lost 0.02 r.
constexpr std::uint32_t kMaxFitPoints = 256;
// The sections along the chain that give the axis direction (their barycenters' line) and
// those that lend their points to the cylinder fit: at least this many steps each way, and
// then on as long as their barycenters lie within this many radii (the section's spread) of
// the section's own. A number of steps alone spans less of the tube the denser the cloud: at
// 200k points three steps were a twentieth of a radius, and the barycenters' jitter turned the
// axis by tens of degrees.
constexpr int kTangentSteps = 3;
constexpr double kTangentSpan = 1.0;
constexpr int kStretchSteps = 1;
constexpr double kStretchSpan = 0.5;
constexpr int kMaxSteps = 32;
// The section's own ring across a fitted cylinder's axis gives the axis point where its radius
// is within this share of the cylinder's (ring_across_cylinder). On the suite (against the
// cylinders' points): the half torus and helix rows 0.004-0.005 r closer, mean of means
// 0.069 -> 0.068 r; 0.05 gave the same.
constexpr double kRingAgreement = 0.15;
// How far along the chain a section without an arc of its own looks each way for arcs to take
// its axis point from (fill_between_arcs).
constexpr int kFillSteps = 3;

struct Fit {
  bool valid = false;
  bool candidate = false;  // a fit along the chain (cylinder or circle across), not yet trusted
  Vec3 centre;
  Vec3 axis;  // zero for split_sections' own circle (fitted in the section's plane)
  double radius = 0.0;
};

/// Whether split_sections trusted the section's own circle (its centre moved off the
/// barycenter).
bool has_trusted_circle(const Section& section) { return section.centre != section.centroid; }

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

/// Section s and the sections after it each way along its chain, for as long as
/// `go_on(k, t)` holds for the k-th step, onto section t.
template <class GoOn>
std::vector<std::size_t> walk_chain(std::size_t s, const Chains& chains, const GoOn& go_on) {
  std::vector<std::size_t> around{s};
  for (const std::vector<std::int64_t>* step : {&chains.up, &chains.down}) {
    std::int64_t next = (*step)[s];
    for (int k = 0; next >= 0 && go_on(k, static_cast<std::size_t>(next));
         ++k, next = (*step)[static_cast<std::size_t>(next)])
      around.push_back(static_cast<std::size_t>(next));
  }
  return around;
}

/// Section s and up to `reach` sections each way along its chain.
std::vector<std::size_t> chain_around(std::size_t s, const Chains& chains, int reach) {
  return walk_chain(s, chains, [reach](int k, std::size_t) { return k < reach; });
}

/// Section s and the sections each way along its chain: at least `steps`, then on while
/// their barycenters lie within `span` of s's (and kMaxSteps at most).
std::vector<std::size_t> chain_within(std::size_t s, const Chains& chains, const Sections& sections,
                                      int steps, double span) {
  const Vec3 from = sections.sections[s].centroid;
  return walk_chain(s, chains, [&](int k, std::size_t t) {
    return k < kMaxSteps && (k < steps || distance(sections.sections[t].centroid, from) <= span);
  });
}

/// The tube's axis direction at section s: the principal direction of the barycenters of the
/// sections around it along its chain (chain_within, kTangentSteps and kTangentSpan). The
/// barycenters of arcs seen from one side lie off the axis, but all by about the same offset, so
/// their line runs along it. Nothing where the chain holds fewer than three sections.
std::optional<Vec3> chain_tangent(std::size_t s, const Sections& sections, const Chains& chains) {
  const std::vector<std::size_t> around =
      chain_within(s, chains, sections, kTangentSteps, kTangentSpan * sections.sections[s].radius);
  if (around.size() < 3) return std::nullopt;
  std::vector<Vec3> centroids;
  centroids.reserve(around.size());
  for (const std::size_t t : around) centroids.push_back(sections.sections[t].centroid);
  return principal_direction(centroids);
}

/// Every k-th crossing of a section, about `limit` at most.
void append_fit_points(const PointCloud& cloud, const LevelSets& levels,
                       std::span<const std::uint32_t> crossings, std::size_t limit,
                       std::vector<Vec3>& points) {
  const std::size_t stride =
      std::max<std::size_t>(1, crossings.size() / std::max<std::size_t>(1, limit));
  for (std::size_t k = 0; k < crossings.size(); k += stride)
    points.push_back(crossing_position(cloud, levels.crossings[crossings[k]]));
}

/// The axis point of a section whose stretch fits `cylinder`: the centre of the section's own
/// ring across the cylinder's axis, where that ring is a clean arc of about the cylinder's
/// radius (within kRingAgreement of it); the cylinder's own point otherwise. The stretch is
/// straight and its tube may bend: through a stretch of a bent tube a straight cylinder sits a
/// few hundredths of r off the axis, towards the outside of the bend, while the section's own
/// points lie on one ring of it.
Vec3 ring_across_cylinder(const std::vector<Vec3>& own, const Section& section, double spread,
                          const SectionCylinder& cylinder) {
  const SectionCircle ring = fit_circle_across(own, section.centroid, spread, cylinder.axis);
  if (ring.fitted && std::abs(ring.radius - cylinder.radius) <= kRingAgreement * cylinder.radius)
    return ring.centre;
  return cylinder.centre;
}

std::vector<Fit> section_fits(const PointCloud& cloud, const LevelSets& levels,
                              const Sections& sections, const Chains& chains) {
  const std::size_t count = sections.sections.size();
  const GroupedIndices members(sections.crossing_section.size(), count, [&](std::size_t c) {
    return std::int64_t{sections.crossing_section[c]};
  });
  std::vector<Fit> fits(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t i = 0; i < signed_count; ++i) {
    const auto s = static_cast<std::size_t>(i);
    const Section& section = sections.sections[s];
    Fit& fit = fits[s];
    const std::optional<Vec3> axis = chain_tangent(s, sections, chains);
    if (!axis) {
      if (has_trusted_circle(section)) fit = {true, false, section.centre, {}, section.radius};
      continue;
    }
    std::vector<Vec3> own;
    append_fit_points(cloud, levels, members.of(s), kMaxFitPoints, own);
    const std::vector<std::size_t> around =
        chain_within(s, chains, sections, kStretchSteps, kStretchSpan * section.radius);
    std::vector<Vec3> stretch = own;
    for (const std::size_t t : around) {
      if (t != s)
        append_fit_points(cloud, levels, members.of(t), kMaxFitPoints / around.size(), stretch);
    }
    const double spread = median_distance(own, section.centroid);
    const SectionCylinder cylinder = fit_section_cylinder(stretch, section.centroid, spread, *axis);
    if (cylinder.fitted) {
      fit = {true, true, ring_across_cylinder(own, section, spread, cylinder), cylinder.axis,
             cylinder.radius};
      continue;
    }
    // No straight cylinder through the stretch (a tight bend, the last sections before a tip
    // or a junction): the section's own circle across the chain's axis, if it is a clean arc.
    // On the suite's one-sided rows this took the cylinder 0.07 -> 0.02 r, trunk+twig 0.21 ->
    // 0.15 r and the five-limb star 0.14 -> 0.11 r.
    const SectionCircle ring = fit_circle_across(own, section.centroid, spread, *axis);
    if (ring.fitted) fit = {true, true, ring.centre, *axis, ring.radius};
  }
  return fits;
}

/// Whether another section of the same level lies within kNearbySection radii of the fit's
/// centre.
bool has_section_nearby(const Sections& sections, std::size_t s, const Fit& fit) {
  const Section& section = sections.sections[s];
  for (std::uint32_t t = sections.level_offsets[section.level];
       t < sections.level_offsets[section.level + 1]; ++t) {
    if (t != s && distance(sections.sections[t].centroid, fit.centre) < kNearbySection * fit.radius)
      return true;
  }
  return false;
}

/// How far b's centre lies from a's axis (from a's centre where a has no axis).
double off_axis(const Fit& a, const Fit& b) {
  const Vec3 d = b.centre - a.centre;
  if (dot(a.axis, a.axis) == 0.0) return norm(d);
  return norm(d - dot(d, a.axis) * a.axis);
}

bool agree(const Fit& a, const Fit& b) {
  if (!a.valid || !b.valid) return false;
  const double tolerance = kAgreement * a.radius;
  return std::abs(a.radius - b.radius) <= tolerance && off_axis(a, b) <= tolerance;
}

/// Whether the fits of at least kReach nodes along the chain, up to kReach each way, all
/// agree with node s's.
bool chain_agrees(std::size_t s, const std::vector<Fit>& fits, const Chains& chains) {
  const std::vector<std::size_t> around = chain_around(s, chains, kReach);
  if (around.size() < kReach + 1) return false;
  return std::all_of(around.begin() + 1, around.end(),
                     [&](std::size_t t) { return agree(fits[s], fits[t]); });
}

/// The nearest section with an arc up to kFillSteps steps along `step`, -1 if none.
std::int64_t nearest_arc(std::size_t s, const std::vector<std::int64_t>& step,
                         const std::vector<ArcCentre>& arcs) {
  std::int64_t next = step[s];
  for (int k = 0; k < kFillSteps && next >= 0; ++k, next = step[static_cast<std::size_t>(next)]) {
    if (arcs[static_cast<std::size_t>(next)].valid) return next;
  }
  return -1;
}

/// Sections without an arc of their own between two arcs that agree take their axis point on
/// the segment between those arcs' centres, where their barycenter projects onto it. These are
/// mostly the pieces of a ring that a level split in two just past a short spur: the piece
/// fits no cylinder, and once the spur is pruned its node, left at its barycenter, would stand
/// 0.5-0.9 r off the axis between two nodes on it. Upwards the walk follows the parent
/// whatever its other children, so that a piece just below a split is filled too.
void fill_between_arcs(const Chains& chains, const Sections& sections, const Skeleton& skeleton,
                       std::vector<ArcCentre>& arcs) {
  std::vector<std::int64_t> parents(skeleton.size());
  for (std::size_t s = 0; s < skeleton.size(); ++s) parents[s] = skeleton.nodes[s].parent;
  const std::vector<ArcCentre> fitted = arcs;
  for (std::size_t s = 0; s < arcs.size(); ++s) {
    if (fitted[s].valid) continue;
    const std::int64_t up = nearest_arc(s, parents, fitted);
    const std::int64_t down = nearest_arc(s, chains.down, fitted);
    if (up < 0 || down < 0) continue;
    const ArcCentre& a = fitted[static_cast<std::size_t>(up)];
    const ArcCentre& b = fitted[static_cast<std::size_t>(down)];
    if (std::abs(a.radius - b.radius) > kAgreement * std::max(a.radius, b.radius)) continue;
    const Vec3 ab = b.centre - a.centre;
    const double length_squared = dot(ab, ab);
    const Vec3 centroid = sections.sections[s].centroid;
    const double t = length_squared > 0.0
                         ? std::clamp(dot(centroid - a.centre, ab) / length_squared, 0.0, 1.0)
                         : 0.0;
    const Vec3 centre = a.centre + t * ab;
    const double radius = a.radius + t * (b.radius - a.radius);
    if (distance(centre, centroid) > radius) continue;  // not a piece of this tube
    arcs[s] = {true, skeleton.nodes[s].position, centre, radius};
  }
}

}  // namespace

std::vector<ArcCentre> fit_arcs_along_chains(const PointCloud& cloud, const LevelSets& levels,
                                             const Sections& sections, const Skeleton& skeleton) {
  const std::size_t count = sections.sections.size();
  std::vector<ArcCentre> arcs(count);
  if (skeleton.size() != count || count == 0) return arcs;  // not link_sections' output
  const Chains chains = chains_of(skeleton);
  const std::vector<Fit> fits = section_fits(cloud, levels, sections, chains);
  for (std::size_t s = 0; s < count; ++s) {
    const Fit& fit = fits[s];
    if (!fit.candidate || has_section_nearby(sections, s, fit) || !chain_agrees(s, fits, chains))
      continue;
    arcs[s] = {true, skeleton.nodes[s].position, fit.centre, fit.radius};
  }
  fill_between_arcs(chains, sections, skeleton, arcs);
  return arcs;
}

std::vector<bool> move_nodes_to_arc_centres(const std::vector<ArcCentre>& arcs,
                                            const std::vector<std::int32_t>& remap,
                                            Skeleton& skeleton) {
  std::vector<bool> moved(skeleton.size(), false);
  const std::size_t count = std::min(arcs.size(), remap.size());
  for (std::size_t s = 0; s < count; ++s) {
    if (!arcs[s].valid || remap[s] < 0) continue;
    const auto target = static_cast<std::size_t>(remap[s]);
    SkeletonNode& node = skeleton.nodes[target];
    if (node.position != arcs[s].from) continue;
    node.position = arcs[s].centre;
    node.radius = arcs[s].radius;
    moved[target] = true;
  }
  return moved;
}

}  // namespace geoskel::detail
