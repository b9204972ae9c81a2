// The one row of the panel that tells what the worker does: a bar with the step while a job runs,
// the outcome ("done", "cancelled", "failed: ...") when it ends. Cancel freezes the bar at once and
// says "cancelling" until the job has stopped (a cancelled job may still report its last steps).
// GL-free; the panel draws it in a row of fixed height, so nothing under it moves.
#pragma once

#include <string>
#include <string_view>

namespace hcut::view {

class JobStatus {
 public:
  // A job was submitted; `what` is shown until its first progress report.
  void started(std::string what);
  // The user cancelled the running job.
  void cancel_requested();
  // The job's outcome arrived ("done", "failed: ...").
  void finished(std::string outcome);
  // Once per frame: is the worker busy, and its current step and fraction.
  void update(bool busy, std::string_view step, double fraction);
  // A message that is not about a job ("wrote x.png"), shown while no job runs.
  void note(std::string text);

  bool running() const { return state_ != State::Idle; }
  bool can_cancel() const { return state_ == State::Running; }
  const std::string& text() const { return text_; }
  float fraction() const { return fraction_; }

 private:
  enum class State { Idle, Running, Cancelling };
  State state_ = State::Idle;
  std::string text_;
  float fraction_ = 0.0f;
};

}  // namespace hcut::view
