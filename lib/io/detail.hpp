// Internal interface of the I/O library (lib/io/*.cpp, the fuzz targets and the tests that
// reach inside it). Not installed: nlohmann::json appears here and nowhere public. The input
// wing's declarations are in input/input.hpp (included here).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"
#include "input/input.hpp"  // the input wing's (configs, decks, rules, text)

namespace fr9dof::io::detail {

// ------------------------------------------------------------------------------------------
// The output and plot wings' internals: their own private headers.

}  // namespace fr9dof::io::detail

#include "output/output_detail.hpp"
#include "plot/plot_detail.hpp"

namespace fr9dof::io::detail {

}  // namespace fr9dof::io::detail
