// Cancelling run_pipeline itself through its CancelToken (issue 8 part 4): at random moments of a
// run, and from inside the progress callback at each step. The viewer's worker thread, which
// cancels the same way, is tested with its own Worker in test_cancellation.cpp. Both run under
// ThreadSanitizer (scripts/run-tsan.sh).
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <random>
#include <thread>

#include "cancellation_fixture.h"
#include "pipeline_checks.h"

namespace {

using namespace hcut;
using Clock = std::chrono::steady_clock;

using reliability::cancellation_mesh;
using reliability::cancellation_options;

// Cancelling at a random moment of one run: either hcut::Cancelled or a complete, verified result.
TEST(Cancellation, CancelAtRandomMomentsNeverYieldsAPartialResult) {
  const Mesh& m = cancellation_mesh();
  std::mt19937 rng(3);
  // Time one full run to spread the cancel moments over it.
  const auto t0 = Clock::now();
  (void)run_pipeline(m, cancellation_options(0));
  const double full_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  std::uniform_real_distribution<double> when(0.0, 1.2 * full_us);
  int cancelled = 0, completed = 0;
  for (int i = 0; i < 40; ++i) {
    CancelToken token;
    Progress p;
    p.cancel = &token;
    std::optional<PipelineResult> r;
    bool was_cancelled = false;
    std::thread t([&] {
      try {
        r = run_pipeline(m, cancellation_options(i * 7 % static_cast<int>(m.n_vertices())), p);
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
      EXPECT_EQ(hcut::reliability::check_result(*r, cancellation_options(i * 7 % static_cast<int>(m.n_vertices()))),
                "");
    }
  }
  std::printf("[cancellation] random moments: %d cancelled, %d completed\n", cancelled, completed);
  EXPECT_EQ(cancelled + completed, 40);
  // The moments are spread over 1.2 runs, so most fall inside one: cancels that never landed (a
  // token nobody polls) would leave every run completed.
  EXPECT_GE(cancelled, 10) << "cancels issued during a run must stop it";
}

// A cancel requested from inside the progress callback (as a UI might) stops the run at every step.
TEST(Cancellation, CancelFromTheProgressCallbackAtEachStep) {
  const Mesh& m = cancellation_mesh();
  std::vector<std::string> steps;
  {
    Progress p;
    p.callback = [&](std::string_view step, double) {
      if (steps.empty() || steps.back() != step) steps.emplace_back(step);
    };
    (void)run_pipeline(m, cancellation_options(1), p);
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
    EXPECT_THROW((void)run_pipeline(m, cancellation_options(1), p), Cancelled) << "cancel at step '" << at << "'";
  }
}

}  // namespace
