// The viewer's worker thread (src/viewer/worker.h) running the viewer's own job (src/viewer/job.h:
// field, then the pipeline, then the scene) under cancellation (issue 8 part 4, issue 19):
// - a cancel issued while a job is known to be running (it has reported a step, and waits in its
//   progress callback until the cancel is issued) ends that job as cancelled, promptly, at every
//   step, and hands nothing over;
// - a newer request cancels the running one, and its own result is the one handed over;
// - a thousand rapid requests end with no deadlock, cancels landing on the superseded jobs, and the
//   last request's result complete, verified and equal to the same job run once without the worker.
// Run under ThreadSanitizer by scripts/run-tsan.sh.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cancellation_fixture.h"
#include "pipeline_checks.h"
#include "viewer/job.h"
#include "viewer/worker.h"

namespace {

using namespace hcut;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using view::ComputeRequest;
using view::SceneData;
using view::SceneWorker;

// The viewer's model of the cancellation mesh, built once (as the viewer builds it after loading).
const std::shared_ptr<const view::ModelData>& model() {
  static const auto m = view::make_model_data("genus-2 surface", reliability::cancellation_mesh(), {});
  return m;
}

ComputeRequest request_for(int source) {
  ComputeRequest r;
  r.model = model();
  r.source = source;
  r.param_square = true;
  r.param_circle = false;
  return r;
}

// How each job the worker started ended (the Worker hands over only the newest outcome).
struct JobLog {
  std::atomic<int> started{0}, completed{0}, cancelled{0}, failed{0};
  std::mutex mutex;
  std::string failure;
};

// The viewer's compute job, counted; `observe` (optional) sees each progress report after the
// worker's own progress display has.
SceneWorker::Job logged_job(std::shared_ptr<JobLog> log, ComputeRequest request,
                            std::function<void(std::string_view)> observe = {}) {
  return [log, job = view::make_compute_job(std::move(request)), observe](const Progress& progress,
                                                                          const SceneWorker::Publish& publish) {
    ++log->started;
    Progress observed = progress;
    if (observe)
      observed.callback = [&progress, &observe](std::string_view step, double fraction) {
        progress.report(step, fraction);
        observe(step);
      };
    try {
      auto scene = job(observed, publish);
      ++log->completed;
      return scene;
    } catch (const Cancelled&) {
      ++log->cancelled;
      throw;
    } catch (const std::exception& e) {
      ++log->failed;
      std::lock_guard lock(log->mutex);
      log->failure = e.what();
      throw;
    }
  };
}

// Holds a job inside its progress callback when it reports step `at`, until release(): the test
// thread then knows the job is running at that step when it cancels.
class StepGate {
 public:
  explicit StepGate(std::string at) : at_(std::move(at)) {}
  void on_step(std::string_view step) {
    if (step != at_) return;
    std::unique_lock lock(mutex_);
    if (reached_) return;  // a step reported several times holds the job once
    reached_ = true;
    cv_.notify_all();
    cv_.wait(lock, [this] { return released_; });
  }
  bool wait_reached(std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [this] { return reached_; });
  }
  void release() {
    std::lock_guard lock(mutex_);
    released_ = true;
    cv_.notify_all();
  }

 private:
  std::string at_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool reached_ = false, released_ = false;
};

// The steps one full job reports, in order, and its wall time.
struct FullRun {
  std::vector<std::string> steps;
  double seconds = 0;
  std::shared_ptr<const SceneData> scene;
};
FullRun full_run(int source) {
  FullRun run;
  std::mutex steps_mutex;
  auto log = std::make_shared<JobLog>();
  SceneWorker worker;
  const auto t0 = Clock::now();
  const uint64_t id = worker.submit(logged_job(log, request_for(source), [&](std::string_view step) {
    std::lock_guard lock(steps_mutex);
    if (run.steps.empty() || run.steps.back() != step) run.steps.emplace_back(step);
  }));
  worker.wait_idle();
  run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  auto out = worker.take();
  EXPECT_EQ(log->completed.load(), 1) << log->failure;
  if (out && out->request == id && out->final) run.scene = out->value;
  return run;
}

