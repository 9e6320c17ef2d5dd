// Reading what runs wrote (results/results_folder.hpp): stage tables (stages.csv, record.csv,
// ratios.csv), a case's summary.json, a suite's checks.json, and trace files — each through the
// reader the reports use, so a malformed file fails here as it fails there.

#include <string>
#include <vector>

#include "python/src/bindings.hpp"
#include "results/results_folder.hpp"
#include "signal/trace_csv.hpp"

namespace grainwave::python {

namespace {

// {column: array}, in the file's column order; blank cells are NaN.
py::dict stage_table(const std::string& file) {
  const grainwave::results::StageTable table = grainwave::results::StageTable::read(file);
  py::dict out;
  for (const std::string& name : table.columns()) out[py::str(name)] = to_array(table.column(name));
  return out;
}

py::dict trace_table(const std::string& file) {
  const signal::TraceTable table = signal::read_trace_table(file);
  py::dict columns, header;
  for (std::size_t c = 0; c < table.names.size(); ++c)
    columns[py::str(table.names[c])] = to_array(table.columns[c]);
  for (const signal::HeaderEntry& e : table.header)
    header[py::str(e.key)] = py::make_tuple(e.value, e.unit);
  py::dict out;
  out["columns"] = columns;
  out["header"] = header;
  return out;
}

// The checks as checks.json holds them, once read and checked entry by entry.
std::string checks_json(const std::string& file) {
  nlohmann::json list = nlohmann::json::array();
  for (const grainwave::results::Check& c : grainwave::results::read_checks(file))
    list.push_back(grainwave::results::to_json(c));
  return list.dump();
}

}  // namespace

void bind_results(py::module_& m) {
  m.def("read_stage_table", &stage_table, py::arg("file"),
        "A CSV table of numbers (stages.csv, record.csv) as {column: array}, units as named.");
  m.def("read_trace_table", &trace_table, py::arg("file"),
        "A trace CSV: {columns: {name: array}, header: {key: (value, unit)}}.");
  m.def(
      "read_summary",
      [](const std::string& file) { return grainwave::results::read_summary(file).dump(); },
      py::arg("file"), "A case's summary.json, checked, as JSON text.");
  m.def("read_checks", &checks_json, py::arg("file"),
        "A suite's checks.json, checked entry by entry, as JSON text.");
}

}  // namespace grainwave::python
