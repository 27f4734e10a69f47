#pragma once

// The library's uniform box grid (src/evaluate/box_grid.hpp), which the tube sampler reuses for
// its inside-the-solid queries; the code lives in the library.
#include "evaluate/box_grid.hpp"

namespace geoskel::test {

using evaluate::Box;
using evaluate::BoxGrid;

}  // namespace geoskel::test
