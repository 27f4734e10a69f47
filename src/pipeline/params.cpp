#include "geoskel/params.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "geoskel/error.hpp"

namespace geoskel {
namespace {

bool parse_double(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string format_double(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  out << value;
  return out.str();
}

const char kAxisNames[] = "xyz";

}  // namespace

SourceSpec parse_source(const std::string& text) {
  SourceSpec spec;
  if (text == "auto") return spec;
  for (int axis = 0; axis < 3; ++axis) {
    for (bool highest : {false, true}) {
      const std::string name = std::string(highest ? "highest-" : "lowest-") + kAxisNames[axis];
      if (text == name) {
        spec.kind = SourceSpec::Kind::kExtreme;
        spec.axis = axis;
        spec.highest = highest;
        return spec;
      }
    }
  }
  if (text.find(',') != std::string::npos) {
    double values[3];
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
      const std::size_t comma = rest.find(',');
      const std::string_view part = rest.substr(0, comma);
      if (!parse_double(part, values[i]) || (i < 2) == (comma == std::string_view::npos)) {
        throw Error(ErrorKind::kBadParams,
                    "--source '" + text + "': expected x,y,z with three finite numbers");
      }
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    spec.kind = SourceSpec::Kind::kCoordinate;
    spec.coordinate = {values[0], values[1], values[2]};
    return spec;
  }
  std::uint64_t index = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
      index > 0xFFFFFFFEull) {
    throw Error(ErrorKind::kBadParams,
                "--source '" + text +
                    "': expected auto, a point index, lowest-x|y|z, highest-x|y|z or x,y,z");
  }
  spec.kind = SourceSpec::Kind::kIndex;
  spec.index = static_cast<std::uint32_t>(index);
  return spec;
}

std::string to_string(const SourceSpec& source) {
  switch (source.kind) {
    case SourceSpec::Kind::kAuto:
      return "auto";
    case SourceSpec::Kind::kIndex:
      return std::to_string(source.index);
    case SourceSpec::Kind::kExtreme:
      return std::string(source.highest ? "highest-" : "lowest-") + kAxisNames[source.axis];
    case SourceSpec::Kind::kCoordinate:
      return format_double(source.coordinate.x) + "," + format_double(source.coordinate.y) + "," +
             format_double(source.coordinate.z);
  }
  return "auto";
}

SectionRule parse_section_rule(const std::string& text) {
  if (text == "band") return SectionRule::kBand;
  if (text == "paper") return SectionRule::kPaper;
  if (text == "radius") return SectionRule::kRadius;
  if (text == "shared-vertex") return SectionRule::kSharedVertex;
  throw Error(ErrorKind::kBadParams,
              "--sections '" + text + "': expected band, paper, radius or shared-vertex");
}

std::string to_string(SectionRule rule) {
  switch (rule) {
    case SectionRule::kBand:
      return "band";
    case SectionRule::kPaper:
      return "paper";
    case SectionRule::kRadius:
      return "radius";
    case SectionRule::kSharedVertex:
      return "shared-vertex";
  }
  return "radius";
}

void apply_paper_method(Params& params) {
  params.section_rule = SectionRule::kPaper;
  params.min_neighbor_count = 5;
  params.twig_neighbor_count = 0;
  params.spur_length = 0.0;
  params.cap_radius_ratio = 0.0;
  params.place_branch_nodes = false;
  params.drop_hole_tips = false;
  params.extend_tips = false;
  params.outliers.local_ratio = 0.0;
  params.min_component_points = 1;
  params.max_edge_ratio = 0.0;
  params.bridge_contours = false;
  params.fit_circles = false;
}

void validate(const Params& p) {
  auto fail = [](const std::string& what) { throw Error(ErrorKind::kBadParams, what); };
  if (p.neighbor_count < 0 || p.neighbor_count > 256)
    fail("--neighbors must be 0 (automatic) or between 1 and 256");
  if (p.max_neighbor_count < 1 || p.max_neighbor_count > 256)
    fail("--max-neighbors must be between 1 and 256");
  if (p.min_neighbor_count < 1 || p.min_neighbor_count > p.max_neighbor_count)
    fail("--min-neighbors must be between 1 and --max-neighbors");
  if (p.twig_neighbor_count < 0 || p.twig_neighbor_count > p.max_neighbor_count)
    fail("--twig-neighbors must be 0 (off) or between 1 and --max-neighbors");
  if (p.level_count < 0 || p.level_count > 1000000)
    fail("--levels must be 0 (automatic) or between 1 and 1000000");
  if (!(p.alpha >= 0.0 && p.alpha < p.beta && p.beta <= 1.0))
    fail("--alpha and --beta must satisfy 0 <= alpha < beta <= 1");
  if (!(p.cut_factor > 0.0 && std::isfinite(p.cut_factor)))
    fail("--cut-factor must be a positive number");
  if (!(p.spur_length >= 0.0 && std::isfinite(p.spur_length)))
    fail("--spur-length must be zero or positive");
  if (!(p.cap_radius_ratio >= 0.0 && p.cap_radius_ratio < 1.0))
    fail("--cap-radius-ratio must be in [0, 1)");
  if (!(p.outliers.local_ratio >= 0.0 && std::isfinite(p.outliers.local_ratio)) ||
      (p.outliers.local_ratio > 0.0 && p.outliers.local_ratio < 1.0))
    fail("--outlier-ratio must be 0 (keep all points) or at least 1");
  if (!(p.outliers.global_ratio >= 1.0 && std::isfinite(p.outliers.global_ratio)))
    fail("--outlier-global-ratio must be at least 1");
  if (p.outliers.neighbor_count < 1 || p.outliers.neighbor_count > 256)
    fail("outlier neighbour count must be between 1 and 256");
  if (!(p.max_edge_ratio >= 0.0 && std::isfinite(p.max_edge_ratio)) ||
      (p.max_edge_ratio > 0.0 && p.max_edge_ratio < 1.0))
    fail("--max-edge-ratio must be 0 (keep every edge) or at least 1");
  if (!(p.smooth_spacing >= 0.0 && std::isfinite(p.smooth_spacing)))
    fail("--smooth must be 0 (off) or a positive spacing");
  if (p.fit_point_limit < 0) fail("--fit-points must be zero (every point) or positive");
  if (p.min_component_points < 0) fail("--min-component-points must be zero or positive");
  if (p.threads < 0 || p.threads > 1024) fail("--threads must be 0 (all cores) or positive");
  if (p.source.kind == SourceSpec::Kind::kExtreme && (p.source.axis < 0 || p.source.axis > 2))
    fail("--source axis must be x, y or z");
}

}  // namespace geoskel
