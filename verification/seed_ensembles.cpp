// Seed ensembles: comparisons member by member, and the members' checks decided together
// (suite.hpp expand_seed_ensembles, decide_on_ensembles).
#include <fmt/core.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "analytic/fits.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {
namespace {

// Each ensemble's members in order, by the case they were made from.
std::map<std::string, std::vector<std::string>> members_by_base(const Suite& expanded) {
  std::map<std::string, std::vector<std::string>> out;
  for (const SuiteCase& sc : expanded.cases)
    if (!sc.ensemble_of.empty()) out[sc.ensemble_of].push_back(sc.name);
  return out;
}

results::Check ensemble_check(const std::vector<const results::Check*>& rows,
                              results::Check::Ensemble::Rule rule,
                              const std::map<std::string, std::string>& base_of) {
  results::Check e = *rows.front();
  std::vector<std::string> bases;
  for (const std::string& n : split_names(e.case_name)) {
    const auto b = base_of.find(n);
    bases.push_back(b == base_of.end() ? n : b->second);
  }
  e.case_name = join_names(bases);
  results::Check::Ensemble ens;
  ens.rule = rule;
  std::vector<double> finite;
  for (const results::Check* r : rows) {
    ens.values.push_back(r->measured);
    ens.members.push_back(r->case_name);
    if (std::isfinite(r->measured)) finite.push_back(r->measured);
  }
  const analytic::SampleMean m = analytic::sample_mean(finite);
  e.measured = finite.empty() ? std::numeric_limits<double>::quiet_NaN() : m.mean;
  ens.sd = m.sd;
  ens.low = m.low;
  ens.high = m.high;
  e.ensemble = std::make_shared<const results::Check::Ensemble>(std::move(ens));
  const std::size_t missing = rows.size() - finite.size();
  e.detail = fmt::format(
      "{} [seed ensemble: {}{}; decided on the {}]",
      rows.front()->detail.substr(0, rows.front()->detail.find(" [")), e.ensemble_summary(),
      missing ? fmt::format("; {} members measured nothing", missing) : "",
      rule == results::Check::Ensemble::Rule::interval ? "whole interval" : "mean");
  e.gating = rows.front()->category != "diagnostic";
  return e;
}

}  // namespace

std::vector<ComparisonSpec> ensemble_comparisons(const std::vector<ComparisonSpec>& comparisons,
                                                 const Suite& expanded) {
  const auto members = members_by_base(expanded);
  std::vector<ComparisonSpec> out;
  for (const ComparisonSpec& spec : comparisons) {
    bool seeded = false;
    for (const std::string& c : spec.cases) seeded = seeded || members.count(c);
    if (!seeded) {
      out.push_back(spec);
      continue;
    }
    // Member k of every seeded case together (each case has `seeds` members, in seed order).
    for (int k = 0; k < expanded.seeds; ++k) {
      ComparisonSpec m = spec;
      m.member = ".member" + std::to_string(k + 1);
      for (std::string& c : m.cases)
        if (const auto it = members.find(c); it != members.end()) c = it->second.at(k);
      out.push_back(std::move(m));
    }
  }
  return out;
}

std::vector<results::Check> decide_on_ensembles(const std::vector<results::Check>& checks,
                                                const Suite& expanded) {
  std::map<std::string, std::string> base_of;
  for (const SuiteCase& sc : expanded.cases)
    if (!sc.ensemble_of.empty()) base_of[sc.name] = sc.ensemble_of;
  std::map<std::string, results::Check::Ensemble::Rule> rules;
  for (const SuiteCase& sc : expanded.cases)
    for (const CheckSpec& spec : sc.checks) rules[spec.id] = spec.ensemble_rule;
  auto from_member = [&](const results::Check& c) {
    for (const std::string& n : split_names(c.case_name))
      if (base_of.count(n)) return true;
    return false;
  };
  // Rows by id, in the order ids first appear.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const results::Check*>> rows;
  for (const results::Check& c : checks) {
    if (!rows.count(c.id)) order.push_back(c.id);
    rows[c.id].push_back(&c);
  }
  std::vector<results::Check> out;
  for (const std::string& id : order) {
    const std::vector<const results::Check*>& group = rows[id];
    std::vector<const results::Check*> members;
    for (const results::Check* c : group)
      if (from_member(*c)) members.push_back(c);
    if (members.empty()) {
      for (const results::Check* c : group) out.push_back(*c);
      continue;
    }
    const auto rule = rules.count(id) ? rules[id] : results::Check::Ensemble::Rule::mean;
    out.push_back(ensemble_check(members, rule, base_of));
    for (const results::Check* c : members) {
      out.push_back(*c);
      out.back().gating = false;
    }
  }
  return out;
}

}  // namespace grainwave::verification
