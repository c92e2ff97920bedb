#pragma once
// Trim, linearisation, the trim analysis and the constant-control simulation of the shipped
// models, compiled once into tss_inverse::core (with the solvers, src/inverse/
// instantiations*.cpp): a translation unit that trims or analyses one of them includes this
// and does not compile them again. Any other model is compiled where it is used.
#include "tss/analysis/linear_analysis.hpp"
#include "tss/model/helisim/helisim_model.hpp"
#include "tss/model/linear_aero_model.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/forward_simulation.hpp"

// The functions for one model type at namespace scope; `extern` or nothing.
#define TSS_ANALYSIS_FOR_MODEL(EXTERN, MODEL)                                                    \
  EXTERN template tss::model::BasicTrimResult<MODEL::kStateSize> tss::model::trim(               \
      const MODEL&, const tss::model::TrimRequest&,                                              \
      const tss::model::TrimGuess<MODEL::kStateSize>&, const tss::model::TrimOptions&);          \
  EXTERN template tss::model::BasicTrimResult<MODEL::kStateSize> tss::model::trim(               \
      const MODEL&, const tss::model::TrimRequest&, const tss::model::TrimOptions&);             \
  EXTERN template tss::model::BasicLinearization<MODEL::kStateSize> tss::model::linearize(       \
      const MODEL&, const tss::model::StateOf<MODEL>&, const tss::core::Control&, double);       \
  EXTERN template tss::analysis::TrimAnalysis tss::analysis::analyze_trim(                       \
      const MODEL&, const tss::model::TrimRequest&, tss::core::ExtraCondition);                  \
  EXTERN template tss::sim::Trajectory tss::sim::simulate(                                       \
      const MODEL&, const tss::model::StateOf<MODEL>&, const tss::sim::ConstantControl&, double, \
      double, const tss::sim::SimulationOptions&);

#ifndef TSS_NO_EXTERN_TEMPLATES
TSS_ANALYSIS_FOR_MODEL(extern, tss::model::LinearAeroModel)
TSS_ANALYSIS_FOR_MODEL(
    extern, tss::model::helisim::HelisimModel<tss::model::helisim::InflowKind::kQuasiStatic>)
TSS_ANALYSIS_FOR_MODEL(extern,
                       tss::model::helisim::HelisimModel<tss::model::helisim::InflowKind::kDynamic>)
#endif
