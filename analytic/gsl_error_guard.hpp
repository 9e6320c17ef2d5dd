#pragma once
// GSL's default error handler aborts the process. While a guard is alive GSL errors are returned
// as status codes instead (the library checks them), and the previous handler is restored after.
// GSL keeps one process-wide handler: do not overlap guards from several threads.
#include <gsl/gsl_errno.h>

namespace grainwave::analytic {

class GslErrorGuard {
 public:
  GslErrorGuard() : previous_(gsl_set_error_handler_off()) {}
  ~GslErrorGuard() { gsl_set_error_handler(previous_); }
  GslErrorGuard(const GslErrorGuard&) = delete;
  GslErrorGuard& operator=(const GslErrorGuard&) = delete;

 private:
  gsl_error_handler_t* previous_;
};

}  // namespace grainwave::analytic
