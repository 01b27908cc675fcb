#include "Watchdog.H"
#include <unistd.h>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>

namespace sphtest {

namespace {

// What the current call works on, in a fixed buffer: a signal handler may only write(2) what is there.
char currentWork[2048];
constexpr int crashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
struct sigaction previous[std::size(crashSignals)];

void say(const char* text) {
    if (::write(STDERR_FILENO, text, std::strlen(text)) < 0) return;  // nothing else can be done in a handler
}

void onCrash(int signal) {
    say("\n*** Watchdog: signal while working on: ");
    say(currentWork);
    say("\n");
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

} // namespace

Watchdog::Watchdog(std::chrono::milliseconds limit) : limit_(limit) {
    std::strcpy(currentWork, "(between calls)");
    struct sigaction action {};
    action.sa_handler = onCrash;
    for (std::size_t k = 0; k < std::size(crashSignals); ++k) sigaction(crashSignals[k], &action, &previous[k]);
    thread_ = std::thread([this] { watch(); });
}

Watchdog::~Watchdog() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    quitting_.notify_one();
    thread_.join();
    for (std::size_t k = 0; k < std::size(crashSignals); ++k) sigaction(crashSignals[k], &previous[k], nullptr);
}

void Watchdog::begin(const std::string& work) {
    const std::size_t size = std::min(work.size(), sizeof currentWork - 1);
    std::memcpy(currentWork, work.data(), size);
    currentWork[size] = '\0';
    deadline_ = (std::chrono::steady_clock::now() + limit_).time_since_epoch().count();
}

void Watchdog::end() { deadline_ = 0; }

void Watchdog::watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!quitting_.wait_for(lock, std::chrono::milliseconds(100), [this] { return quit_; })) {
        const auto deadline = deadline_.load();
        if (deadline != 0 && std::chrono::steady_clock::now().time_since_epoch().count() > deadline) {
            std::fprintf(stderr, "\n*** Watchdog: still running after %lld ms: %s\n",
                         static_cast<long long>(limit_.count()), currentWork);
            std::signal(SIGABRT, SIG_DFL);
            std::abort();
        }
    }
}

} // namespace sphtest
