// CVODE glue: a thin RAII wrapper over SUNDIALS 6 (every object needs a SUNContext).
#include "tss/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace tss::sim {

struct CvodeIntegrator::Impl {
  int size = 0;
  Rhs rhs;
  CvodeOptions options;
  core::Control u = core::Control::Zero();
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  double t = 0.0;
  bool initialised = false;
  std::string error;  // CVODE's last error message, kept for ours instead of printed
  std::string model_error;  // the model's exception in the right-hand side, if any

  static void on_error(int, const char*, const char*, char* message, void* user) {
    static_cast<Impl*>(user)->error = message;
  }

  // A model's exception must not unwind through CVODE's C frames: its text is kept and CVODE
  // told the right-hand side failed unrecoverably (the flight ends there, with the text).
  static int f(sunrealtype t, N_Vector y_in, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->rhs(t, N_VGetArrayPointer(y_in), self->u, N_VGetArrayPointer(ydot));
    } catch (const std::exception& e) {
      self->model_error = std::string("the model failed: ") + e.what();
      return -1;
    }
    return 0;
  }

  ~Impl() {
    if (memory) CVodeFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

CvodeIntegrator::CvodeIntegrator(int size, Rhs rhs, CvodeOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->size = size;
  impl_->rhs = std::move(rhs);
  impl_->options = options;
  SUNContext_Create(nullptr, &impl_->context);
  impl_->y = N_VNew_Serial(size, impl_->context);
  impl_->jacobian = SUNDenseMatrix(size, size, impl_->context);
  impl_->solver = SUNLinSol_Dense(impl_->y, impl_->jacobian, impl_->context);
  impl_->memory = CVodeCreate(CV_BDF, impl_->context);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const double* x0) {
  std::memcpy(N_VGetArrayPointer(impl_->y), x0, sizeof(double) * impl_->size);
  impl_->t = t0;
  if (!impl_->initialised) {
    CVodeInit(impl_->memory, &Impl::f, t0, impl_->y);
    CVodeSStolerances(impl_->memory, impl_->options.relative_tolerance,
                      impl_->options.absolute_tolerance);
    CVodeSetLinearSolver(impl_->memory, impl_->solver, impl_->jacobian);
    CVodeSetUserData(impl_->memory, impl_.get());
    CVodeSetMaxNumSteps(impl_->memory, impl_->options.max_steps_per_call);
    CVodeSetErrHandlerFn(impl_->memory, &Impl::on_error, impl_.get());
    impl_->initialised = true;
  } else {
    CVodeReInit(impl_->memory, t0, impl_->y);
  }
}

bool CvodeIntegrator::advance(double t_end, const core::Control& u, double* x_out) {
  // A control change is a discontinuity of the right-hand side: restart the multistep method.
  if (u != impl_->u) {
    impl_->u = u;
    CVodeReInit(impl_->memory, impl_->t, impl_->y);
  }
  CVodeSetStopTime(impl_->memory, t_end);
  sunrealtype t_reached = impl_->t;
  const int flag = CVode(impl_->memory, t_end, impl_->y, &t_reached, CV_NORMAL);
  impl_->t = t_reached;
  std::memcpy(x_out, N_VGetArrayPointer(impl_->y), sizeof(double) * impl_->size);
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS: ours to free
    message_ = std::string("CVODE failed: ") + name;
    std::free(name);
    if (!impl_->error.empty()) message_ += " (" + impl_->error + ")";
    if (!impl_->model_error.empty()) message_ += ": " + impl_->model_error;
    return false;
  }
  return true;
}

}  // namespace tss::sim
