// One task at a time on a thread of its own, beside the caller: the solver's time loop hands it a time
// directory to write (a copy of the state) and steps on while it is written, so a GPU run does not wait for
// the VTK compression and the disk. Starting a task first waits for the one before, so at most one copy of
// the state is in flight and time directories are written in order; what a task throws is rethrown in the
// caller's thread by the next start() or wait(), where the run's error handling sees it.
#pragma once
#include <exception>
#include <functional>
#include <thread>
#include "core/Stopwatch.H"

namespace sph {

class BackgroundTask {
public:
    BackgroundTask() = default;
    BackgroundTask(const BackgroundTask&) = delete;
    BackgroundTask& operator=(const BackgroundTask&) = delete;
    // Joins a task still running; its error, if any, is dropped (the caller is already leaving by another one).
    ~BackgroundTask() {
        if (worker_.joinable()) worker_.join();
    }

    void start(std::function<void()> task) {
        wait();
        worker_ = std::thread([this, task = std::move(task)] {
            const Stopwatch watch;
            try {
                task();
            } catch (...) {
                error_ = std::current_exception();
            }
            seconds_ += watch.seconds();
        });
    }

    // Returns when no task runs; rethrows the error of the task that ran last, once.
    void wait() {
        if (worker_.joinable()) worker_.join();
        if (error_) {
            const std::exception_ptr e = error_;
            error_ = nullptr;
            std::rethrow_exception(e);
        }
    }

    // Wall time the finished tasks took on their thread (read after wait()).
    double seconds() const { return seconds_; }

private:
    std::thread worker_;
    std::exception_ptr error_;
    double seconds_ = 0;   // written by the worker, read after the join that orders the two
};

} // namespace sph
