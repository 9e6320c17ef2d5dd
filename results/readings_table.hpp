#pragma once
// The checks of a suite run under several [I] readings (verification/readings.hpp), arranged
// as a table: what interpretations.csv and the report's interpretation section show.
#include <map>
#include <string>
#include <vector>

#include "results/results_folder.hpp"

namespace grainwave::results {

// Each check under each reading: the readings in the order their checks first appear, the checks
// by their id without "@reading" in suite order, and per (check, reading) the check standing for
// it — the ensemble's where the reading ran on a seed ensemble, else the only one.
struct ReadingsTable {
  std::vector<std::string> readings, checks;
  std::map<std::string, std::map<std::string, const Check*>> cell;
  const Check* at(const std::string& check, const std::string& reading) const;  // or nullptr
};
ReadingsTable readings_table(const std::vector<Check>& checks);  // points into `checks`

}  // namespace grainwave::results
