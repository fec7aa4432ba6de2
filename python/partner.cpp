#include "python/partner.h"

#include <cmath>
#include <string>

#include "agents/agent.h"
#include "controllers/condition.h"
#include "scenarios/task.h"

namespace dyadsim::python {

namespace {

// What a Python partner's screen shows; readable only during the call that received it.
struct ScreenView {
  const agents::Screen* screen = nullptr;
  const agents::Screen& get() const {
    if (!screen) throw std::runtime_error("Screen: readable only during the partner call that received it");
    return *screen;
  }
};

struct PartnerObservation {
  double time = 0.0;
  int handle = 0;
  int tick = 0;
  double cursor = 0.0, hand_position = 0.0, hand_velocity = 0.0, handle_force = 0.0;
  py::object screen;
};

std::string where(const std::string& trial, int handle, double t, long tick) {
  char time[32];
  std::snprintf(time, sizeof time, "%.3f", t);
  return trial + ", robot handle " + std::to_string(handle) + ", t = " + time + " s (tick " + std::to_string(tick) + ")";
}

class PythonPartner final : public agents::Agent {
 public:
  PythonPartner(py::object fn, int handle, std::string trial)
      : fn_(std::move(fn)), handle_(handle), trial_(std::move(trial)) {
    py::gil_scoped_acquire gil;
    gil.inc_ref();  // keeps this thread's Python state until the destructor, not per tick
    screen_ = py::cast(ScreenView{});
    view_ = screen_.cast<ScreenView*>();
    has_mode_ = py::hasattr(fn_, "mode");
    if (has_mode_) mode_ = py::str(fn_.attr("mode"));  // the mode it starts in, not logged as a change
  }
  ~PythonPartner() override {
    py::gil_scoped_acquire gil;
    view_ = nullptr;
    fn_ = py::object();
    screen_ = py::object();
    gil.dec_ref();
  }
  PythonPartner(const PythonPartner&) = delete;
  PythonPartner& operator=(const PythonPartner&) = delete;

  double act(const agents::Observation& obs) override {
    py::gil_scoped_acquire gil;
    view_->screen = obs.screen;
    struct Hide {
      ScreenView* v;
      ~Hide() { v->screen = nullptr; }
    } hide{view_};
    double force = 0.0;
    try {
      const py::object r = fn_(PartnerObservation{.time = obs.time, .handle = handle_, .tick = static_cast<int>(tick_),
                                                  .cursor = obs.cursor, .hand_position = obs.hand_position,
                                                  .hand_velocity = obs.hand_velocity, .handle_force = obs.handle_force,
                                                  .screen = screen_});
      force = PyFloat_AsDouble(r.ptr());
      if (force == -1.0 && PyErr_Occurred()) throw py::error_already_set();
      if (has_mode_) mode_ = py::str(fn_.attr("mode"));
    } catch (const py::error_already_set& e) {
      add_note(e, "dyadsim: raised in the partner at " + where(trial_, handle_, obs.time, tick_));
      throw;
    }
    if (!std::isfinite(force))
      throw py::value_error("the partner returned " + std::string(py::str(py::float_(force))) + " N at " +
                            where(trial_, handle_, obs.time, tick_) + ": a finger force must be a finite number of N");
    ++tick_;
    return force;
  }
  std::string_view mode() const override { return mode_; }

