// Must compile (the control of reports_includes_engine.cpp): the report reads the schema.
#include "reports/results_report.hpp"
#include "results/results_folder.hpp"

int layering_probe() {
  return grainwave::results::kResultsSchemaVersion;
}
