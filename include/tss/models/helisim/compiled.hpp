#pragma once
// The Helisim-level nonlinear model (quasi-static and dynamic inflow) with its solvers and
// analysis already compiled into tss_inverse::models (src/models/helisim/instantiations_*.cpp):
// including this instead of the generic headers saves a translation unit that flies the model
// from compiling them again.
#include "tss/analysis/instantiate.hpp"
#include "tss/inverse/instantiate.hpp"
#include "tss/models/helisim/helisim_model.hpp"

namespace tss::model::helisim {
using QuasiStaticHelisim = HelisimModel<InflowKind::kQuasiStatic>;
using DynamicInflowHelisim = HelisimModel<InflowKind::kDynamic>;
}  // namespace tss::model::helisim

#ifndef TSS_NO_EXTERN_TEMPLATES
TSS_SOLVERS_FOR_MODEL(extern, tss::model::helisim::QuasiStaticHelisim)
TSS_ANALYSIS_FOR_MODEL(extern, tss::model::helisim::QuasiStaticHelisim)
TSS_SOLVERS_FOR_MODEL(extern, tss::model::helisim::DynamicInflowHelisim)
TSS_ANALYSIS_FOR_MODEL(extern, tss::model::helisim::DynamicInflowHelisim)
#endif
