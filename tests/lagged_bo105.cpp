// The solvers and analysis of the test-only lagged Bo-105, compiled once (lagged_bo105.hpp).
#define TSS_NO_EXTERN_TEMPLATES
#include "lagged_bo105.hpp"

TSS_SOLVERS_FOR_MODEL(, tss_test::LaggedBo105)
TSS_ANALYSIS_FOR_MODEL(, tss_test::LaggedBo105)
