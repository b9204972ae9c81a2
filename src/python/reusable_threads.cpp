#include "python/reusable_threads.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace hcut::python {
namespace {

struct ThreadPool {
  std::mutex mutex;
  std::condition_variable job_ready;
  std::deque<std::function<void()>> jobs;
  std::size_t waiting = 0;  // threads blocked in job_ready

  void work() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      while (jobs.empty()) {
        ++waiting;
        job_ready.wait(lock);
        --waiting;
      }
      std::function<void()> job = std::move(jobs.front());
      jobs.pop_front();
      lock.unlock();
      job();
      lock.lock();
    }
  }
};

// Never destroyed: kept threads are still waiting on it when the process exits.
ThreadPool& pool() {
  static ThreadPool* p = new ThreadPool;
  return *p;
}

}  // namespace

void run_on_reusable_thread(std::function<void()> job) {
  ThreadPool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  p.jobs.push_back(std::move(job));
  if (p.jobs.size() > p.waiting)
    std::thread([&p] { p.work(); }).detach();
  else
    p.job_ready.notify_one();
}

}  // namespace hcut::python
