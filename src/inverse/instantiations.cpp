// The solvers instantiated once for the shipped linear-aero model, so that the command, the
// tests and the benchmarks do not each compile them again (declared in compiled_models.hpp).
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/inverse/compiled_models.hpp"

namespace tss::inverse {
TSS_SOLVERS_FOR_MODEL(, model::LinearAeroModel)
}  // namespace tss::inverse
TSS_ANALYSIS_FOR_MODEL(, tss::model::LinearAeroModel)
