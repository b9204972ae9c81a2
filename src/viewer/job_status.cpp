#include "viewer/job_status.h"

#include <algorithm>

namespace hcut::view {

void JobStatus::started(std::string what) {
  state_ = State::Running;
  text_ = std::move(what);
  fraction_ = 0.0f;
}

void JobStatus::cancel_requested() {
  if (state_ != State::Running) return;
  state_ = State::Cancelling;
  text_ = "cancelling...";
}

void JobStatus::finished(std::string outcome) {
  if (state_ == State::Cancelling) return;  // the outcome of a cancelled job is not shown
  state_ = State::Idle;
  text_ = std::move(outcome);
  fraction_ = 0.0f;
}

void JobStatus::update(bool busy, std::string_view step, double fraction) {
  if (!busy) {
    if (state_ == State::Cancelling) {
      text_ = "cancelled";
      fraction_ = 0.0f;
    }
    state_ = State::Idle;
    return;
  }
  if (state_ != State::Running) return;  // cancelling: the bar stays where it was
  if (!step.empty()) text_ = step;
  fraction_ = static_cast<float>(std::clamp(fraction, 0.0, 1.0));
}

void JobStatus::note(std::string text) {
  if (state_ == State::Idle) text_ = std::move(text);
}

}  // namespace hcut::view
