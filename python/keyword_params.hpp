#pragma once

// geoskel::Params as Python keywords: extract(points, neighbor_count=..., sections="band", ...).
// One table names every keyword, its field and its documentation, so that the keywords
// accepted, the "params" dict returned and the docstring cannot drift apart.

#include <pybind11/pybind11.h>

#include <string>

#include "geoskel/params.hpp"

namespace geoskel::python {

/// Params from Python keywords, applied over the defaults. `paper=True` applies the method as
/// published first, so that explicit keywords still override it. Raises TypeError naming an
/// unknown keyword or a value of the wrong type; geoskel::Error(kBadParams) from validate().
Params params_from_keywords(const pybind11::kwargs& keywords);

/// Every keyword with its value in `params` (source and sections as their strings), in the
/// table's order: the parameters as used, or with Params{} the defaults.
pybind11::dict params_to_dict(const Params& params);

/// One line per keyword, "name (type, default D): what it does", for the docstring.
std::string describe_keywords();

}  // namespace geoskel::python
