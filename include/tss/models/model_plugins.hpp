#pragma once
// The shipped models: the one list of their plug-ins (tss/io/model_plugin.hpp), which the model
// registry (tss/io/model_registry.hpp), the command, the Python package and the tests read.
// Each plug-in header brings its model's compiled.hpp, so including this file flies any
// shipped model without compiling its solvers again. A new model is its folder
// (include/tss/models/NAME with plugin.hpp, src/models/NAME) and its plug-in on this list.
#include <tuple>

#include "tss/models/function/plugin.hpp"
#include "tss/models/helisim/plugin.hpp"
#include "tss/models/linear_aero/plugin.hpp"

namespace tss::io {

using ModelPlugins = std::tuple<LinearAeroPlugin, HelisimPlugin, FunctionModelPlugin>;

}  // namespace tss::io
