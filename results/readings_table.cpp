#include "results/readings_table.hpp"

#include <algorithm>

namespace grainwave::results {

ReadingsTable readings_table(const std::vector<Check>& checks) {
  ReadingsTable t;
  for (const Check& c : checks) {
    if (c.reading.empty()) continue;
    if (std::find(t.readings.begin(), t.readings.end(), c.reading) == t.readings.end())
      t.readings.push_back(c.reading);
    const std::string base = c.id.substr(0, c.id.rfind('@'));
    if (!t.cell.count(base)) t.checks.push_back(base);
    const Check*& slot = t.cell[base][c.reading];
    if (!slot || (c.ensemble && !slot->ensemble)) slot = &c;
  }
  return t;
}

const Check* ReadingsTable::at(const std::string& check, const std::string& reading) const {
  const auto row = cell.find(check);
  if (row == cell.end()) return nullptr;
  const auto c = row->second.find(reading);
  return c == row->second.end() ? nullptr : c->second;
}

}  // namespace grainwave::results
