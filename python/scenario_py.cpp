// dyadsim.Scenario: load, default, set, update, get, keys, to_yaml. Every value goes
// through the command line's own `--set` parser and validation, so Python and the command
// line accept the same values and reject the others with the same messages.
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "python/bindings.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_text.h"

namespace dyadsim::python {

namespace {

using scenarios::Scenario;

// A Python value as `--set` text: bool as true/false, an integer, a float in the shortest
// form that reads back to it (.inf, .nan), a string as it is, a sequence as [a,b,c].
std::string value_text(py::handle v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::float_>(v)) return scenarios::format_number(v.cast<double>());
  if (PyIndex_Check(v.ptr())) return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr())));
  if (py::hasattr(v, "__float__")) return scenarios::format_number(py::float_(py::reinterpret_borrow<py::object>(v)));
  if (py::isinstance<py::sequence>(v)) {
    std::string out = "[";
    for (py::handle e : v) out += (out.size() > 1 ? "," : "") + value_text(e, key);
    return out + "]";
  }
  throw py::type_error(key + ": a value of type " + std::string(py::str(v.get_type().attr("__name__"))) +
                       " cannot be a scenario value (expected a number, bool, string or list)");
}

std::string assignment(const std::string& key, py::handle value) { return key + "=" + value_text(value, key); }

py::object to_python(const scenarios::ScenarioValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::array<double, 3>>) return py::cast(std::vector<double>(x.begin(), x.end()));
        else return py::cast(x);
      },
      v);
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A scenario: the rig, the control, the task, the protocol, the analysis, the humans and "
                       "the robot, and the seed. Always valid: a rejected set() leaves it unchanged.")
      .def_static(
          "default", [] { return Scenario{}; }, "The built-in scenario: the paper's values.")
      .def_static(
          "load", [](const std::string& path) { return scenarios::load_scenario_file(path); }, py::arg("path"),
          "Reads a YAML scenario over the defaults, as --scenario does.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name) { return scenarios::load_scenario_string(text, name); },
          py::arg("text"), py::arg("name") = "<string>",
          "Reads a scenario from YAML text; `name` stands for the file in messages.")
      .def(
          "set",
          [](Scenario& s, const std::string& key, py::handle value) {
            const std::vector<std::string> one{assignment(key, value)};
            s = scenarios::resolve_scenario(s, "scenario", one);
          },
          py::arg("key"), py::arg("value"),
          "Sets one key as --set key=value does, and validates. Raises ValueError naming the key and the value.")
      .def(
          "update",
          [](Scenario& s, const py::dict& values) {
            std::vector<std::string> all;
            for (const auto& [k, v] : values) all.push_back(assignment(py::str(k), v));
            s = scenarios::resolve_scenario(s, "scenario", all);
          },
          py::arg("values"),
          "Sets several keys in order, then validates once, as repeated --set do (for keys valid only together).")
      .def(
          "get", [](const Scenario& s, const std::string& key) { return to_python(scenarios::get(s, key)); },
          py::arg("key"), "The value of one key (float, int, bool, str, or a list for task.decision_weights).")
      .def_static("keys", &scenarios::scenario_keys, "Every key, in the order dyadsim scenario prints them.")
      .def("to_yaml", &scenarios::to_yaml, "The resolved scenario as YAML: every key (scenario.resolved.yaml).")
      .def("copy", [](const Scenario& s) { return s; })
      .def("__copy__", [](const Scenario& s) { return s; })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return s; })
      .def(
          "__eq__", [](const Scenario& a, const Scenario& b) { return scenarios::to_yaml(a) == scenarios::to_yaml(b); },
          py::is_operator())
      .def("__repr__", [](const Scenario& s) { return "<dyadsim.Scenario seed=" + std::to_string(s.seed) + ">"; });
}

}  // namespace dyadsim::python
