// The extension module hatp._hatp: the C++ API (hatp/hatp.hpp) for Python. The package
// python/hatp/__init__.py re-exports it and adds what is plain Python (CheckError, pandas,
// SVG, Dask).
#include "convert.hpp"

PYBIND11_MODULE(_hatp, m) {
    m.doc() = "hatp's C++ engine; use the package `hatp`.";
    m.attr("__version__") = hatp::version();
    hatp::python::bind_policy(m);
    hatp::python::bind_domain(m);
    hatp::python::bind_stepper(m);
}
