#pragma once
// A Python object as a function model (tss/models/function): tss_inverse.solve(..., model=obj)
// and trim/analyze/sweep. The package's _python_model.py checks the protocol's attributes once
// and hands this the checked adapter; here its derivative is called through the GIL (the
// solves run with the GIL released), its result checked for shape, and a Python exception
// turned into the std::runtime_error that makes the run `aborted` with the exception's text.
#include <nanobind/nanobind.h>

#include "tss/io/model_registry.hpp"

namespace tss::python {

// The model the adapter describes (name, state_size, control limits, derivative, optional
// trim guess). Call with the GIL held; throws std::invalid_argument for a state size that is
// not compiled (tss/models/function/compiled.hpp).
io::ModelSource python_model_source(const nanobind::object& adapter);

}  // namespace tss::python
