#include "configurations.hpp"

#include <chrono>

#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"

namespace geoskel::bench {

std::vector<Configuration> configurations() {
  Params paper;
  apply_paper_method(paper);
  return {{"default", Params{}}, {"paper", paper}};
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
