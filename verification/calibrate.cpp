#include "verification/calibrate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/atomic_file.hpp"
#include "results/csv_text.hpp"
#include "verification/build_info.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}

void append_csv_row(std::string& text, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) text += ',';
    text += results::csv_cell(cells[i]);
  }
  text += '\n';
}

// A parameter's value for a person: "9.12 MPa", "0.45", "1000 MPa/s".
std::string readable(const CalibrateParameter& p, double si) {
  if (p.key.kind == SweptKey::Kind::quantity && p.key.si_unit != "1")
    return format_quantity(si, p.key.dimension);
  return fmt::format("{:.6g}", si) + (p.key.si_unit == "1" ? "" : " " + p.key.si_unit);
}

double chi_square_of(const CalibrateSpec& spec, const std::vector<double>& model) {
  double chi2 = 0.0;
  for (std::size_t k = 0; k < spec.targets.size(); ++k)
    chi2 += std::pow((model[k] - spec.targets[k].value) / spec.targets[k].sigma, 2);
  return chi2;
}

// The calibration's state between the optimiser's batches.
struct Calibration {
  const CalibrateSpec& spec;
  const CalibrateOptions& options;
  int max_evaluations = 0;
  std::vector<CalibrateEvaluation> evaluations;
  int jobs = 1, threads_per_run = 1, runs_run = 0, runs_taken = 0;

  void write_csv() const {
    common::write_file_atomically(options.runs.out / "evaluations.csv",
                                  calibrate_csv(spec, evaluations));
  }

  void print(const CalibrateEvaluation& e) const {
    if (!options.print) return;
    std::string values;
    for (std::size_t j = 0; j < spec.parameters.size(); ++j)
      values += (j ? ", " : "") + spec.parameters[j].key.key + " = " +
                readable(spec.parameters[j], e.parameters[j]);
    fmt::print("calibrate: {} {:<8} {}  chi2 {}{}\n", e.name, e.purpose, values,
               std::isfinite(e.chi_square) ? fmt::format("{:.4g}", e.chi_square) : "-",
               e.runs_taken ? fmt::format(" ({} runs taken)", e.runs_taken) : "");
    std::fflush(stdout);
  }

  // A peak targeted on a curve still rising at the loading's end is its last sample: said so.
  void warn_of_unreached_peak(const std::string& where, std::size_t test,
                              const SweepRunResult& run) const {
    if (run.status != SweepRunResult::Status::completed) return;
    const bool peak_targeted =
        std::any_of(spec.targets.begin(), spec.targets.end(), [&](const CalibrateTarget& t) {
          return t.test == test && t.quantity->name.starts_with("peak");
        });
    for (const SweepQuantity& q : sweep_quantities())
      if (q.column == "peak_reached" && peak_targeted && q.read(run.summary) == "false")
        fmt::print(stderr,
                   "calibrate: {}: the loading's curve was still rising at its end: its peak is "
                   "the last sample (a longer path.until_strain reaches the peak)\n",
                   where);
  }

  // One batch: every point's runs at once; each point's residuals, in order.
  std::vector<std::vector<double>> evaluate(const analytic::ResidualBatch& batch) {
    std::vector<SweepRun> runs;
    for (std::size_t k = 0; k < batch.points.size(); ++k) {
      const std::vector<SweepRun> point =
          spec.runs_at(batch.points[k], evaluation_name(evaluations.size() + k, max_evaluations));
      runs.insert(runs.end(), point.begin(), point.end());
    }
    const SweepResult r = run_sweep_runs(runs, options.runs);
    jobs = r.jobs, threads_per_run = r.threads_per_run;
    std::string failure;
    std::vector<std::vector<double>> residuals;
    for (std::size_t k = 0; k < batch.points.size(); ++k) {
      CalibrateEvaluation e;
      e.name = evaluation_name(evaluations.size(), max_evaluations);
      e.purpose = evaluations.empty()                                           ? "start"
                  : batch.purpose == analytic::ResidualBatch::Purpose::jacobian ? "jacobian"
                                                                                : "trial";
      e.parameters = batch.points[k];
      std::vector<double> r_k;
      for (const CalibrateTarget& t : spec.targets) {
        const SweepRunResult& run = r.runs[k * spec.tests.size() + t.test];
        const std::string where = e.name + "/" + spec.tests[t.test].name;
        double v = kNaN;
        if (run.status != SweepRunResult::Status::completed) {
          if (failure.empty()) failure = where + " failed: " + run.error;
        } else {
          v = target_model_value(t, run.summary);
          if (!std::isfinite(v) && failure.empty())
            failure = where + ": its summary.json has no " + t.quantity->name + " (" +
                      t.quantity->column + ")";
        }
        e.model.push_back(v);
        r_k.push_back((v - t.value) / t.sigma);
      }
      for (std::size_t i = 0; i < spec.tests.size(); ++i) {
        warn_of_unreached_peak(e.name + "/" + spec.tests[i].name, i,
                               r.runs[k * spec.tests.size() + i]);
        const bool taken = r.runs[k * spec.tests.size() + i].resumed;
        e.runs_taken += taken;
        runs_taken += taken;
        runs_run += !taken;
      }
      e.chi_square = chi_square_of(spec, e.model);
      evaluations.push_back(e);
      residuals.push_back(std::move(r_k));
      print(evaluations.back());
    }
    write_csv();
    if (!failure.empty()) throw CalibrateFailure(failure);
    return residuals;
  }
};

