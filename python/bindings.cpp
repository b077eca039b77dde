// The Python module's C++ part, armfit._armfit (pybind11). The Python package armfit
// (python/armfit/__init__.py) wraps it: NumPy arrays, dicts, DataFrames, docstrings with units.
//
// Arrays leave C++ as Array objects that own their std::vector<double> and expose it through
// the buffer protocol, so numpy.asarray() views them without a copy (this works with any
// NumPy, and pybind11's own numpy.h of Debian 12 predates NumPy 2's ABI).
//
// Long calls (fit, diagnosis, recordings) release the GIL. During fit() a SIGINT handler of
// armfit's own stops the fit as in the CLI (the best point reached is kept); the package
// raises armfit.FitInterrupted, a KeyboardInterrupt carrying it. Progress reaches the Python
// callback at most 20 times a second (the fit's thread takes the GIL for it).
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <signal.h>  // sigaction
#include <memory>
#include <limits>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "armfit/version.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/stepper_from_files.hpp"
#include "report/fit_report.hpp"
#include "report/trajectory_csv.hpp"
#include "simulate/simulator.hpp"
#include "simulate/stepper.hpp"

namespace py = pybind11;

namespace {

// A read-only 1-D array of doubles that owns its storage (the buffer protocol's exporter).
struct Array {
  std::vector<double> v;
};

py::object array_of(std::vector<double> v) { return py::cast(Array{std::move(v)}); }

// A subject file as the fit reads it.
struct PySubject {
  std::string path;
  armfit::SubjectInput input;
};

// A parameters file: the seven passive parameters and, for a diagnosed model, its terms.
struct PyParams {
  std::string path;
  armfit::ModelParams params;
};

py::dict passive_dict(const armfit::PassiveParams<double>& p) {
  py::dict d;
  const auto a = p.as_array();
  for (std::size_t i = 0; i < a.size(); ++i) d[py::str(std::string(armfit::passive_parameters[i].name))] = a[i];
  return d;
}

// The terms of a diagnosed model: {term: {parameter: value}}, a per-experiment parameter as a
// list of its three values; terms whose every value is zero (off) left out.
py::dict effects_dict(const armfit::EffectParams<double>& e) {
  py::dict d;
  const auto a = e.as_array();
  for (const armfit::EffectInfo& term : armfit::effect_catalogue()) {
    bool on = false;  // as term_on: an amplitude non-zero (shapes have defaults that are not)
    for (const armfit::EffectParameterInfo& info : term.all)
      if (info.kind == armfit::ParamKind::amplitude)
        for (std::size_t j = 0; j < (info.per_experiment ? armfit::experiment_slots : 1); ++j)
          on = on || a[info.index + j] != 0.0;
    if (!on) continue;
    py::dict values;
    for (const armfit::EffectParameterInfo& info : term.all) {
      if (info.per_experiment) {
        py::list v;
        for (std::size_t j = 0; j < armfit::experiment_slots; ++j) v.append(a[info.index + j]);
        values[py::str(std::string(info.name))] = v;
      } else {
        values[py::str(std::string(info.name))] = a[info.index];
      }
    }
    d[py::str(std::string(term.name))] = values;
  }
  return d;
}

armfit::Experiment experiment_of(int number) {
  const auto e = armfit::experiment_from_number(number);
  if (!e) throw py::value_error("experiment must be 1, 2 or 3 (got " + std::to_string(number) + ")");
  return *e;
}

// ---- simulate ----------------------------------------------------------------------------

py::dict simulate(const PySubject& s, const PyParams& p, int experiment, double load, double theta0,
                  double duration, double rate) {
  const armfit::Experiment e = experiment_of(experiment);
  if (!(load >= 0) || !(load <= armfit::max_hand_load_kg))
    throw py::value_error("load must be a hand load in kg within [0, " + std::to_string(armfit::max_hand_load_kg) + "]");
  if (!(duration > 0) || !std::isfinite(duration)) throw py::value_error("duration must be a positive number of s");
  if (!(rate > 0) || !std::isfinite(rate)) throw py::value_error("rate must be a positive number of Hz");
  if (duration * rate > 1e7) throw py::value_error("duration * rate must be at most 1e7 samples");
  const armfit::Subject& subject = s.input.loaded.subject;
  if (std::isnan(theta0)) theta0 = armfit::nominal_theta0(e, subject.limits.theta_lim1);
  if (!(theta0 >= 0 && theta0 <= M_PI)) throw py::value_error("theta0 must be an elbow angle in rad within [0, pi]");
  const armfit::ArmModel<double> model = armfit::make_model(subject, p.params.passive, e, load, p.params.effects);
  std::array<std::vector<double>, armfit::simulation_column_count> columns;
  armfit::SimResult r;
  double engine_us = 0;
  {
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    thread_local armfit::Simulator sim;  // reused: after the first call a simulation allocates little
    armfit::Trajectory traj;
    r = sim.simulate(model, theta0, armfit::uniform_grid(duration, rate), traj);
    if (r.ok()) columns = armfit::simulation_columns(model, traj);
    engine_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  }
  if (!r.ok())
    throw std::runtime_error(std::string("simulation failed (") + armfit::to_string(r.status) + "): " + r.message);
  py::dict out;
  for (std::size_t k = 0; k < columns.size(); ++k)
    out[armfit::simulation_column_names[k]] = array_of(std::move(columns[k]));
  out["steps"] = r.steps;
  out["events"] = r.events;
  out["engine_us"] = engine_us;  // the simulation and its columns, for the overhead benchmark
  return out;
}

// ---- long calls on a thread of their own ---------------------------------------------------

struct Progress {
  int stage;
  std::string run;
  std::size_t evaluations;
  double best;
};

// SIGINT during a long call: a handler of armfit's own sets the call's stop flag, as the CLI's
// does (the work ends cleanly at the best point reached); Python's handler is put back after.
class SigintToStop {
 public:
  explicit SigintToStop(std::atomic<bool>& stop) {
    flag_ = &stop;
    fired_ = 0;
    struct sigaction sa {};
    sa.sa_handler = &SigintToStop::handler;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    installed_ = sigaction(SIGINT, &sa, &old_) == 0;
  }
  ~SigintToStop() {
    if (installed_) sigaction(SIGINT, &old_, nullptr);
    flag_ = nullptr;
  }
  SigintToStop(const SigintToStop&) = delete;
  SigintToStop& operator=(const SigintToStop&) = delete;
  bool fired() const { return fired_ != 0; }

