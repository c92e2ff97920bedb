// The solvers instantiated once for the Helisim-level nonlinear model, dynamic inflow (one
// internal state). A translation unit of its own so that the two build in parallel.
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/inverse/compiled_models.hpp"

namespace tss::inverse {
TSS_SOLVERS_FOR_MODEL(, DynamicInflowHelisim)
}  // namespace tss::inverse
TSS_ANALYSIS_FOR_MODEL(, tss::inverse::DynamicInflowHelisim)