nlohmann::json matrix_json(const std::vector<std::vector<double>>& m) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& row : m) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) r.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
    j.push_back(r);
  }
  return j;
}

nlohmann::json optional_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json parameters_json(const CalibrateSpec& spec, const CalibrateResult& r) {
  nlohmann::json out = nlohmann::json::array();
  const bool fitted = !r.fit.parameters.empty();
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    const CalibrateParameter& p = spec.parameters[j];
    nlohmann::json e{{"key", p.key.key},  {"si_unit", p.key.si_unit}, {"start_si", p.start},
                     {"min_si", p.lo},    {"max_si", p.hi},           {"start", p.start_text},
                     {"min", p.min_text}, {"max", p.max_text}};
    if (fitted) {
      e["value_si"] = r.fit.parameters[j];
      e["value"] = readable(p, r.fit.parameters[j]);
      e["uncertainty_si"] = optional_number(r.fit.uncertainty[j]);
      e["at_bound"] = r.fit.at_bound[j];
    }
    out.push_back(e);
  }
  return out;
}

nlohmann::json targets_json(const CalibrateSpec& spec, const CalibrateResult& r) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < spec.targets.size(); ++k) {
    const CalibrateTarget& t = spec.targets[k];
    nlohmann::json e{{"target", t.label},
                     {"test", spec.tests[t.test].name},
                     {"quantity", t.quantity->name},
                     {"si_unit", t.si_unit},
                     {"value_si", t.value},
                     {"sigma_si", t.sigma},
                     {"value", t.value_text},
                     {"sigma", t.sigma_text}};
    if (!r.model.empty()) {
      e["model_si"] = optional_number(r.model[k]);
      e["normalised_residual"] = optional_number((r.model[k] - t.value) / t.sigma);
    }
    out.push_back(e);
  }
  return out;
}

void write_calibrate_json(const CalibrateSpec& spec, const CalibrateOptions& options,
                          const CalibrateResult& r, const std::string& status,
                          const std::string& reason, int max_evaluations) {
  const analytic::LeastSquaresResult& f = r.fit;
  const bool fitted = !f.parameters.empty();
  nlohmann::json j{{"calibrate", spec.name},
                   {"description", spec.description},
                   {"spec", spec.file},
                   {"targets_file", spec.targets_file},
                   {"version", GRAINWAVE_VERSION_STRING},
                   {"commit", git_commit()},
                   {"command_line", options.runs.command_line},
                   {"status", status},
                   {"reason", reason},
                   {"evaluations", r.evaluations.size()},
                   {"runs_run", r.runs_run},
                   {"runs_taken", r.runs_taken},
                   {"jobs", r.jobs},
                   {"threads_per_run", r.threads_per_run},
                   {"wall_s", r.wall_seconds},
                   {"optimiser",
                    {{"method", spec.method_name},
                     {"max_evaluations", max_evaluations},
                     {"fd_step_of_range", spec.optimiser.fd_step},
                     {"xtol_of_range", spec.optimiser.xtol},
                     {"ftol", spec.optimiser.ftol},
                     {"gtol", spec.optimiser.gtol},
                     {"bounds", "p = min + (max - min)(1 + tanh t)/2"}}},
                   {"parameters", parameters_json(spec, r)},
                   {"targets", targets_json(spec, r)}};
  if (fitted) {
    j["stop"] = analytic::stop_name(f.stop);
    j["iterations"] = f.iterations;
    j["best_evaluation"] = r.best;
    j["chi_square"] = f.chi_square;
    j["dof"] = f.dof;
    j["reduced_chi_square"] = optional_number(f.dof > 0 ? f.chi_square / f.dof : kNaN);
    j["covariance_scaling"] =
        f.covariance_scaled
            ? fmt::format("(J^T J)^-1 x reduced chi-square {:.4g} (dof {})", f.chi_square / f.dof,
                          f.dof)
            : "(J^T J)^-1 unscaled: as many targets as parameters (dof 0), the sigmas taken as "
              "given";
    j["covariance_si"] = matrix_json(f.covariance);
    j["jacobian_at_best"] = f.jacobian_point == f.parameters;
  }
  common::write_file_atomically(options.runs.out / "calibrate.json", j.dump(2) + "\n");
}

}  // namespace

