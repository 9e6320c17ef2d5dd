#pragma once
// How idle OpenMP threads wait: bounded spinning (GOMP_SPINCOUNT=300, then sleep) by default.
// libgomp's default spins ~300 000 times at every barrier, and on a busy machine a spinning thread
// holds its core until its time slice ends: with one other process keeping a core busy, a
// 2-thread engine run went at 0.54× its 1-thread speed (bench/busy_machine.sh, 4 500 spheres).
// Measured there (2 cores, 2 threads over 1 thread, median of 5 interleaved rounds): busy —
// spin 300 000: 0.54, passive: 0.95, 300: 0.86–0.90, 100: 0.89, 30: 0.94; idle — 300 000: 1.44,
// 300: 1.36–1.38, 100: 1.14, passive: 1.09–1.14. 300 more than halves the busy loss and costs
// the idle case ~5 %, where passive waiting costs ~20 %. A user's own
// OMP_WAIT_POLICY or GOMP_SPINCOUNT wins.
//
// libgomp reads its environment in its own initializer, before main() and before any C++
// constructor of the executable, so the default is set from the executable's .preinit_array,
// which the dynamic loader runs before every shared library's initializer — before the C
// library's too, so the default cannot be set with setenv: the program re-executes itself with
// the variable added to its environment. Every executable that runs the engine puts
// GRAINWAVE_BOUNDED_THREAD_SPINNING() at namespace scope in its main file.
namespace grainwave::dem {

// Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is in envp: starts the program again (execve of
// /proc/self/exe, the same arguments) with GOMP_SPINCOUNT=300 added to envp.
void default_to_bounded_spinning(int argc, char** argv, char** envp);

}  // namespace grainwave::dem

#define GRAINWAVE_BOUNDED_THREAD_SPINNING()                                                   \
  [[gnu::section(".preinit_array"),                                                           \
    gnu::used]] static void (*const grainwave_bounded_thread_spinning)(int, char**, char**) = \
      &::grainwave::dem::default_to_bounded_spinning
