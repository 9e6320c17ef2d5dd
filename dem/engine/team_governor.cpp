#include "dem/engine/team_governor.hpp"

#include <algorithm>

namespace grainwave::dem {

int TeamGovernor::team(int requested) {
  requested = std::max(1, requested);
  if (!adaptive_ || requested == 1) {
    requested_ = current_ = requested;
    return requested;
  }
  if (requested != requested_) start(requested);
  return phase_ == Phase::trial ? trial_ : current_;
}

void TeamGovernor::start(int requested) {
  requested_ = current_ = requested;
  phase_ = Phase::run;
  run_left_ = kMinWindowSteps;  // the first steps start threads and fill caches
  gap_ = kFirstGap;
  try_down_ = true;
}

int TeamGovernor::trial_team() const {
  const int down = std::max(1, current_ / 2);
  const int up = std::min(requested_, 2 * current_);
  if (current_ == requested_) return down;
  if (current_ == 1) return up;
  return try_down_ ? down : up;
}

void TeamGovernor::record(double seconds, bool typical) {
  if (!adaptive_ || requested_ <= 1 || !typical) return;
  switch (phase_) {
    case Phase::run:
      if (--run_left_ <= 0) {
        phase_ = Phase::measure;
        window_steps_ = 0;
        window_seconds_ = 0.0;
      }
      return;
    case Phase::measure:
      ++window_steps_;
      window_seconds_ += seconds;
      if ((window_seconds_ >= kWindowSeconds && window_steps_ >= kMinWindowSteps) ||
          window_steps_ >= kMaxWindowSteps) {
        current_mean_ = window_seconds_ / window_steps_;
        measured_steps_ = window_steps_;
        trial_ = trial_team();
        phase_ = Phase::trial;
        window_steps_ = 0;
        window_seconds_ = 0.0;
        skip_next_ = true;
      }
      return;
    case Phase::trial:
      if (skip_next_) {
        skip_next_ = false;
        return;
      }
      ++window_steps_;
      window_seconds_ += seconds;
      if (window_steps_ >= measured_steps_) finish_trial();
      return;
  }
}

void TeamGovernor::finish_trial() {
  ++trials_;
  const double trial_mean = window_seconds_ / window_steps_;
  if (trial_mean < kKeepIfBelow * current_mean_) {
    current_ = trial_;
    ++moves_;
    gap_ = kFirstGap;
  } else {
    gap_ = std::min(2 * gap_, kLongestGap);
  }
  if (current_ != 1 && current_ != requested_) try_down_ = !try_down_;
  phase_ = Phase::run;
  run_left_ = gap_ * measured_steps_;
}

}  // namespace grainwave::dem
