#pragma once

// The real shapes of ../shared/data: the TreePointCloud trees (every scan variant) against
// their generator skeletons, the aRchi tree against its TreeQSM skeleton and the vmtk aorta
// against its vmtk centerline.

#include <string>
#include <vector>

#include "configurations.hpp"
#include "text_table.hpp"

namespace geoskel::bench {

/// One table per configuration (rows as in the synthetic tables, the dataset as the shape and
/// the variant as the condition), or a single table whose note says the folder is absent.
std::vector<TextTable> real_data_tables(const std::string& folder,
                                        const std::vector<Configuration>& configurations,
                                        bool quick);

}  // namespace geoskel::bench
