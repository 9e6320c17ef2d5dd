#pragma once
// How many of the threads a simulation may use its steps actually use: chosen by measuring.
//
// On an idle machine the whole team is fastest. When another process keeps a core busy, the
// operating system takes one of the team's threads off its core for a time slice at a time, and
// the step's barriers wait for it: a 2-thread engine run went at 0.86–0.90× of its 1-thread speed
// even with bounded spinning (dem/engine/thread_waiting.hpp, bench/busy_machine.sh). So, now and
// then, a trial window of steps runs with a smaller (or, after a move down, a larger) team, and the
// team whose steps were clearly faster is kept. The team size never changes a result, only the
// speed (Simulation::set_threads), so this is safe to do at any step.
//
// The windows are long enough to span several of the scheduler's time slices (at least
// kWindowSeconds and kMinWindowSteps), and trials become rarer while they keep losing, so on an
// idle machine they cost well under 1 % of the steps.
namespace grainwave::dem {

class TeamGovernor {
 public:
  static constexpr double kWindowSeconds = 0.02;  // a few CFS time slices (3–4 ms each)
  static constexpr int kMinWindowSteps = 8;
  static constexpr int kMaxWindowSteps = 512;
  // A trial team is kept only when its steps took at most this fraction of the current team's:
  // the window means scatter by a few % between two windows of one team on a busy machine.
  static constexpr double kKeepIfBelow = 0.95;
  // Steps at the current team between trials, in windows: from kFirstGap, doubled after every
  // trial that loses, up to kLongestGap (a busy neighbour may go away, or come).
  static constexpr int kFirstGap = 8;
  static constexpr int kLongestGap = 128;

  // Off: every step uses the team asked for.
  void set_adaptive(bool on) { adaptive_ = on; }
  bool adaptive() const { return adaptive_; }

  // The team for the next step: at most `requested` threads (at least 1).
  int team(int requested);
  // After the step that team() was asked for: the wall time of its parallel part. `typical`:
  // false for steps that do extra work (time-step re-estimates), which are left out of the
  // windows' means.
  void record(double seconds, bool typical);

  // The team the last team() call gave (0 before any).
  int current() const { return current_; }
  // Trials run so far, and how many of them moved the team.
  long trials() const { return trials_; }
  long moves() const { return moves_; }

 private:
  enum class Phase { run, measure, trial };
  void start(int requested);
  int trial_team() const;
  void finish_trial();

  bool adaptive_ = true;
  int requested_ = 0;
  int current_ = 0;       // the team kept
  int trial_ = 0;         // the team of the trial window
  bool try_down_ = true;  // which way the next trial goes where both are possible
  Phase phase_ = Phase::run;
  int run_left_ = 0;  // typical steps of the run phase still to go
  int gap_ = kFirstGap;
  int window_steps_ = 0;  // typical steps in the window so far
  double window_seconds_ = 0.0;
  int measured_steps_ = 0;  // the current team's window, for the trial to match
  double current_mean_ = 0.0;
  bool skip_next_ = false;  // the first step of a trial (threads waking, caches moving)
  long trials_ = 0;
  long moves_ = 0;
};

}  // namespace grainwave::dem
