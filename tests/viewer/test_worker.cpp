// The worker: a thousand rapid requests end with the last one's result, no deadlock; cancellation
// stops a running job promptly; errors and intermediate results are handed over.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "viewer/worker.h"

using namespace hcut::view;
using namespace std::chrono_literals;

namespace {
struct Value {
  int id;
  int stage;
};

// A job that runs `steps` polls of its cancel token, `step` apart, then returns its id.
Worker<Value>::Job counting_job(int id, int steps, std::chrono::microseconds step,
                                std::atomic<int>* started = nullptr) {
  return [=](const hcut::Progress& progress, const Worker<Value>::Publish& publish) {
    if (started) ++*started;
    publish(std::make_shared<const Value>(Value{id, 0}));
    for (int i = 0; i < steps; ++i) {
      progress.poll();
      progress.report("counting", double(i) / steps);
      std::this_thread::sleep_for(step);
    }
    return std::make_shared<const Value>(Value{id, 1});
  };
}
}  // namespace

TEST(Worker, ThousandRapidRequestsEndWithTheLastResult) {
  Worker<Value> worker;
  std::atomic<int> started{0};
  uint64_t last = 0;
  int taken = 0;
  for (int i = 0; i < 1000; ++i) {
    last = worker.submit(counting_job(i, 50, 20us, &started));
    if (auto o = worker.take()) ++taken;  // the GL thread polls while requests keep coming
  }
  worker.wait_idle();
  auto out = worker.take();
  ASSERT_TRUE(out);
  EXPECT_EQ(out->request, last);
  ASSERT_TRUE(out->value);
  EXPECT_EQ(out->value->id, 999);
  EXPECT_EQ(out->value->stage, 1);
  EXPECT_TRUE(out->final);
  EXPECT_FALSE(worker.take());  // nothing after the last one
  EXPECT_FALSE(worker.busy());
  // Superseded requests were dropped before starting or cancelled early: far fewer than 1000 ran.
  EXPECT_LT(started.load(), 1000);
}

TEST(Worker, CancelStopsARunningJobPromptly) {
  Worker<Value> worker;
  std::atomic<int> started{0};
  worker.submit(counting_job(1, 100000, 100us, &started));  // ~10 s if not cancelled
  while (started.load() == 0) std::this_thread::sleep_for(1ms);
  std::this_thread::sleep_for(5ms);
  EXPECT_TRUE(worker.busy());
  const auto t0 = std::chrono::steady_clock::now();
  worker.cancel();
  worker.wait_idle();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 500ms);
  // No final result of a cancelled request is handed over (an intermediate one published before
  // the cancel may still be waiting: it was valid when it was made).
  auto o = worker.take();
  EXPECT_TRUE(!o || !o->final);
}

TEST(Worker, IntermediateThenFinal) {
  Worker<Value> worker;
  const uint64_t id = worker.submit([](const hcut::Progress&, const Worker<Value>::Publish& publish) {
    publish(std::make_shared<const Value>(Value{5, 0}));
    std::this_thread::sleep_for(50ms);
    return std::make_shared<const Value>(Value{5, 1});
  });
  // The intermediate value shows up while the job still runs.
  std::optional<Worker<Value>::Outcome> first;
  for (int i = 0; i < 200 && !first; ++i) {
    first = worker.take();
    if (!first) std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(first);
  EXPECT_EQ(first->request, id);
  EXPECT_FALSE(first->final);
  EXPECT_EQ(first->value->stage, 0);
  worker.wait_idle();
  auto second = worker.take();
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->final);
  EXPECT_EQ(second->value->stage, 1);
}

TEST(Worker, ErrorsAreHandedOverWithTheirMessage) {
  Worker<Value> worker;
  worker.submit([](const hcut::Progress&, const Worker<Value>::Publish&) -> std::shared_ptr<const Value> {
    throw hcut::InputError("bad.off: truncated file");
  });
  worker.wait_idle();
  auto out = worker.take();
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->value);
  EXPECT_EQ(out->error, "bad.off: truncated file");
}

TEST(Worker, ProgressIsVisibleWhileRunning) {
  Worker<Value> worker;
  std::atomic<bool> release{false};
  worker.submit([&](const hcut::Progress& p, const Worker<Value>::Publish&) {
    p.report("geodesic", 0.25);
    while (!release.load()) {
      p.poll();
      std::this_thread::sleep_for(1ms);
    }
    return std::make_shared<const Value>(Value{0, 1});
  });
  std::string step;
  for (int i = 0; i < 500 && step.empty(); ++i) {
    step = worker.progress().step();
    if (step.empty()) std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(step, "geodesic");
  EXPECT_DOUBLE_EQ(worker.progress().fraction(), 0.25);
  release = true;
  worker.wait_idle();
}

TEST(Worker, DestroyingWhileBusyDoesNotHang) {
  const auto t0 = std::chrono::steady_clock::now();
  {
    Worker<Value> worker;
    worker.submit(counting_job(1, 1000000, 100us));
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);
}
