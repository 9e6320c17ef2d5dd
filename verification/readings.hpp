#pragma once
// Readings (issue 20's interpretation study): a suite may run every case and every comparison
// under several [I] readings of the paper, each a set of case keys:
//
//   readings:
//     - name: default                      # letters, digits, '-', '_'
//       detail: the shipped defaults
//     - name: akb-30
//       detail: a_kbroken = 0.3 a_k, the bottom of the paper's range
//       set: {law: {a_kbroken: 45000}}  # 1/m
//
// `set` is merged into each case's `case:` section (into the case itself for kinds without
// one): maps merge key by key, anything else replaces; a map whose `name` differs from the one
// it lands on (another law) replaces it whole. Case <c> becomes <c>.<reading>, check <id>
// becomes <id>@<reading> (Check::reading), and every comparison runs once per reading on that
// reading's cases. A reading is validated with the case it lands on, before anything runs.
// interpretations.csv then tabulates each check under each reading.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "results/readings_table.hpp"
#include "verification/config.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

// The `readings` list of a suite file (empty if absent): names unique and folder-safe.
std::vector<Reading> parse_readings(const ConfigSection& root);

// Every case and comparison of `suite` once per reading of `suite.readings` (none: unchanged).
void expand_readings(Suite& suite);

// DIR/interpretations.csv: one row per check (its id without "@reading"), with its category,
// paragraph and expectation, then the measured value and the verdict under each reading, in the
// suite's order. The ensemble check stands for its members. Nothing is written when no check
// has a reading.
void write_readings_table(const std::filesystem::path& file,
                          const std::vector<results::Check>& checks,
                          const std::vector<Reading>& readings);

}  // namespace grainwave::verification
