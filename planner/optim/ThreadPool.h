#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace fp {

// Thrown by ThreadPool's constructor when the system will not start a thread; no thread is left running.
struct ThreadStartError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A fixed set of workers for data-parallel loops: parallelFor(n, f) runs f(0..n-1) and returns when all are
// done. Work is handed out by index, and results are written by index, so the outcome does not depend on the
// number of threads or their timing.
class ThreadPool {
public:
    explicit ThreadPool(int threads = 0);  // 0: one per core
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return int(workers_.size()) + 1; }  // the calling thread works too
    void parallelFor(size_t n, const std::function<void(size_t)>& body);

private:
    void workerLoop();
    void stopAndJoin();
    void drain(std::unique_lock<std::mutex>& lock);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(size_t)>* body_ = nullptr;
    size_t count_ = 0, next_ = 0, finished_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
};

} // namespace fp
