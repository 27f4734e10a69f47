#pragma once

// The whole public API, in pipeline order (kept unsorted on purpose).
// clang-format off
#include "geoskel/error.hpp"
#include "geoskel/vec3.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/params.hpp"
#include "geoskel/skeleton.hpp"
#include "geoskel/result.hpp"
#include "geoskel/read.hpp"
#include "geoskel/outliers.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/source.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/sections.hpp"
#include "geoskel/link_sections.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "geoskel/smooth_skeleton.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/write.hpp"
#include "geoskel/evaluate.hpp"
#include "geoskel/branches.hpp"
#include "geoskel/version.hpp"
// clang-format on