 private:
  py::object fn_;
  py::object screen_;
  ScreenView* view_ = nullptr;
  int handle_;
  std::string trial_;
  bool has_mode_ = false;
  std::string mode_;
  long tick_ = 0;
};

py::dict trial_info(const scenarios::TrialSpec& spec) {
  py::dict d;
  d["trial"] = spec.name();
  d["condition"] = std::string(controllers::to_string(spec.condition));
  d["seed"] = spec.seed;
  d["replication"] = spec.replication;
  d["dyad"] = spec.dyad;
  d["session_index"] = spec.session_index;
  d["training"] = spec.training;
  return d;
}

}  // namespace

SharedObject::SharedObject(py::object o)
    : p_(new py::object(std::move(o)), [](py::object* p) {
        py::gil_scoped_acquire gil;
        delete p;
      }) {}

void add_note(const py::error_already_set& e, const std::string& note) {
  if (py::hasattr(e.value(), "add_note")) e.value().attr("add_note")(note);
}

scenarios::PartnerFactory partner_callable(py::object fn) {
  if (!PyCallable_Check(fn.ptr())) throw py::type_error("partner: expected a callable (observation -> force in N)");
  return [fn = SharedObject(std::move(fn))](const scenarios::TrialSpec& spec, int handle) {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonPartner>(fn.get(), handle, spec.name());
  };
}

scenarios::PartnerFactory partner_factory(py::object factory) {
  if (!PyCallable_Check(factory.ptr()))
    throw py::type_error("partner: expected a factory callable (trial, handle) -> partner callable");
  return [factory = SharedObject(std::move(factory))](const scenarios::TrialSpec& spec,
                                                      int handle) -> std::unique_ptr<agents::Agent> {
    py::gil_scoped_acquire gil;
    py::object fn;
    try {
      fn = factory.get()(trial_info(spec), handle);
    } catch (const py::error_already_set& e) {
      add_note(e, "dyadsim: raised in the partner factory for " + spec.name() + ", robot handle " + std::to_string(handle));
      throw;
    }
    if (!PyCallable_Check(fn.ptr()))
      throw py::type_error("the partner factory returned " + std::string(py::repr(fn)) + " for " + spec.name() +
                           ", robot handle " + std::to_string(handle) + ": expected a callable");
    return std::make_unique<PythonPartner>(std::move(fn), handle, spec.name());
  };
}

void bind_partner(py::module_& m) {
  py::class_<agents::PathSample>(m, "PathSample", "The path at one screen row (m).")
      .def_readonly("centre", &agents::PathSample::centre)
      .def_readonly("left", &agents::PathSample::left)
      .def_readonly("right", &agents::PathSample::right)
      .def_readonly("forked", &agents::PathSample::forked)
      .def("__repr__", [](const agents::PathSample& p) {
        return "PathSample(centre=" + std::string(py::str(py::float_(p.centre))) + ", left=" +
               std::string(py::str(py::float_(p.left))) + ", right=" + std::string(py::str(py::float_(p.right))) +
               ", forked=" + (p.forked ? "True" : "False") + ")";
      });
  py::class_<ScreenView>(m, "Screen",
                         "The partner's screen: the path ahead and its highlight (agents/agent.h, Screen). Readable "
                         "only during the call that received it.")
      .def_property_readonly("now", [](const ScreenView& s) { return s.get().now(); }, "s, the current time")
      .def_property_readonly("preview_horizon", [](const ScreenView& s) { return s.get().preview_horizon(); },
                             "s, how far ahead the screen shows")
      .def("path", [](const ScreenView& s, double t) { return s.get().path(t); }, py::arg("t"),
           "The path at row t (s), for t in [now - history, now + preview_horizon]; rows beyond read as the horizon row.")
      .def("highlight", [](const ScreenView& s, double t) { return std::string(scenarios::to_string(s.get().highlight(t))); }, py::arg("t"),
           "The branch highlighted at row t: 'left', 'right' or 'none' (as samples.csv writes it).")
      .def_property_readonly("choice_straight", [](const ScreenView& s) { return s.get().choice_geometry().straight; },
                             "s, the CHOICE's straight part before the fork")
      .def_property_readonly("fork_transition",
                             [](const ScreenView& s) { return s.get().choice_geometry().fork_transition; },
                             "s, the branches open from the centre to their full gap");
  py::class_<PartnerObservation>(m, "Observation", "What a partner perceives at one tick (agents/agent.h, Observation).")
      .def_readonly("time", &PartnerObservation::time, "s")
      .def_readonly("tick", &PartnerObservation::tick, "ticks since the trial started")
      .def_readonly("handle", &PartnerObservation::handle, "the robot handle this partner holds")
      .def_readonly("cursor", &PartnerObservation::cursor, "m, the cursor on this partner's screen")
      .def_readonly("hand_position", &PartnerObservation::hand_position, "m, own handle tip")
      .def_readonly("hand_velocity", &PartnerObservation::hand_velocity, "m/s, own handle tip")
      .def_readonly("handle_force", &PartnerObservation::handle_force, "N, the force sensor between finger and handle")
      .def_readonly("screen", &PartnerObservation::screen, "the Screen");
}

}  // namespace dyadsim::python
