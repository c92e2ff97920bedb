// The solvers and analysis compiled once for the linear-aero model (declared extern in
// tss/models/linear_aero/compiled.hpp).
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/models/linear_aero/compiled.hpp"

TSS_SOLVERS_FOR_MODEL(, tss::model::LinearAeroModel)
TSS_ANALYSIS_FOR_MODEL(, tss::model::LinearAeroModel)