 private:
  static void handler(int) {
    fired_ = 1;
    if (flag_) flag_->store(true);
  }
  static inline std::atomic<bool>* flag_ = nullptr;
  static inline volatile std::sig_atomic_t fired_ = 0;
  struct sigaction old_ {};
  bool installed_ = false;
};

// Runs work(stop, report) on this thread with the GIL released. report(progress), which the
// work calls at every step, takes the GIL at most 20 times a second to call `callback` with
// the latest progress and to let Python run its pending signal handlers (another thread's
// _thread.interrupt_main, say). Ctrl-C (SIGINT) sets the stop flag directly. Returns whether
// an interrupt stopped the work; an exception of the callback stops it too and is re-raised.
template <class Work>
bool run_interruptible(Work&& work, const py::object& callback) {
  std::atomic<bool> stop{false};
  bool interrupted = false;
  py::object callback_error;  // null until the callback raises
  auto last = std::chrono::steady_clock::now();
  auto report = [&](const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(50) || stop) return;
    last = now;
    py::gil_scoped_acquire gil;
    if (!callback.is_none()) {
      try {
        callback(p.stage, p.run, p.evaluations, p.best);
      } catch (py::error_already_set& e) {
        stop = true;
        if (e.matches(PyExc_KeyboardInterrupt))
          interrupted = true;  // an interrupt while the callback ran
        else
          callback_error = py::reinterpret_borrow<py::object>(e.value());
        return;
      }
    }
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted = true;
      stop = true;
    }
  };
  {
    SigintToStop sigint(stop);
    py::gil_scoped_release release;
    work(stop, report);
    interrupted = interrupted || sigint.fired();
  }
  if (callback_error) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(callback_error.ptr())), callback_error.ptr());
    throw py::error_already_set();
  }
  return interrupted;
}

