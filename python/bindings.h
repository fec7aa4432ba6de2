// The dyadsim Python module's parts (docs/python.md). Each bind_* adds its classes and
// functions to the module; the helpers convert the library's tables and JSON.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "scenarios/table.h"

namespace dyadsim::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);
void bind_partner(py::module_& m);
void bind_runs(py::module_& m);

// {column name: numpy array}, in the table's column order: float64 for reals, int64 for
// integers, str for text; a missing value keeps its sentinel (-1, nan, the empty string).
py::dict table_arrays(const scenarios::Table& table);
// [{column name: value}, ...], one dict per row; a missing value (NA in the file) is None.
py::list table_rows(const scenarios::Table& table);
// The JSON as json.loads reads the file the command line writes from it.
py::object json_value(const nlohmann::ordered_json& j);

}  // namespace dyadsim::python
