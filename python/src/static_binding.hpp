#pragma once
/// \file
/// ancat._ancat.check, .shape, .elasticity and .damping_tables: the static studies through the
/// library (no temporary files, no console output); tables come back as CSV text, which the Python
/// side reads into NumPy columns exactly as it reads the files.

#include <pybind11/pybind11.h>

namespace ancat::python {

/// Registers the static bindings on module `m`.
void add_static_bindings(pybind11::module_& m);

}  // namespace ancat::python
