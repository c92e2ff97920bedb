#pragma once
// Running the two-timescale solver on a helicopter and a trajectory, as the command does.
#include <memory>

#include "model_fixtures.hpp"
#include "tss/inverse/initial_condition.hpp"
#include "tss/inverse/metrics.hpp"
#include "tss/inverse/tss_solver.hpp"
#include "tss/models/compiled_models.hpp"  // the solvers compiled once (extern templates)
#include "tss/trajectory/maneuvers.hpp"

namespace tss::test {

struct Flight {
  std::shared_ptr<model::LinearAeroModel> model;
  trajectory::DesiredTrajectoryPtr desired;
  model::TrimResult trim;
  inverse::InverseResult result;
  inverse::RunMetrics metrics;
};

inline Flight fly(const std::string& heli, trajectory::DesiredTrajectoryPtr desired,
                  inverse::Constraint constraint, const inverse::TssOptions& options) {
  Flight f;
  f.desired = std::move(desired);
  const double V0 = f.desired->at(0.0).velocity.norm();
  f.model = std::make_shared<model::LinearAeroModel>(
      model::make_model(helicopter(heli), V0 > 1.0 ? core::knots_to_mps(60.0) : 0.0));
  f.trim = inverse::initial_trim(*f.model, *f.desired);
  inverse::TssSolver solver(*f.model, *f.desired, constraint, options);
  f.result = solver.solve(f.trim.state, f.trim.control);
  f.metrics =
      inverse::compute_metrics(f.result, *f.desired, f.model->limits(), options.fast_step_s());
  return f;
}

inline inverse::Constraint sideslip() { return {inverse::ExtraCondition::kSideslip, 0.0}; }
inline inverse::Constraint heading() { return {inverse::ExtraCondition::kHeading, 0.0}; }

// The paper's scheme as the paper flew it: open loop, with its cubic-helix predictor.
inline inverse::TssOptions paper_scheme() {
  inverse::TssOptions o;
  o.drift_correction = false;
  o.predictor = inverse::SlowPredictor::kCubicHelix;
  return o;
}

}  // namespace tss::test
