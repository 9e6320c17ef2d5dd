#include "dem/engine/thread_waiting.hpp"

#include <unistd.h>

#include <array>
#include <cstring>

namespace grainwave::dem {
namespace {

bool has_prefix(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

}  // namespace

// Runs from .preinit_array, before the C library's own initialisation: only the arguments the
// loader passes are used (getenv and setenv are not ready yet), and nothing is allocated.
void default_to_bounded_spinning(int, char** argv, char** envp) {
  if (argv == nullptr || envp == nullptr) return;
  constexpr std::size_t kMaxVariables = 4096;
  static std::array<char*, kMaxVariables + 2> environment{};
  std::size_t n = 0;
  for (char** e = envp; *e != nullptr; ++e, ++n) {
    if (has_prefix(*e, "OMP_WAIT_POLICY=") || has_prefix(*e, "GOMP_SPINCOUNT=")) return;
    if (n == kMaxVariables) return;
    environment[n] = *e;
  }
  static char bounded[] = "GOMP_SPINCOUNT=300";
  environment[n] = bounded;
  environment[n + 1] = nullptr;
  // libgomp reads its environment once, in its initializer: the program starts itself again with
  // the variable in place (the second start finds it and goes on). Without /proc the exec fails
  // and the run goes on, spinning.
  execve("/proc/self/exe", argv, environment.data());
}

}  // namespace grainwave::dem