TEST(Cancellation, ACancelWhileAJobRunsEndsItCancelledAtEveryStep) {
  const FullRun full = full_run(3);
  ASSERT_TRUE(full.scene && full.scene->result) << "the job did not complete without a cancel";
  ASSERT_GE(full.steps.size(), 4u);
  int tried = 0;
  for (const std::string& at : full.steps) {
    // The job's last report comes after its last poll: a cancel there has nothing left to stop.
    if (at == "done" || at == "preparing view") continue;
    ++tried;
    auto log = std::make_shared<JobLog>();
    StepGate gate(at);
    SceneWorker worker;
    worker.submit(logged_job(log, request_for(3), [&gate](std::string_view step) { gate.on_step(step); }));
    ASSERT_TRUE(gate.wait_reached(120s)) << "the job never reported step '" << at << "'";
    // What the panel shows: the worker's progress is at that step while the job runs.
    EXPECT_EQ(worker.progress().step(), at);
    EXPECT_TRUE(worker.busy());
    worker.cancel();
    const auto t0 = Clock::now();
    gate.release();
    worker.wait_idle();
    const double took = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_EQ(log->cancelled.load(), 1) << "a cancel at step '" << at << "' did not stop the job";
    EXPECT_EQ(log->completed.load(), 0) << "cancel at step '" << at << "'";
    EXPECT_EQ(log->failed.load(), 0) << log->failure;
    // Promptly: at the next poll, not at the end of the run.
    EXPECT_LT(took, 0.5 * full.seconds + 0.2)
        << "cancel at step '" << at << "' took " << took << " s (a whole job " << full.seconds << " s)";
    // No final result of the cancelled request is handed over (the field it published before the
    // cancel, an intermediate outcome, may be).
    const auto out = worker.take();
    EXPECT_TRUE(!out || !out->final) << "cancel at step '" << at << "'";
    EXPECT_FALSE(worker.busy());
  }
  EXPECT_GE(tried, 3);
}

TEST(Cancellation, ANewRequestCancelsTheRunningOneAndIsTheOneHandedOver) {
  auto log = std::make_shared<JobLog>();
  StepGate gate("edge classes");
  SceneWorker worker;
  worker.submit(logged_job(log, request_for(5), [&gate](std::string_view step) { gate.on_step(step); }));
  ASSERT_TRUE(gate.wait_reached(120s)) << "the first job never reached the pipeline's edge classes step";
  const uint64_t newer = worker.submit(logged_job(log, request_for(11)));
  gate.release();
  worker.wait_idle();
  EXPECT_EQ(log->started.load(), 2);
  EXPECT_EQ(log->cancelled.load(), 1) << "the running job was not cancelled by the newer request";
  EXPECT_EQ(log->completed.load(), 1) << log->failure;
  const auto out = worker.take();
  ASSERT_TRUE(out);
  EXPECT_EQ(out->request, newer);
  EXPECT_TRUE(out->final);
  ASSERT_TRUE(out->value && out->value->result) << out->error;
  EXPECT_EQ(out->value->result->input_vertex[out->value->result->source], 11);
  EXPECT_EQ(reliability::check_result(*out->value->result, reliability::cancellation_options(11)), "");
}

TEST(Cancellation, AThousandRapidRequestsEndWithTheLastOnesVerifiedResult) {
  const Mesh& m = reliability::cancellation_mesh();
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.n_vertices()) - 1);
  std::uniform_int_distribution<int> pause_us(0, 300);
  constexpr int kRequests = 1000;
  constexpr int kLongPause = 97;  // every 97th request waits long enough for a job to get going
  auto log = std::make_shared<JobLog>();
  int last_source = 0;
  uint64_t last_id = 0;
  std::shared_ptr<const SceneData> last;
  {
    SceneWorker worker;
    for (int i = 0; i < kRequests; ++i) {
      last_source = pick(rng);
      last_id = worker.submit(logged_job(log, request_for(last_source)));
      (void)worker.take();  // the GL thread polls while requests keep coming
      std::this_thread::sleep_for(std::chrono::microseconds(i % kLongPause == 0 ? 20000 : pause_us(rng)));
    }
    worker.wait_idle();  // a deadlock or a hang here fails by the ctest timeout
    const auto out = worker.take();
    ASSERT_TRUE(out);
    EXPECT_EQ(out->request, last_id) << "the last request's outcome must be the one handed over";
    EXPECT_TRUE(out->final);
    ASSERT_TRUE(out->value && out->value->result) << out->error;
    last = out->value;
    EXPECT_FALSE(worker.take()) << "nothing after the last one";
  }
  const int started = log->started, completed = log->completed, cancelled = log->cancelled;
  std::printf(
      "[cancellation] %d requests: %d started, %d completed, %d cancelled while running, %d dropped "
      "before starting, %d failed\n",
      kRequests, started, completed, cancelled, kRequests - started, log->failed.load());
  EXPECT_EQ(log->failed.load(), 0) << log->failure;
  EXPECT_EQ(completed + cancelled, started) << "every job that started ended, completed or cancelled";
  // A job completes only when no newer request came while it ran: after a long pause, or the last.
  // If cancels did not land, every started job would complete and none would be cancelled.
  EXPECT_LE(completed, kRequests / kLongPause + 2);
  EXPECT_GE(cancelled, 1);
  EXPECT_EQ(reliability::check_result(*last->result, reliability::cancellation_options(last_source)), "");
  // The same job run once on this thread, with nothing to cancel it: the same result.
  const auto fresh = view::run_compute(request_for(last_source), Progress{}, [](std::shared_ptr<const SceneData>) {});
  ASSERT_TRUE(fresh && fresh->result);
  EXPECT_EQ(fresh->result->crossing->cut.in_cut, last->result->crossing->cut.in_cut) << "same request, same result";
  EXPECT_EQ(fresh->result->gu2002->cut.in_cut, last->result->gu2002->cut.in_cut);
  EXPECT_EQ(fresh->result->crossing->square->uv, last->result->crossing->square->uv);
}

}  // namespace
