// The solvers and analysis compiled once for the 12-state function model (declared extern in
// tss/models/function/compiled.hpp; one size per file, so that they compile in parallel).
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/models/function/compiled.hpp"

TSS_SOLVERS_FOR_MODEL(, tss::model::FunctionModel<12>)
TSS_ANALYSIS_FOR_MODEL(, tss::model::FunctionModel<12>)
