// The viewer's worker thread: loading, geodesics, cuts and parameterizations run here, off the GL
// thread. One job at a time; a newer request cancels the older one (its CancelToken is set, and a
// request still waiting is dropped). The GL thread polls take() once per frame: results cross over
// under a mutex as shared_ptr<const T>, so no GL call ever happens off the main thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "mesh/errors.h"
#include "mesh/progress.h"

namespace hcut::view {

// What the panel shows while a job runs: the current step and its fraction.
class JobProgress {
 public:
  void set(std::string_view step, double fraction);
  void clear();
  std::string step() const;
  double fraction() const { return fraction_.load(std::memory_order_relaxed); }

 private:
  mutable std::mutex mutex_;
  std::string step_;
  std::atomic<double> fraction_{0.0};
};

template <class T>
class Worker {
 public:
  // A job computes a T; it may hand over intermediate results with publish() (e.g. the geodesic
  // field before the cuts) and must poll progress (it throws hcut::Cancelled when asked to stop).
  using Publish = std::function<void(std::shared_ptr<const T>)>;
  using Job = std::function<std::shared_ptr<const T>(const Progress&, const Publish&)>;

  struct Outcome {
    uint64_t request = 0;            // the id submit() returned
    std::shared_ptr<const T> value;  // set when the job (or a stage of it) succeeded
    bool final = false;              // false for an intermediate publish()
    std::string error;               // set when the job threw (not for cancellation)
  };

  Worker() : thread_([this] { run(); }) {}
  ~Worker() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
      pending_.reset();
      if (running_token_) running_token_->cancel();
    }
    wake_.notify_all();
    thread_.join();
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Queues a job, cancelling the one running and dropping any one still waiting. Returns its id.
  uint64_t submit(Job job) {
    uint64_t id;
    {
      std::lock_guard lock(mutex_);
      id = ++latest_;
      pending_ = Pending{id, std::move(job)};
      if (running_token_) running_token_->cancel();
    }
    wake_.notify_all();
    return id;
  }

  // Cancels the running job and drops a waiting one (the Cancel button).
  void cancel() {
    std::lock_guard lock(mutex_);
    ++latest_;  // nothing submitted so far is current any more
    pending_.reset();
    if (running_token_) running_token_->cancel();
  }

  // The newest outcome of the newest request, if one arrived since the last call (GL thread).
  std::optional<Outcome> take() {
    std::lock_guard lock(mutex_);
    std::optional<Outcome> out = std::move(ready_);
    ready_.reset();
    return out;
  }

  // True while a job runs or waits.
  bool busy() const {
    std::lock_guard lock(mutex_);
    return pending_.has_value() || running_token_ != nullptr;
  }
  // Blocks until idle (headless mode and tests).
  void wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return !pending_ && !running_token_; });
  }
  const JobProgress& progress() const { return progress_; }

 private:
  struct Pending {
    uint64_t id;
    Job job;
  };

  // Stores an outcome if its request is still the newest one.
  void deliver(Outcome outcome) {
    std::lock_guard lock(mutex_);
    if (outcome.request != latest_) return;
    // An intermediate value never replaces a final one of the same request.
    if (ready_ && ready_->request == outcome.request && ready_->final && !outcome.final) return;
    ready_ = std::move(outcome);
  }

  void run() {
    for (;;) {
      Pending job;
      auto token = std::make_shared<CancelToken>();
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
        if (stopping_) return;
        job = std::move(*pending_);
        pending_.reset();
        running_token_ = token;
      }
      progress_.clear();
      Progress progress;
      progress.cancel = token.get();
      progress.callback = [this](std::string_view step, double fraction) { progress_.set(step, fraction); };
      const uint64_t id = job.id;
      Publish publish = [this, id](std::shared_ptr<const T> v) { deliver(Outcome{id, std::move(v), false, {}}); };
      try {
        std::shared_ptr<const T> value = job.job(progress, publish);
        deliver(Outcome{id, std::move(value), true, {}});
      } catch (const Cancelled&) {
        // A cancelled job is superseded or was stopped on purpose: nothing to hand over.
      } catch (const std::exception& e) {
        deliver(Outcome{id, nullptr, true, e.what()});
      } catch (...) {
        deliver(Outcome{id, nullptr, true, "unknown error"});
      }
      {
        std::lock_guard lock(mutex_);
        running_token_.reset();
      }
      progress_.clear();
      idle_.notify_all();
    }
  }

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Pending> pending_;
  std::shared_ptr<CancelToken> running_token_;
  std::optional<Outcome> ready_;
  uint64_t latest_ = 0;
  bool stopping_ = false;
  JobProgress progress_;
  std::thread thread_;  // last: starts after every other member is constructed
};

}  // namespace hcut::view
