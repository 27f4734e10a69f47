// The panel lines of an extraction run: the parameters as used and each component's choices.
#include <string>
#include <utility>
#include <vector>

#include "geoskel/view.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel {

std::vector<std::pair<std::string, std::string>> describe_run(const Result& result) {
  std::vector<std::pair<std::string, std::string>> lines;
  lines.emplace_back("parameters", detail::describe_params(result.params));
  for (std::size_t c = 0; c < result.components.size(); ++c) {
    const ComponentReport& report = result.components[c];
    std::string text = std::to_string(report.point_count) + " points, source " +
                       std::to_string(report.source) + ", d_max ";
    detail::append_number(text, report.max_distance);
    text += ", k " + std::to_string(report.level_count) + ", " + std::to_string(report.node_count) +
            " nodes";
    lines.emplace_back("component " + std::to_string(c), std::move(text));
  }
  if (result.outlier_count > 0)
    lines.emplace_back("outliers left out", std::to_string(result.outlier_count));
  if (result.dropped_component_count > 0)
    lines.emplace_back("tiny components left out",
                       std::to_string(result.dropped_component_count) + " (" +
                           std::to_string(result.dropped_component_points) + " points)");
  return lines;
}

}  // namespace geoskel
