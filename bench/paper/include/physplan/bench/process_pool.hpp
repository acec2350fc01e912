// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Runs pieces of work in child processes, a few at a time, so that one that faults (an ODE
/// assertion's abort, a signal, an uncaught exception, running out of memory) ends only its own
/// process. The parent forks each child from a single thread and is the only process that
/// writes results; a child sends back one message through a pipe and exits. Its stderr goes
/// through another pipe, whose last lines are kept to say why it died.
///
/// While a pool lives, SIGINT, SIGTERM and SIGCHLD are blocked in the calling thread and read
/// from a signalfd: Ctrl-C stops the runner between two of its steps, never in the middle of a
/// write. Children run in their own process group (a terminal's Ctrl-C reaches the runner only,
/// which then kills them), die with the runner (PR_SET_PDEATHSIG), and may get an address-space
/// limit (RLIMIT_AS; never under AddressSanitizer, whose shadow memory needs terabytes of it).
/// Linux only (signalfd, prctl).
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace physplan::bench {

/// Thrown by ProcessPool::wait() when SIGINT or SIGTERM arrived; every child has been killed.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal);  ///< `signal`: SIGINT or SIGTERM
  int signal;                        ///< the signal that arrived
};

/// How a child ended.
struct ChildEnd {
  std::size_t id = 0;       ///< as given to start()
  std::string message;      ///< what it wrote to its message pipe
  std::string stderr_tail;  ///< the last lines it wrote to stderr (at most kStderrTailLines)
  bool clean = false;       ///< exited with status 0
  bool killed = false;      ///< killed by the pool, its deadline passed
  std::string how;          ///< unless clean: "SIGABRT (Aborted)", "exit status 3", ...
  double seconds = 0.0;     ///< from its start to its end, wall time
};

/// Child processes, one per run: started with a deadline, each with a message pipe and its
/// stderr kept, reaped as they end. While the pool lives, SIGINT and SIGTERM make wait() throw
/// Interrupted.
class ProcessPool {
 public:
  static constexpr int kStderrTailLines = 12;  ///< lines of a child's stderr kept

  ProcessPool();
  ~ProcessPool();  ///< kills and reaps the children still running, restores the signal mask
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  /// Forks a child that calls work(fd) (fd: its message pipe) and exits: status 0 when work
  /// returns, 1 when it throws. The pool kills it if it still runs `kill_after` seconds later.
  /// `memory_limit_mb` > 0 limits its address space (only if can_limit_address_space()).
  /// Throws std::runtime_error if fork fails.
  void start(std::size_t id, const std::function<void(int fd)>& work, double kill_after,
             std::int64_t memory_limit_mb);
  /// Waits until at least one child has ended and returns those that have. Throws Interrupted.
  std::vector<ChildEnd> wait();
  /// Children started and not yet returned by wait().
  std::size_t running() const { return children_.size(); }
  /// SIGKILL to every running child, then reaps them.
  void kill_all();

 private:
  struct Child {
    std::size_t id = 0;
    pid_t pid = -1;
    int message_fd = -1, stderr_fd = -1;  // read ends, non-blocking; -1 once at end of file
    std::string message, stderr_text;
    std::chrono::steady_clock::time_point started, deadline;
    bool killed = false;
  };
  void read_available(Child& child);
  ChildEnd finish(Child& child, int status);

  std::vector<Child> children_;
  sigset_t old_mask_{};
  int signal_fd_ = -1;
};

/// "SIGSEGV (Segmentation fault)".
std::string describe_signal(int signal);

/// Whether a child's address space can be limited: not under AddressSanitizer, whose shadow
/// memory reserves terabytes of it.
bool can_limit_address_space();

}  // namespace physplan::bench
