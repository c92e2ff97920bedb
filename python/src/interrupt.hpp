#pragma once
// Ctrl-C (KeyboardInterrupt), SystemExit and MemoryError inside a Python model stop the solve
// and everything around it, instead of ending as an `aborted` result: the model's call throws
// SolveInterrupted, which is not a std::exception, so no solver records it as the model's
// failure, and the module's translator raises the Python exception again. A process-wide flag,
// raised by Python when a thread pool's waiting thread sees such an exception (solve_many,
// sweep), makes the other threads' Python models and every solve's progress callback throw it
// too, until Python clears it once those threads are done.
#include <nanobind/nanobind.h>

#include <exception>
#include <string>

namespace tss::python {

struct SolveInterrupted {
  std::exception_ptr cause;  // the Python exception; null for another thread's interrupt
};

void request_interrupt();
void clear_interrupt();
bool interrupt_requested();

inline void throw_if_interrupted() {
  if (interrupt_requested()) throw SolveInterrupted{};
}

// The Python exception being handled (GIL held) as a C++ one: a stop (KeyboardInterrupt,
// SystemExit, MemoryError) as SolveInterrupted, anything else a std::runtime_error with `what`
// and the exception's type and text (the run's `aborted` message).
[[noreturn]] void rethrow_python_error(const nanobind::python_error& e, const std::string& what);

}  // namespace tss::python
