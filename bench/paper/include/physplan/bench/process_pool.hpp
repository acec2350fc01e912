// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Runs jobs in a few long-lived worker processes, so that a job that faults (an ODE assertion's
/// abort, a signal, an uncaught exception, running out of memory) ends only its own worker. The
/// parent forks each worker from a single thread, when a job needs one: after a setup that every
/// job reads (a worker sees the parent's memory as it was then), and again for the next job after
/// a worker died or was killed. A worker waits for a job (its number, over a socket), does it,
/// answers with one framed message (its length, then its bytes), and waits for the next; the
/// parent is the only process that writes results. A worker's stderr goes through a pipe, whose
/// last lines are kept to say why a job failed. A job must not depend on the jobs its worker did
/// before it: the work function starts every job from the state of that setup.
///
/// While a pool lives, SIGINT, SIGTERM and SIGCHLD are blocked in the calling thread and read
/// from a signalfd: Ctrl-C stops the runner between two of its steps, never in the middle of a
/// write. Workers run in their own process group (a terminal's Ctrl-C reaches the runner only,
/// which then kills them), die with the runner (PR_SET_PDEATHSIG), and may get an address-space
/// limit (RLIMIT_AS, for a worker's whole life, every job it does; never under
/// AddressSanitizer, whose shadow memory needs terabytes of it). Linux only (signalfd, prctl).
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

/// Thrown by ProcessPool::wait() when SIGINT or SIGTERM arrived; every worker has been killed.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal);  ///< `signal`: SIGINT or SIGTERM
  int signal;                        ///< the signal that arrived
};

/// A worker's answer to one job. `replace_worker`: the worker exits after sending it and the
/// next job gets a new one (for a job that ended in a state the next one should not inherit).
struct Answer {
  std::string message;          ///< what the parent receives (JobEnd::message)
  bool replace_worker = false;  ///< see Answer
};

/// How a job ended.
struct JobEnd {
  std::size_t job = 0;      ///< as given to start()
  bool answered = false;    ///< its worker sent a whole answer (`message`)
  std::string message;      ///< the answer; what arrived of it when the worker died
  std::string stderr_tail;  ///< the last lines its worker wrote to stderr during the job
  bool killed = false;      ///< its worker was killed by the pool, the job's deadline passed
  std::string how;          ///< unless answered, how its worker ended: "SIGABRT (Aborted)", ...
  double seconds = 0.0;     ///< from the job's start to its end, wall time
  pid_t worker = -1;        ///< the worker's process id
};

/// Child processes, one per run: started with a deadline, each with a message pipe and its
/// stderr kept, reaped as they end. While the pool lives, SIGINT and SIGTERM make wait() throw
/// Interrupted.
class ProcessPool {
 public:
  static constexpr int kStderrTailLines = 12;  ///< lines of a worker's stderr kept per job
  /// What a worker does with job `job` (in the worker's process). An exception that escapes it
  /// ends the worker (exit status 1, its message on stderr).
  using Work = std::function<Answer(std::size_t job)>;

  /// At most `workers` workers; `memory_limit_mb` > 0 limits each one's address space (only if
  /// can_limit_address_space()). No process is forked before the first start().
  ProcessPool(Work work, int workers, std::int64_t memory_limit_mb);
  ~ProcessPool();  ///< kills and reaps the workers, restores the signal mask
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  /// Hands `job` to an idle worker, forking one if none is idle; the pool kills that worker if
  /// the job still runs `kill_after` seconds later. Requires busy() < workers. Throws
  /// std::runtime_error if fork fails.
  void start(std::size_t job, double kill_after);
  /// Waits until at least one job has ended and returns those that have. Throws Interrupted.
  std::vector<JobEnd> wait();
  std::size_t busy() const;                         ///< jobs started and not yet ended
  std::size_t workers() const { return workers_; }  ///< the most it runs at once
  /// SIGKILL to every worker, then reaps them.
  void kill_all();

 private:
  struct Worker {
    pid_t pid = -1;
    int channel = -1;    // the parent's end of the socket: jobs out, answers in (non-blocking)
    int stderr_fd = -1;  // the read end of its stderr (non-blocking); -1 once at end of file
    std::string answer, stderr_text;  // received, not yet handed on
    bool busy = false, killed = false;
    std::size_t job = 0;
    std::chrono::steady_clock::time_point started, deadline;
  };
  Worker& fork_worker();
  void read_available(Worker& worker);
  JobEnd end_job(Worker& worker, int status);
  void reap(Worker& worker, bool ended);

  Work work_;
  std::size_t workers_;
  std::int64_t memory_limit_mb_;
  std::vector<Worker> pool_;
  sigset_t old_mask_{};
  int signal_fd_ = -1;
};

/// "SIGSEGV (Segmentation fault)".
std::string describe_signal(int signal);

/// Whether a child's address space can be limited: not under AddressSanitizer, whose shadow
/// memory reserves terabytes of it.
bool can_limit_address_space();

}  // namespace physplan::bench
