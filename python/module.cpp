// The dyadsim module: scenarios, trials and reproduce from Python (docs/python.md).
#include <pybind11/numpy.h>

#include <cmath>

#include "experiment/experiment.h"
#include "python/bindings.h"
#include "scenarios/scenario.h"

namespace dyadsim::python {

py::dict table_arrays(const scenarios::Table& table) {
  using scenarios::Column;
  const py::module_ np = py::module_::import("numpy");
  const auto n = static_cast<py::ssize_t>(table.rows);
  py::dict out;
  for (const Column& c : table.columns) {
    const py::str name(c.name);
    if (c.type == Column::Type::kReal) {
      py::array_t<double> a(n);
      auto v = a.mutable_unchecked<1>();
      for (py::ssize_t r = 0; r < n; ++r) v(r) = c.real(static_cast<std::size_t>(r));
      out[name] = a;
    } else if (c.type == Column::Type::kInteger) {
      py::array_t<std::int64_t> a(n);
      auto v = a.mutable_unchecked<1>();
      for (py::ssize_t r = 0; r < n; ++r) v(r) = c.integer(static_cast<std::size_t>(r));
      out[name] = a;
    } else {
      py::list text(n);
      for (py::ssize_t r = 0; r < n; ++r) {
        const std::string_view s = c.text(static_cast<std::size_t>(r));
        text[static_cast<size_t>(r)] = py::str(s.data(), s.size());
      }
      out[name] = np.attr("array")(text, py::arg("dtype") = "str");
    }
  }
  return out;
}

py::list table_rows(const scenarios::Table& table) {
  using scenarios::Column;
  py::list rows;
  for (std::size_t r = 0; r < table.rows; ++r) {
    py::dict row;
    for (const Column& c : table.columns) {  // a missing value (NA in the file) is None
      const py::str name(c.name);
      if (c.type == Column::Type::kReal) {
        const double v = c.real(r);
        row[name] = std::isnan(v) ? py::object(py::none()) : py::float_(v);
      } else if (c.type == Column::Type::kInteger) {
        const std::int64_t v = c.integer(r);
        row[name] = c.missing == v ? py::object(py::none()) : py::int_(v);
      } else {
        const std::string_view v = c.text(r);
        row[name] = v.empty() ? py::object(py::none()) : py::str(v.data(), v.size());
      }
    }
    rows.append(row);
  }
  return rows;
}

py::object json_value(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace dyadsim::python

PYBIND11_MODULE(dyadsim, m) {
  namespace py = pybind11;
  m.doc() = "dyadsim: scenarios, trials and the paper's protocol from Python, with numpy arrays (docs/python.md).";
  // A bad key or value: a ValueError whose message is the command line's.
  py::register_exception<dyadsim::scenarios::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  // Trials diverged so that the run could not go on (the command line's exit code 3).
  py::register_exception<dyadsim::experiment::DivergedError>(m, "DivergedError", PyExc_RuntimeError);
  dyadsim::python::bind_scenario(m);
  dyadsim::python::bind_partner(m);
  dyadsim::python::bind_runs(m);
}
