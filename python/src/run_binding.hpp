#pragma once
/// \file
/// ancat._ancat.run, .campaign and .identify: the library called directly (no temporary files, no console
/// output); results as dicts and NumPy arrays; progress through a Python callable. Ctrl-C (or a
/// Python exception raised by the callable) stops a run at its next progress report.

#include <pybind11/pybind11.h>

namespace ancat::python {

/// Registers run(), campaign() and identify() on module `m`.
void add_run_bindings(pybind11::module_& m);

}  // namespace ancat::python
