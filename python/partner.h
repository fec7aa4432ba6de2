// A partner controller written in Python, in place of the robot on every robot handle.
// It is a C++ agents::Agent like the paper's robot (agents/agent.h): each 1 kHz tick it
// gets an Observation (time, its own handle, the force through it, the cursor, its screen)
// and returns a finger force in N. The trial runs with the GIL released; each call takes
// the GIL, so Python partners in several trials at once (jobs > 1) run one call at a time.
#pragma once

#include <memory>

#include "python/bindings.h"
#include "scenarios/agent_factory.h"

namespace dyadsim::python {

// A Python object that C++ may copy and drop without the GIL (inside factories that
// worker threads copy): the last copy lets it go under the GIL.
class SharedObject {
 public:
  explicit SharedObject(py::object o);  // with the GIL
  const py::object& get() const { return *p_; }  // use with the GIL

 private:
  std::shared_ptr<py::object> p_;
};

// run_trial's partner=: the callable `fn` on every robot handle.
scenarios::PartnerFactory partner_callable(py::object fn);
// reproduce's partner=: factory(trial, handle) called once per trial and robot handle,
// returning that handle's callable; `trial` is a dict (trial, condition, seed, ...).
scenarios::PartnerFactory partner_factory(py::object factory);

// Adds `note` to the Python exception (Python 3.11 exception notes), so a traceback says
// where in the simulation it was raised.
void add_note(const py::error_already_set& e, const std::string& note);

}  // namespace dyadsim::python