// The fit (both stages), assessment and, if asked, the diagnosis, as `armfit_cli fit` runs
// them (the same stages, seeds and options); returns result.json's text, whether Ctrl-C
// stopped it.
std::pair<std::string, bool> fit(const PySubject& s, unsigned threads, bool diagnose, bool surfaces,
                                 const py::object& progress) {
  std::string json;
  const bool interrupted = run_interruptible(
      [&](std::atomic<bool>& stop, const auto& report) {
        const armfit::LoadedSubject& loaded = s.input.loaded;
        const armfit::Recordings recordings = armfit::recordings_from_files(loaded);
        armfit::FitProblem problem(loaded.subject, armfit::make_target_set(recordings, loaded), threads);
        const armfit::FitProgressFunction say = [&](int stage, const std::string& run, std::size_t evals,
                                                    double best) { report(Progress{stage, run, evals, best}); };
        const armfit::FitRun f = armfit::run_fit(problem, armfit::fit_seeds(s.input.earlier),
                                                 armfit::fit_procedure_options(loaded.fit), &stop, say);
        armfit::AssessmentOptions ao;
        ao.uncertainty = !stop;
        ao.surfaces = ao.uncertainty && surfaces;
        armfit::FitAssessment assessment = armfit::assess_fit(problem, f.outcome.params, ao, &stop);
        armfit::Diagnosis diagnosis;
        const bool diagnosed = diagnose && !stop;
        if (diagnosed) diagnosis = armfit::diagnose_fit(problem, f.outcome.params, armfit::DiagnosisOptions{}, &stop);
        const armfit::FitReport r = armfit::make_report(s.input, s.path, recordings, problem, f,
                                                        std::move(assessment), diagnosed ? &diagnosis : nullptr);
        json = armfit::format_result_json(r);
      },
      progress);
  return {json, interrupted};
}

py::dict read_recordings(const PySubject& s) {
  armfit::Recordings rec;
  {
    py::gil_scoped_release release;
    rec = armfit::recordings_from_files(s.input.loaded);
  }
  py::list trials;
  for (const armfit::ProcessedTrial& t : rec.result.trials) {
    py::dict d;
    d["file"] = t.file;
    d["experiment"] = armfit::number(t.experiment);
    d["load"] = t.load_kg;
    d["used"] = t.used;
    d["reason"] = t.reason;
    d["theta0"] = t.theta0;
    d["format"] = t.format;
    d["release_found"] = t.release_found;
    d["release_t"] = t.release_found ? t.t_release : std::numeric_limits<double>::quiet_NaN();
    d["release_method"] = armfit::to_string(t.release.method);
    d["release_source"] = t.release.source;
    d["release_clarity"] = t.release.clarity;
    d["t"] = array_of(t.t);
    d["theta"] = array_of(t.theta);
    trials.append(d);
  }
  py::list averages;
  for (const armfit::ConfigurationAverage& a : rec.result.averages) {
    py::dict d;
    d["experiment"] = armfit::number(a.experiment);
    d["load"] = a.load_kg;
    d["n_trials"] = a.n_trials;
    d["theta0"] = a.theta0_mean;
    d["t"] = array_of(a.t);
    d["mean"] = array_of(a.mean);
    d["sd"] = array_of(a.sd);
    averages.append(d);
  }
  py::dict out;
  out["trials"] = trials;
  out["averages"] = averages;
  return out;
}

// ---- the stepper -------------------------------------------------------------------------

py::dict step_output(const armfit::StepOutput& o) {
  py::dict d;
  d["t"] = o.state.t;
  d["theta"] = o.state.theta;
  d["omega"] = o.state.omega;
  d["activation"] = py::make_tuple(o.state.activation[0], o.state.activation[1]);
  d["excitation"] = py::make_tuple(o.excitation[0], o.excitation[1]);
  d["F_CE"] = py::make_tuple(o.F_CE[0], o.F_CE[1]);
  d["F1"] = o.torques.F1;
  d["F2"] = o.torques.F2;
  d["tau_biceps"] = o.torques.biceps;
  d["tau_triceps"] = o.torques.triceps;
  d["tau_lim1"] = o.torques.lim1;
  d["tau_lim2"] = o.torques.lim2;
  d["tau_gravity"] = o.torques.gravity;
  d["tau_damping"] = o.torques.joint_damping;
  d["steps"] = o.sim.steps;
  return d;
}

armfit::MuscleCommand command_of(const std::string& kind, double biceps, double triceps) {
  if (kind == "force") return armfit::MuscleCommand::forces(biceps, triceps);
  if (kind == "intensity") return armfit::MuscleCommand::intensity(biceps, triceps);
  if (kind == "pulse_width") return armfit::MuscleCommand::pulse_width(biceps, triceps);
  throw py::value_error("command kind must be 'force', 'intensity' or 'pulse_width' (got '" + kind + "')");
}

}  // namespace

