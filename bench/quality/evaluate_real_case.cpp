#include "evaluate_real_case.hpp"

namespace geoskel::bench {

CaseScore evaluate_real_case(const RealCase& c, const Configuration& config) {
  Params params = config.params;
  params.source = c.source;
  const TimedSkeleton run = extract_timed(c.cloud, params);
  CaseScore out;
  out.shape = c.dataset;
  out.condition = c.variant;
  out.points = c.cloud.size();
  out.seconds = run.seconds;
  out.error = run.error;
  ScoreOptions options;
  options.reference_radius = c.scale;
  out.score = score_skeleton(run.skeleton, c.reference, options);
  return out;
}

}  // namespace geoskel::bench
