#pragma once
// Ctrl-C (KeyboardInterrupt), SystemExit and MemoryError inside a Python model stop the solve
// and everything around it, instead of ending as an `aborted` result: the model's call throws
// SolveInterrupted, which is not a std::exception, so no solver records it as the model's
// failure, and the module's translator raises the Python exception again. A process-wide flag,
// raised by Python when a thread pool's waiting thread sees such an exception (solve_many,
// sweep), makes the other threads' Python models and every solve's progress callback throw it
// too, until Python clears it once those threads are done.
#include <exception>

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

}  // namespace tss::python
