#pragma once
// Every shipped model with its solvers and analysis compiled into tss_inverse::models: what the
// command, the Python module and the tests include to fly any of them without compiling the
// solvers again. The list is the plug-ins' (model_plugins.hpp); nothing is added here.
#include "tss/models/model_plugins.hpp"
