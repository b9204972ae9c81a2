// Worker-style cancellation (issue 8 part 4; the viewer's worker does the same): one background
// thread runs run_pipeline for the newest request, a new request cancels the running one through
// its CancelToken. A thousand rapid requests must end with no deadlock, every request either
// completed, cancelled (hcut::Cancelled, never a partial result) or superseded before it started,
// and the last request's result complete, verified and equal to a fresh run from the same source.
// Run under ThreadSanitizer by scripts/run-tsan.sh.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "mesh/genus_surface.h"
#include "pipeline_checks.h"

namespace {

using namespace hcut;
using Clock = std::chrono::steady_clock;

const Mesh& test_mesh() {
  static const Mesh m = [] {
    GenusSurfaceOptions g;
    g.genus = 2;
    g.resolution = 10;
    g.improvement_rounds = 2;
    return make_genus_surface(g).mesh;
  }();
  return m;
}

PipelineOptions options_for(int source) {
  PipelineOptions o;
  o.source = source;
  o.run_gu2002 = o.run_crossing = true;
  o.param_square = true;
  return o;
}

class PipelineWorker {
 public:
  explicit PipelineWorker(const Mesh& mesh) : mesh_(mesh), thread_([this] { loop(); }) {}
  ~PipelineWorker() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
      if (running_token_) running_token_->cancel();
    }
    cv_.notify_all();
    thread_.join();
  }

  void submit(int id, const PipelineOptions& o) {
    std::lock_guard<std::mutex> lock(mu_);
    if (pending_) ++superseded_;
    pending_ = Request{id, o};
    if (running_token_) running_token_->cancel();
    cv_.notify_all();
  }

  // Waits until no request is pending or running; false on timeout (a deadlock or a hang).
  bool wait_idle(std::chrono::seconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    return idle_cv_.wait_for(lock, timeout, [&] { return !pending_ && !running_; });
  }

  struct Stats {
    int completed = 0, cancelled = 0, superseded = 0, failed = 0;
    int last_id = -1;
    std::optional<Result> last;
    std::string failure;
  };
  Stats stats() {
    std::lock_guard<std::mutex> lock(mu_);
    return Stats{completed_, cancelled_, superseded_, failed_, last_id_, last_, failure_};
  }

 private:
  struct Request {
    int id;
    PipelineOptions options;
  };

  void loop() {
    std::unique_lock<std::mutex> lock(mu_);
    while (true) {
      cv_.wait(lock, [&] { return stop_ || pending_; });
      if (stop_) return;
      const Request req = *pending_;
      pending_.reset();
      auto token = std::make_shared<CancelToken>();
      running_token_ = token;
      running_ = true;
      lock.unlock();
      std::optional<Result> result;
      bool cancelled = false;
      std::string failure;
      try {
        Progress p;
        p.cancel = token.get();
        p.callback = [](std::string_view, double) {};
        result = run_pipeline(mesh_, req.options, p);
      } catch (const Cancelled&) {
        cancelled = true;
      } catch (const std::exception& e) {
        failure = e.what();
      }
      lock.lock();
      running_ = false;
      running_token_.reset();
      if (cancelled) {
        ++cancelled_;
      } else if (!failure.empty()) {
        ++failed_, failure_ = failure;
      } else {
        ++completed_;
        last_id_ = req.id;
        last_ = std::move(result);
      }
      if (!pending_) idle_cv_.notify_all();
    }
  }

  const Mesh& mesh_;
  std::mutex mu_;
  std::condition_variable cv_, idle_cv_;
  std::optional<Request> pending_;
  std::shared_ptr<CancelToken> running_token_;
  bool running_ = false, stop_ = false;
  int completed_ = 0, cancelled_ = 0, superseded_ = 0, failed_ = 0, last_id_ = -1;
  std::optional<Result> last_;
  std::string failure_;
  std::thread thread_;  // last: started after every other member is ready
};

