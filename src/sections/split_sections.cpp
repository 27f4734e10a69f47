// Splits every level set into sections and computes each one's centroid and radius.

#include <cstdint>
#include <utility>

#include "detail/median.hpp"
#include "geoskel/sections.hpp"
#include "sections/fit_section_circle.hpp"
#include "sections/level_partition.hpp"

namespace geoskel {
namespace {

struct LevelSections {
  std::vector<Section> sections;
  std::vector<std::uint32_t> label;  // per crossing of the level
};

std::vector<Section> summarize(std::uint32_t level, std::span<const Vec3> positions,
                               const std::vector<std::uint32_t>& label, std::uint32_t count,
                               bool fit_circles) {
  std::vector<Section> sections(count);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Section& s = sections[label[i]];
    s.centroid += positions[i];
    ++s.crossing_count;
  }
  std::vector<std::vector<double>> spread(count);
  for (std::uint32_t s = 0; s < count; ++s) {
    sections[s].level = level;
    sections[s].centroid = sections[s].centroid / static_cast<double>(sections[s].crossing_count);
    sections[s].centre = sections[s].centroid;
    spread[s].reserve(sections[s].crossing_count);
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    spread[label[i]].push_back(distance(positions[i], sections[label[i]].centroid));
  }
  // The median rather than the mean: a few crossings on a stray edge must not inflate it.
  for (std::uint32_t s = 0; s < count; ++s) sections[s].radius = detail::median_in_place(spread[s]);
  if (!fit_circles) return sections;
  std::vector<std::vector<Vec3>> members(count);
  for (std::size_t i = 0; i < positions.size(); ++i) members[label[i]].push_back(positions[i]);
  for (std::uint32_t s = 0; s < count; ++s) {
    const detail::SectionCircle circle =
        detail::fit_section_circle(members[s], sections[s].centroid, sections[s].radius);
    sections[s].centre = circle.centre;
    sections[s].radius = circle.radius;
  }
  return sections;
}

LevelSections split_level(const PointCloud& cloud, const LevelSets& levels, std::uint32_t level,
                          SectionRule rule, double cut_factor,
                          std::vector<std::uint32_t> band_label, std::uint32_t band_count,
                          bool fit_circles) {
  const std::span<const Crossing> crossings(levels.crossings.data() + levels.offsets[level],
                                            levels.offsets[level + 1] - levels.offsets[level]);
  std::vector<Vec3> positions(crossings.size());
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    positions[i] = crossing_position(cloud, crossings[i]);
  }
  LevelSections out;
  std::uint32_t count = 0;
  switch (rule) {
    case SectionRule::kBand:
      out.label = std::move(band_label);
      count = band_count;
      break;
    case SectionRule::kPaper:
      out.label = detail::partition_by_paper_rule(positions, cut_factor, count);
      break;
    case SectionRule::kRadius:
      out.label = detail::partition_by_edge_radius(positions, crossings, cut_factor, count);
      break;
    case SectionRule::kSharedVertex:
      out.label = detail::partition_by_shared_vertex(crossings, count);
      break;
  }
  out.sections = summarize(level, positions, out.label, count, fit_circles);
  return out;
}

}  // namespace

Vec3 crossing_position(const PointCloud& cloud, const Crossing& crossing) {
  return lerp(cloud.points[crossing.lower], cloud.points[crossing.upper],
              static_cast<double>(crossing.t));
}

Sections split_sections(const PointCloud& cloud, const NeighborhoodGraph& graph,
                        const GraphComponents& components, const GeodesicField& field,
                        const LevelSets& levels, SectionRule rule, double cut_factor,
                        bool fit_circles) {
  const auto level_count = static_cast<std::int64_t>(levels.level_count());
  std::vector<LevelSections> per_level(levels.level_count());
  // The band rule labels all levels at once (it shares one pass over the vertices).
  std::vector<std::vector<std::uint32_t>> band_labels(levels.level_count());
  std::vector<std::uint32_t> band_counts(levels.level_count(), 0);
  if (rule == SectionRule::kBand) {
    band_labels =
        detail::partition_by_graph_band(cloud, graph, components, field, levels, cut_factor,
                                        /*split_straddling=*/true, band_counts);
  }
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t l = 0; l < level_count; ++l) {
    per_level[static_cast<std::size_t>(l)] =
        split_level(cloud, levels, static_cast<std::uint32_t>(l), rule, cut_factor,
                    std::move(band_labels[static_cast<std::size_t>(l)]),
                    band_counts[static_cast<std::size_t>(l)], fit_circles);
  }
  // Concatenate in level order: the same result whatever the thread schedule was.
  Sections out;
  out.level_offsets.assign(levels.level_count() + 1, 0);
  out.crossing_section.resize(levels.crossings.size());
  for (std::size_t l = 0; l < per_level.size(); ++l) {
    const auto first = static_cast<std::uint32_t>(out.sections.size());
    for (std::size_t i = 0; i < per_level[l].label.size(); ++i) {
      out.crossing_section[levels.offsets[l] + i] = first + per_level[l].label[i];
    }
    out.sections.insert(out.sections.end(), per_level[l].sections.begin(),
                        per_level[l].sections.end());
    out.level_offsets[l + 1] = static_cast<std::uint32_t>(out.sections.size());
  }
  return out;
}

}  // namespace geoskel
