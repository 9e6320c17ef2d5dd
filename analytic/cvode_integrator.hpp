#pragma once
// A small owner of one SUNDIALS CVODE (v6, SUNContext) integration: Adams–Moulton with the
// fixed-point nonlinear solver (the reference models are smooth and non-stiff, so no Jacobian or
// linear solver is needed), per-component absolute tolerances, optional root functions (events).
//
// Callbacks are C++ functions; an exception thrown inside one is caught at the C boundary,
// CVODE is told the callback failed, and the exception is re-thrown from advance(). (Reporting
// domain errors as "recoverable" was tried: CVODE 6.4 then shrinks the step at the domain
// boundary and can return a state it cannot interpolate from; models stop at their boundary
// with a root function instead.)
#include <functional>
#include <memory>
#include <vector>

namespace grainwave::analytic {

class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  using RootFunctions = std::function<void(double t, const double* y, double* g)>;

  struct Options {
    double relative_tolerance = 1e-10;
    std::vector<double> absolute_tolerance;  // one per component
    long max_steps = 200000;                 // per call of advance()
  };

  // Root functions g_i (n_roots of them) are watched for sign changes; root_directions[i] is +1
  // (only increasing crossings), -1 (only decreasing) or 0 (both); empty means all 0.
  CvodeIntegrator(int size, Rhs rhs, Options options, int n_roots = 0, RootFunctions roots = {},
                  std::vector<int> root_directions = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // (Re)starts the integration at (t0, y0), forgetting the step history: called at the start and
  // after every event that changes the right-hand side.
  void restart(double t0, const double* y0);

  struct Result {
    double t = 0.0;
    std::vector<int> roots_found;  // empty unless integration stopped at a root (+1/-1 per g_i)
    bool at_root() const { return !roots_found.empty(); }
  };
  // Integrates towards t_out without stepping past t_stop (>= t_out); y receives the solution at
  // the returned t, which is t_out unless a root was found first.
  Result advance(double t_out, double t_stop, double* y);

  int size() const { return size_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_;
};

}  // namespace grainwave::analytic
