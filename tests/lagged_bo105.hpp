#pragma once
// The example's model (examples/custom_model: first-order actuators) over the linear-aero
// Bo-105, the test-only model type that several test files fly. Its solvers and analysis are
// compiled once, in lagged_bo105.cpp, as the shipped models' are in src/models: declared
// `extern` here, so that a test file flying it does not compile them again.
#include "actuator_lag_model.hpp"
#include "tss/models/linear_aero/compiled.hpp"

namespace tss_test {
using LaggedBo105 = custom::ActuatorLagModel<tss::model::LinearAeroModel>;
}  // namespace tss_test

#ifndef TSS_NO_EXTERN_TEMPLATES
TSS_SOLVERS_FOR_MODEL(extern, tss_test::LaggedBo105)
TSS_ANALYSIS_FOR_MODEL(extern, tss_test::LaggedBo105)
#endif
