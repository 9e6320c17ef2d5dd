#include "analytic/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

namespace grainwave::analytic {

struct CvodeIntegrator::Impl {
  Rhs rhs;
  RootFunctions roots;
  int n_roots = 0;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector abs_tol = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  void* cvode = nullptr;
  std::exception_ptr callback_error;
  std::string last_message;

  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;  // unrecoverable: CVODE stops and advance() re-throws
    }
  }

  static int root_callback(double t, N_Vector y, double* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->roots(t, N_VGetArrayPointer(y), g);
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static void error_callback(int, const char* module, const char* function, char* message,
                             void* data) {
    auto* self = static_cast<Impl*>(data);
    self->last_message = std::string(module) + "/" + function + ": " + message;
  }

  void check(int flag, const char* what) const {
    if (flag < 0) {
      throw std::runtime_error(std::string("CVODE ") + what + " failed (flag " +
                               std::to_string(flag) + ")" +
                               (last_message.empty() ? "" : ": " + last_message));
    }
  }

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (abs_tol) N_VDestroy(abs_tol);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

CvodeIntegrator::CvodeIntegrator(int size, Rhs rhs, Options options, int n_roots,
                                 RootFunctions roots, std::vector<int> root_directions)
    : impl_(std::make_unique<Impl>()), size_(size) {
  if (size <= 0) throw std::invalid_argument("CvodeIntegrator: size must be positive");
  if (static_cast<int>(options.absolute_tolerance.size()) != size) {
    throw std::invalid_argument("CvodeIntegrator: one absolute tolerance per component needed");
  }
  Impl& m = *impl_;
  m.rhs = std::move(rhs);
  m.roots = std::move(roots);
  m.n_roots = n_roots;
  if (SUNContext_Create(nullptr, &m.context) != 0) {
    throw std::runtime_error("SUNContext_Create failed");
  }
  m.y = N_VNew_Serial(size, m.context);
  m.abs_tol = N_VNew_Serial(size, m.context);
  if (!m.y || !m.abs_tol) throw std::runtime_error("N_VNew_Serial failed");
  std::fill_n(N_VGetArrayPointer(m.y), size, 0.0);
  std::copy(options.absolute_tolerance.begin(), options.absolute_tolerance.end(),
            N_VGetArrayPointer(m.abs_tol));

  m.cvode = CVodeCreate(CV_ADAMS, m.context);
  if (!m.cvode) throw std::runtime_error("CVodeCreate failed");
  m.check(CVodeSetErrHandlerFn(m.cvode, &Impl::error_callback, &m), "SetErrHandlerFn");
  m.check(CVodeInit(m.cvode, &Impl::rhs_callback, 0.0, m.y), "Init");
  m.check(CVodeSetUserData(m.cvode, &m), "SetUserData");
  m.check(CVodeSVtolerances(m.cvode, options.relative_tolerance, m.abs_tol), "SVtolerances");
  m.nonlinear_solver = SUNNonlinSol_FixedPoint(m.y, 0, m.context);
  if (!m.nonlinear_solver) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
  m.check(CVodeSetNonlinearSolver(m.cvode, m.nonlinear_solver), "SetNonlinearSolver");
  m.check(CVodeSetMaxNumSteps(m.cvode, options.max_steps), "SetMaxNumSteps");
  if (n_roots > 0) {
    m.check(CVodeRootInit(m.cvode, n_roots, &Impl::root_callback), "RootInit");
    if (!root_directions.empty()) {
      if (static_cast<int>(root_directions.size()) != n_roots) {
        throw std::invalid_argument("CvodeIntegrator: one root direction per root function");
      }
      m.check(CVodeSetRootDirection(m.cvode, root_directions.data()), "SetRootDirection");
    }
    // Root functions that are constant on a stretch (inactive events) are expected.
    m.check(CVodeSetNoInactiveRootWarn(m.cvode), "SetNoInactiveRootWarn");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::restart(double t0, const double* y0) {
  Impl& m = *impl_;
  std::copy_n(y0, size_, N_VGetArrayPointer(m.y));
  m.check(CVodeReInit(m.cvode, t0, m.y), "ReInit");
}

CvodeIntegrator::Result CvodeIntegrator::advance(double t_out, double t_stop, double* y) {
  Impl& m = *impl_;
  m.check(CVodeSetStopTime(m.cvode, t_stop), "SetStopTime");
  Result result;
  const int flag = CVode(m.cvode, t_out, m.y, &result.t, CV_NORMAL);
  if (m.callback_error) {
    std::exception_ptr error = m.callback_error;
    m.callback_error = nullptr;
    std::rethrow_exception(error);
  }
  m.check(flag, "step");
  std::copy_n(N_VGetArrayPointer(m.y), size_, y);
  if (flag == CV_ROOT_RETURN) {
    result.roots_found.assign(static_cast<std::size_t>(m.n_roots), 0);
    m.check(CVodeGetRootInfo(m.cvode, result.roots_found.data()), "GetRootInfo");
  }
  return result;
}

}  // namespace grainwave::analytic
