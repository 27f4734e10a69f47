#include "configurations.hpp"

#include <chrono>

#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/presets.hpp"

namespace geoskel::bench {

std::vector<Configuration> configurations() {
  Params paper;
  apply_paper_method(paper);
  return {{"default", Params{}}, {"paper", paper}};
}

std::vector<Configuration> preset_configurations() {
  std::vector<Configuration> out;
  for (const std::string& name : preset_names()) {
    Params params;
    apply_preset(params, parse_preset(name));
    out.push_back({"preset " + name, params});
  }
  return out;
}

TimedSkeleton extract_timed(const PointCloud& cloud, const Params& params) {
  TimedSkeleton out;
  const auto start = std::chrono::steady_clock::now();
  try {
    out.skeleton = extract_skeleton(cloud, params).skeleton;
  } catch (const Error& e) {
    out.error = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace geoskel::bench
