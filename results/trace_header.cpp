#include "results/trace_header.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace grainwave::results {
namespace {

// "# key: value [unit]" → key and value; false for any other line.
bool header_entry(const std::string& line, std::string& key, std::string& value) {
  if (line.rfind("# ", 0) != 0) return false;
  const std::size_t colon = line.find(": ", 2);
  if (colon == std::string::npos) return false;
  key = line.substr(2, colon - 2);
  value = line.substr(colon + 2);
  return true;
}

double header_number(const std::string& value, const std::filesystem::path& file, int line) {
  try {
    return std::stod(value);  // the unit after the number is left
  } catch (const std::logic_error&) {
    throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": '" + value +
                             "' is no number");
  }
}

TracePick& pick_named(std::vector<TracePick>& picks, const std::string& picker) {
  for (TracePick& p : picks)
    if (p.picker == picker) return p;
  picks.push_back({picker, std::numeric_limits<double>::quiet_NaN(), false});
  return picks.back();
}

}  // namespace

std::vector<TracePick> trace_picks(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  const std::string arrival = trace_header::arrival(""), admissible = trace_header::admissible("");
  std::vector<TracePick> picks;  // arrival NaN until its line is read
  std::string line, key, value;
  for (int number = 1; std::getline(in, line) && !line.empty() && line[0] == '#'; ++number) {
    if (!header_entry(line, key, value)) continue;
    if (key.rfind(arrival, 0) == 0) {
      pick_named(picks, key.substr(arrival.size())).arrival_s = header_number(value, file, number);
    } else if (key.rfind(admissible, 0) == 0) {
      pick_named(picks, key.substr(admissible.size())).admissible =
          header_number(value, file, number) == 1.0;
    }
  }
  // A verdict without an arrival marks nothing.
  std::erase_if(picks, [](const TracePick& p) { return std::isnan(p.arrival_s); });
  return picks;
}

}  // namespace grainwave::results
