#include "mdesc/eval/jobs.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace mdesc::eval {

void run_ordered(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& work,
                 const std::function<bool(std::size_t)>& emit,
                 const std::function<void(std::size_t)>& progress) {
  const std::size_t threads = std::min<std::size_t>(jobs, count);
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      work(i);
      const bool go_on = !emit || emit(i);
      if (progress) progress(i + 1);
      if (!go_on) return;
    }
    return;
  }
  std::mutex m;
  std::condition_variable cv;
  std::vector<char> done(count, 0);
  std::size_t next = 0, finished = 0;
  bool stop = false;
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < threads; ++j)
    pool.emplace_back([&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard lock(m);
          if (stop || next == count) return;
          i = next++;
        }
        work(i);
        {
          std::lock_guard lock(m);
          done[i] = 1;
          ++finished;
        }
        cv.notify_all();
      }
    });
  for (std::size_t emitted = 0, shown = 0; emitted < count && !stop;) {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return finished > shown || done[emitted]; });
    const std::size_t now = finished;
    std::size_t ready = emitted;
    while (ready < count && done[ready]) ++ready;
    lock.unlock();
    for (; emitted < ready && !stop; ++emitted)
      if (emit && !emit(emitted)) {
        std::lock_guard stopping(m);
        stop = true;
      }
    if (progress && now > shown && !stop) progress(shown = now);
  }
  for (auto& t : pool) t.join();
}

}  // namespace mdesc::eval
