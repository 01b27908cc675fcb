// For a test that runs many calls which must each return quickly (the fuzz test of the readers): when
// one runs past its limit or crashes the process, what it was working on goes to stderr before the
// process dies, so a hang or a crash names the input that caused it instead of only failing the run.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace sphtest {

class Watchdog {
public:
    // A call running longer than `limit` aborts the process. Installs handlers for the crash signals
    // (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) that print the current work and then die as before.
    explicit Watchdog(std::chrono::milliseconds limit);
    ~Watchdog();  // restores the signal handlers
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    void begin(const std::string& work);  // before each call, with what it works on
    void end();                           // after it returns (or throws)

private:
    void watch();
    const std::chrono::milliseconds limit_;
    // The current call's deadline in steady_clock ticks, 0 between calls: an atomic, so that begin and
    // end never wait for the watching thread (which looks ten times a second).
    std::atomic<std::chrono::steady_clock::rep> deadline_{0};
    std::mutex mutex_;
    std::condition_variable quitting_;
    bool quit_ = false;
    std::thread thread_;
};

} // namespace sphtest
