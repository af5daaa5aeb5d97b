// A small job system: a fixed pool of worker threads and fork/join parallel_for. The calling
// thread always takes part, so a pool of 0 workers runs everything inline (deterministic and
// easy to debug) and nested parallel_for cannot deadlock. Skinning and shadows run on it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace penumbra {

class JobSystem {
public:
    // workers = number of extra threads; -1 picks hardware_concurrency() - 1.
    explicit JobSystem(int workers = -1);
    ~JobSystem();
    JobSystem(const JobSystem&) = delete;
    JobSystem& operator=(const JobSystem&) = delete;

    size_t worker_count() const { return threads_.size(); }
    // Workers plus the calling thread.
    size_t concurrency() const { return threads_.size() + 1; }

    // Calls fn(begin, end) over [0, count) in chunks of at least `grain`, returns when all ran.
    // Exceptions from fn are rethrown on the calling thread (the first one).
    void parallel_for(size_t count, size_t grain,
                      const std::function<void(size_t begin, size_t end)>& fn);

    // Runs every task once, in parallel, and waits.
    void run_all(const std::vector<std::function<void()>>& tasks);

private:
    struct Batch;
    void worker_loop();
    bool run_one(); // runs one queued task if any; false when the queue was empty
    void wait_for(Batch& batch);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable cv_;
    std::deque<std::function<void()>> queue_;
    bool stopping_ = false;
};

} // namespace penumbra
