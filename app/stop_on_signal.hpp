// Ctrl-C (SIGINT), SIGTERM, a closed terminal (SIGHUP) and a closed pipe (SIGPIPE) as a stop
// request, for the commands that can stop cleanly (record, acquire): the one mechanism they share.
#pragma once

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <stop_token>
#include <string>
#include <thread>

namespace tl::app {

// Blocks SIGINT, SIGTERM and SIGHUP in every thread and waits for them on one thread of its own,
// so that no handler runs in the middle of a database write or a device call. SIGPIPE is sent
// to the thread that wrote, so it cannot wait there: its handler turns the first one into a
// SIGHUP for the waiter, and later ones are ignored (the writes fail with EPIPE instead of
// killing the recorder in the middle of a day, as `record … | head` used to). The first signal
// prints `notice` (if any) and requests a stop, which the command honours where it can (the
// point in progress is discarded, everything stored stays); a second one ends the program at
// once with status 130 — SQLite's journal keeps the database whole even then.
// Construct it before any other thread starts: threads inherit the blocked mask.
class StopOnSignal {
 public:
  // What a session does with the first signal; a command with a message of its own passes "".
  static constexpr const char* kSessionNotice =
      "stopping: the point in progress is discarded, every stored point stays (press Ctrl-C "
      "again to quit at once)";

  explicit StopOnSignal(std::string notice = kSessionNotice) : notice_(std::move(notice)) {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGHUP);   // the ssh session or terminal closed
    sigaddset(&set_, SIGUSR1);  // how the destructor wakes the waiter
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    // A signal that is ignored is discarded even while blocked (a background job of a script
    // starts with SIGINT ignored): a handler, never run, keeps it pending for sigwait.
    struct sigaction pending {};
    pending.sa_handler = [](int) {};
    sigemptyset(&pending.sa_mask);
    sigaction(SIGINT, &pending, &old_int_);
    sigaction(SIGTERM, &pending, &old_term_);
    sigaction(SIGHUP, &pending, &old_hup_);
    struct sigaction pipe {};
    pipe.sa_handler = [](int) {
      static volatile sig_atomic_t seen = 0;  // kill() is async-signal-safe; one stop is enough
      if (!seen) {
        seen = 1;
        kill(getpid(), SIGHUP);
      }
    };
    sigemptyset(&pipe.sa_mask);
    sigaction(SIGPIPE, &pipe, &old_pipe_);
    waiter_ = std::thread([this] {
      for (int n = 0;; ++n) {
        int sig = 0;
        if (sigwait(&set_, &sig) != 0) continue;
        if (sig == SIGUSR1) return;  // our own shutdown
        if (n > 0) std::_Exit(130);
        if (!notice_.empty()) std::fprintf(stderr, "\n%s\n", notice_.c_str());
        source_.request_stop();
      }
    });
  }
  ~StopOnSignal() {
    pthread_kill(waiter_.native_handle(), SIGUSR1);
    waiter_.join();
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGHUP, &old_hup_, nullptr);
    sigaction(SIGPIPE, &old_pipe_, nullptr);
    pthread_sigmask(SIG_UNBLOCK, &set_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  std::stop_token token() const { return source_.get_token(); }

 private:
  std::string notice_;
  sigset_t set_;
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_hup_ {};
  struct sigaction old_pipe_ {};
  std::stop_source source_;
  std::thread waiter_;
};

}  // namespace tl::app