TEST(Cancellation, AThousandRapidRequestsEndWithTheLastOnesVerifiedResult) {
  const Mesh& m = test_mesh();
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.n_vertices()) - 1);
  std::uniform_int_distribution<int> pause_us(0, 300);
  constexpr int kRequests = 1000;
  int last_source = 0;
  {
    PipelineWorker worker(m);
    for (int i = 0; i < kRequests; ++i) {
      last_source = pick(rng);
      worker.submit(i, options_for(last_source));
      // Mostly rapid-fire, now and then long enough for a run to finish.
      std::this_thread::sleep_for(std::chrono::microseconds(i % 97 == 0 ? 20000 : pause_us(rng)));
    }
    ASSERT_TRUE(worker.wait_idle(std::chrono::seconds(300))) << "the worker did not become idle: deadlock or hang";
    const auto s = worker.stats();
    std::printf("[cancellation] %d requests: %d completed, %d cancelled while running, %d superseded before "
                "starting, %d failed\n",
                kRequests, s.completed, s.cancelled, s.superseded, s.failed);
    EXPECT_EQ(s.failed, 0) << s.failure;
    EXPECT_EQ(s.completed + s.cancelled + s.superseded, kRequests);
    ASSERT_EQ(s.last_id, kRequests - 1) << "the last request's result must be the one kept";
    ASSERT_TRUE(s.last.has_value());
    const PipelineOptions o = options_for(last_source);
    EXPECT_EQ(hcut::reliability::check_result(*s.last, o), "");
    const Result fresh = run_pipeline(m, o);
    EXPECT_EQ(fresh.crossing->cut.in_cut, s.last->crossing->cut.in_cut) << "same request, same result";
    EXPECT_EQ(fresh.gu2002->cut.in_cut, s.last->gu2002->cut.in_cut);
    EXPECT_EQ(fresh.crossing->square->uv, s.last->crossing->square->uv);
  }  // the worker's destructor joins: a hang here is a failure by the ctest timeout
}

// Cancelling at a random moment of one run: either hcut::Cancelled or a complete, verified result.
TEST(Cancellation, CancelAtRandomMomentsNeverYieldsAPartialResult) {
  const Mesh& m = test_mesh();
  std::mt19937 rng(3);
  // Time one full run to spread the cancel moments over it.
  const auto t0 = Clock::now();
  (void)run_pipeline(m, options_for(0));
  const double full_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  std::uniform_real_distribution<double> when(0.0, 1.2 * full_us);
  int cancelled = 0, completed = 0;
  for (int i = 0; i < 40; ++i) {
    CancelToken token;
    Progress p;
    p.cancel = &token;
    std::optional<Result> r;
    bool was_cancelled = false;
    std::thread t([&] {
      try {
        r = run_pipeline(m, options_for(i * 7 % static_cast<int>(m.n_vertices())), p);
      } catch (const Cancelled&) {
        was_cancelled = true;
      }
    });
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(when(rng))));
    token.cancel();
    t.join();
    if (was_cancelled) {
      ++cancelled;
      EXPECT_FALSE(r.has_value());
    } else {
      ++completed;
      ASSERT_TRUE(r.has_value());
      EXPECT_EQ(hcut::reliability::check_result(*r, options_for(i * 7 % static_cast<int>(m.n_vertices()))), "");
    }
  }
  std::printf("[cancellation] random moments: %d cancelled, %d completed\n", cancelled, completed);
  EXPECT_EQ(cancelled + completed, 40);
}

// A cancel requested from inside the progress callback (as a UI might) stops the run at every step.
TEST(Cancellation, CancelFromTheProgressCallbackAtEachStep) {
  const Mesh& m = test_mesh();
  std::vector<std::string> steps;
  {
    Progress p;
    p.callback = [&](std::string_view step, double) {
      if (steps.empty() || steps.back() != step) steps.emplace_back(step);
    };
    (void)run_pipeline(m, options_for(1), p);
  }
  ASSERT_GE(steps.size(), 3u);
  for (const std::string& at : steps) {
    if (at == "done") continue;
    CancelToken token;
    Progress p;
    p.cancel = &token;
    p.callback = [&](std::string_view step, double) {
      if (step == at) token.cancel();
    };
    EXPECT_THROW((void)run_pipeline(m, options_for(1), p), Cancelled) << "cancel at step '" << at << "'";
  }
}

}  // namespace