PYBIND11_MODULE(_armfit, m) {
  m.doc() = "armfit's C++ engine (use the armfit package, which wraps this module)";
  m.attr("__version__") = ARMFIT_VERSION_STRING;

  static py::exception<armfit::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const armfit::InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("field") = e.field();
      err.attr("reason") = e.reason();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });

  py::class_<Array>(m, "Array", py::buffer_protocol())
      .def_buffer([](Array& a) -> py::buffer_info {
        return py::buffer_info(a.v.data(), sizeof(double), py::format_descriptor<double>::format(), 1,
                               {a.v.size()}, {sizeof(double)}, true);
      })
      .def("__len__", [](const Array& a) { return a.v.size(); });

  py::class_<PySubject>(m, "Subject")
      .def_readonly("path", &PySubject::path)
      .def_property_readonly("name", [](const PySubject& s) { return s.input.loaded.subject.name; })
      .def_property_readonly("warnings", [](const PySubject& s) { return s.input.loaded.warnings; })
      .def_property_readonly("recordings", [](const PySubject& s) { return s.input.loaded.recordings.size(); })
      .def_property_readonly("has_earlier_fit", [](const PySubject& s) { return s.input.earlier.has_value(); });

  py::class_<PyParams>(m, "Params")
      .def_readonly("path", &PyParams::path)
      .def_property_readonly("passive", [](const PyParams& p) { return passive_dict(p.params.passive); })
      .def_property_readonly("terms", [](const PyParams& p) { return effects_dict(p.params.effects); });

  m.def("load_subject", [](const std::string& path) { return PySubject{path, armfit::read_subject_input(path)}; },
        py::arg("path"));
  m.def("load_params", [](const std::string& path) { return PyParams{path, armfit::load_model_params(path)}; },
        py::arg("path"));
  m.def("simulate", &simulate, py::arg("subject"), py::arg("params"), py::arg("experiment"), py::arg("load"),
        py::arg("theta0"), py::arg("duration"), py::arg("rate"));
  m.def("fit", &fit, py::arg("subject"), py::arg("threads"), py::arg("diagnose"), py::arg("surfaces"),
        py::arg("progress"));
  m.def("read_recordings", &read_recordings, py::arg("subject"));
  m.def("sundials_build", &armfit::sundials_build);
  m.def("version_text", &armfit::armfit_version);

  py::class_<armfit::Stepper>(m, "Stepper")
      .def(py::init([](const std::string& subject_file, const std::string& params_file, double upper_arm_angle,
                       double load, int experiment) {
             armfit::StepperOptions o;
             o.m_load = load;
             o.experiment = experiment_of(experiment);
             return armfit::stepper_from_files(subject_file, params_file, upper_arm_angle, o);
           }),
           py::arg("subject_file"), py::arg("params_file"), py::arg("upper_arm_angle"), py::arg("load"),
           py::arg("experiment"))
      .def(
          "step",
          [](armfit::Stepper& s, double dt, const std::string& kind, double biceps, double triceps) {
            armfit::StepOutput o;
            {
              py::gil_scoped_release release;
              o = s.step(dt, command_of(kind, biceps, triceps));
            }
            if (!o.sim.ok())
              throw std::runtime_error(std::string("step failed (") + armfit::to_string(o.sim.status) +
                                       "): " + o.sim.message);
            return step_output(o);
          },
          py::arg("dt"), py::arg("kind"), py::arg("biceps"), py::arg("triceps"))
      .def(
          "step_law",
          [](armfit::Stepper& s, double dt, const py::function& law) {
            // A continuous law, called inside the integration (so the GIL stays held); what it
            // raises is stored by the stepper, the step rolled back, and re-raised here.
            const armfit::Controller c = [&law](double t, const armfit::StepperState& st) {
              const py::tuple r = law(t, st.theta, st.omega, st.activation[0], st.activation[1]);
              if (r.size() != 3) throw py::value_error("a law returns (kind, biceps, triceps)");
              return command_of(r[0].cast<std::string>(), r[1].cast<double>(), r[2].cast<double>());
            };
            const armfit::StepOutput o = s.step(dt, c);
            if (!o.sim.ok())
              throw std::runtime_error(std::string("step failed (") + armfit::to_string(o.sim.status) +
                                       "): " + o.sim.message);
            return step_output(o);
          },
          py::arg("dt"), py::arg("law"))
      .def("set_state",
           [](armfit::Stepper& s, double t, double theta, double omega, double a1, double a2) {
             armfit::StepperState st;
             st.t = t;
             st.theta = theta;
             st.omega = omega;
             st.activation = {a1, a2};
             s.set_state(st);
           },
           py::arg("t"), py::arg("theta"), py::arg("omega"), py::arg("a_biceps"), py::arg("a_triceps"))
      .def_property_readonly("state", [](const armfit::Stepper& s) {
        const armfit::StepperState& st = s.state();
        py::dict d;
        d["t"] = st.t;
        d["theta"] = st.theta;
        d["omega"] = st.omega;
        d["activation"] = py::make_tuple(st.activation[0], st.activation[1]);
        return d;
      });
}
