#pragma once
// The linear-aero model with its solvers and analysis already compiled into
// tss_inverse::models (src/models/linear_aero/instantiations.cpp): including this instead of
// the generic headers saves a translation unit that flies the model from compiling them again.
#include "tss/analysis/instantiate.hpp"
#include "tss/inverse/instantiate.hpp"
#include "tss/models/linear_aero/helicopter.hpp"
#include "tss/models/linear_aero/linear_aero_model.hpp"

#ifndef TSS_NO_EXTERN_TEMPLATES
TSS_SOLVERS_FOR_MODEL(extern, tss::model::LinearAeroModel)
TSS_ANALYSIS_FOR_MODEL(extern, tss::model::LinearAeroModel)
#endif
