// Running a case (verification/case_runner.hpp) from Python as `grainwave run` does: the same
// reader, folder lock, checkpoint key (the case text's hash) and elastic control.
#include <fmt/core.h>
#include <pybind11/functional.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/hash.hpp"
#include "python/src/bindings.hpp"
#include "python/src/yaml_from_python.hpp"
#include "results/results_folder.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"
#include "verification/elastic_control.hpp"
#include "verification/folder_lock.hpp"

namespace grainwave::python {

namespace {

namespace gv = grainwave::verification;

struct CaseText {
  std::string text;
  std::string name;  // the file, or what error messages call the text
};

CaseText case_text(const std::string& text, const std::string& file, const std::string& name) {
  if (!file.empty()) return {grainwave::results::read_text_file(file), file};
  return {text, name};
}

gv::CaseSpec read_spec(const CaseText& c) {
  return gv::read_case(gv::ConfigSection::load_string(c.text, c.name));
}

// The checkpoint key of `grainwave run`: the case text's hash.
std::string config_key(const std::string& text) {
  return fmt::format("case-file-{:016x}", common::fnv1a(common::kStoredHashBasis, text));
}

// Messages go to the Python callable `log` (None: nowhere), under the GIL that the run itself
// releases. The callable is held through a shared pointer, so that copies of the options made
// without the GIL touch no Python reference count; the last owner lets it go under the GIL.
// With `interruptible`, a pending Ctrl-C (or an exception from the callable) is raised there:
// the run stops at that message, its last checkpoint kept. Only `log` is interruptible, not
// `announce`: the runner calls the latter inside a catch-all (reading a checkpoint).
std::function<void(const std::string&)> python_messages(const py::object& log, bool interruptible) {
  const std::shared_ptr<py::object> callable(new py::object(log), [](py::object* o) {
    py::gil_scoped_acquire acquire;
    delete o;
  });
  return [callable, interruptible](const std::string& message) {
    py::gil_scoped_acquire acquire;
    if (interruptible) {
      if (!callable->is_none()) (*callable)(message);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      return;
    }
    try {
      if (!callable->is_none()) (*callable)(message);
    } catch (py::error_already_set& e) {
      e.discard_as_unraisable("grainwave.run(log=...)");  // announcements cannot stop a run
    }
  };
}

// The case's frozen-plasticity twin in OUT/elastic-control/ and OUT/ratios.csv, as
// `grainwave run` writes them; a twin that fails numerically keeps its stages up to there.
void run_elastic_control(const gv::CaseSpec& spec, gv::RunOptions options) {
  const std::filesystem::path case_out = options.out;
  options.out = case_out / gv::kElasticControlFolder;
  options.config_key += "/elastic-control";
  try {
    gv::run_case(gv::elastic_control_spec(spec), options);
  } catch (const dem::SimulationFailure& e) {
    if (options.announce) options.announce("the elastic control failed: " + std::string(e.what()));
  }
  gv::control_ratios(grainwave::results::StageTable::read(case_out / "stages.csv"),
                     grainwave::results::StageTable::read(options.out / "stages.csv"))
      .write(case_out / "ratios.csv");
}

std::string run(const std::string& text, const std::string& file, const std::string& name,
                const std::string& out, const std::string& cache, int threads, bool resume,
                long max_steps, const py::object& log) {
  const CaseText c = case_text(text, file, name);
  gv::CaseSpec spec = read_spec(c);
  if (max_steps > 0)
    for (auto& segment : spec.segments) segment.max_steps = max_steps;
  gv::RunOptions options;
  options.out =
      out.empty() ? std::filesystem::path("runs") / spec.name : std::filesystem::path(out);
  options.cache = cache;
  options.threads = threads;
  options.resume = resume;
  options.config_key = config_key(c.text);
  options.log = python_messages(log, true);
  options.announce = python_messages(log, false);
  const gv::FolderLock lock(options.out);
  {
    py::gil_scoped_release release;
    gv::run_case(spec, options);
    if (spec.control == gv::CaseSpec::Control::elastic) run_elastic_control(spec, options);
  }
  return options.out.string();
}

}  // namespace

void bind_cases(py::module_& m) {
  m.def("case_yaml", &yaml_from_python, py::arg("case"),
        "The YAML text of a case given as a dict.");
  m.def(
      "read_case",
      [](const std::string& text, const std::string& file, const std::string& name) {
        const CaseText c = case_text(text, file, name);
        const gv::CaseSpec spec = read_spec(c);
        py::dict info;
        info["name"] = spec.name;
        info["path_type"] = spec.path_type;
        std::vector<std::string> segments;
        for (const auto& s : spec.segments) segments.push_back(s.name);
        info["segments"] = segments;
        info["probes"] = spec.probe_every > 0;
        info["yaml"] = c.text;
        return info;
      },
      py::arg("text"), py::arg("file"), py::arg("name"),
      "Reads and checks a case without running it (ConfigError names file, line and key).");
  m.def("run_case", &run, py::arg("text"), py::arg("file"), py::arg("name"), py::arg("out"),
        py::arg("cache"), py::arg("threads"), py::arg("resume"), py::arg("max_steps"),
        py::arg("log"), "Runs a case into `out` (default runs/<name>); returns the folder.");
}

}  // namespace grainwave::python
