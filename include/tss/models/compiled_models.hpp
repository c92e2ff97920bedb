#pragma once
// Every shipped model with its solvers and analysis compiled into tss_inverse::models: what the
// command, the Python module and the tests include to fly any of them without compiling the
// solvers again. A new model's folder adds its compiled.hpp here.
#include "tss/models/helisim/compiled.hpp"
#include "tss/models/linear_aero/compiled.hpp"
