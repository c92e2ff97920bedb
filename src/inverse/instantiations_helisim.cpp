// The solvers instantiated once for the Helisim-level nonlinear model, quasi-static inflow.
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/inverse/compiled_models.hpp"

namespace tss::inverse {
TSS_SOLVERS_FOR_MODEL(, QuasiStaticHelisim)
}  // namespace tss::inverse
TSS_ANALYSIS_FOR_MODEL(, tss::inverse::QuasiStaticHelisim)