std::string evaluation_name(std::size_t index, int max_evaluations) {
  const int width = std::max(4, static_cast<int>(std::to_string(max_evaluations).size()));
  return fmt::format("eval-{:0{}d}", index + 1, width);
}

double target_model_value(const CalibrateTarget& target, const nlohmann::json& summary) {
  for (const SweepQuantity& q : sweep_quantities()) {
    if (q.column != target.quantity->column) continue;
    const std::string text = q.read(summary);
    if (text.empty()) return kNaN;
    try {
      return std::stod(text) * target.quantity->column_to_si;
    } catch (const std::exception&) {
      return kNaN;
    }
  }
  return kNaN;
}

std::string calibrate_csv(const CalibrateSpec& spec,
                          const std::vector<CalibrateEvaluation>& evals) {
  std::vector<std::string> header{"evaluation", "purpose"};
  for (const CalibrateParameter& p : spec.parameters)
    header.push_back(p.key.key + "_" + p.key.si_unit);
  for (const CalibrateTarget& t : spec.targets) header.push_back(t.label + "_" + t.si_unit);
  for (const char* c : {"chi_square", "best_chi_square", "runs_taken", "folder"})
    header.emplace_back(c);
  std::string text;
  append_csv_row(text, header);
  double best = std::numeric_limits<double>::infinity();
  for (const CalibrateEvaluation& e : evals) {
    std::vector<std::string> row{e.name, e.purpose};
    for (double v : e.parameters) row.push_back(number(v));
    for (double v : e.model) row.push_back(number(v));
    if (e.purpose != "jacobian" && std::isfinite(e.chi_square)) best = std::min(best, e.chi_square);
    row.insert(row.end(),
               {number(e.chi_square), number(best), std::to_string(e.runs_taken), e.name});
    append_csv_row(text, row);
  }
  return text;
}

CalibrateResult run_calibrate(const CalibrateSpec& spec, const CalibrateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.runs.out);
  analytic::LeastSquaresOptions settings = spec.optimiser;
  if (options.max_evaluations > 0) settings.max_evaluations = options.max_evaluations;
  Calibration c{spec, options, settings.max_evaluations, {}};
  std::vector<analytic::BoundedParameter> parameters;
  for (const CalibrateParameter& p : spec.parameters)
    parameters.push_back({p.key.key, p.start, p.lo, p.hi});
  CalibrateResult result;
  auto finish = [&] {
    result.evaluations = c.evaluations;
    result.jobs = c.jobs, result.threads_per_run = c.threads_per_run;
    result.runs_run = c.runs_run, result.runs_taken = c.runs_taken;
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  try {
    result.fit = analytic::bounded_least_squares(
        parameters, spec.targets.size(),
        [&c](const analytic::ResidualBatch& b) { return c.evaluate(b); }, settings);
  } catch (const std::exception& e) {
    finish();
    write_calibrate_json(spec, options, result, "failed", e.what(), settings.max_evaluations);
    throw CalibrateFailure(e.what());
  }
  finish();
  for (const CalibrateEvaluation& e : c.evaluations)
    if (e.parameters == result.fit.parameters) {
      result.model = e.model;
      result.best = e.name;
      break;
    }
  write_calibrate_json(spec, options, result, result.fit.converged() ? "converged" : "stopped",
                       result.fit.reason, settings.max_evaluations);
  return result;
}

}  // namespace grainwave::verification
