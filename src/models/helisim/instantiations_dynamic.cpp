// The solvers and analysis compiled once for the Helisim-level nonlinear model with dynamic
// inflow (declared extern in tss/models/helisim/compiled.hpp; one file per inflow kind so
// that the two compile in parallel).
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/models/helisim/compiled.hpp"

TSS_SOLVERS_FOR_MODEL(, tss::model::helisim::DynamicInflowHelisim)
TSS_ANALYSIS_FOR_MODEL(, tss::model::helisim::DynamicInflowHelisim)
