// SPDX-License-Identifier: BSD-3-Clause
// The worker processes (process_pool.hpp). Sections: a worker's life (after fork), the pool:
// forking and handing out jobs, waiting for their ends.
#include "physplan/bench/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>

namespace physplan::bench {

namespace {

using Clock = std::chrono::steady_clock;

// What is kept of a worker's stderr while a job runs (its end, for the failure's reason).
constexpr std::size_t kStderrKeptBytes = std::size_t{16} * 1024;

// An answer's frame: this header (the message's length in bytes, and whether the worker exits
// after it), then the message.
struct AnswerHeader {
  std::uint64_t bytes = 0;
  std::uint64_t replace_worker = 0;
};

// The header of `received` when it holds a whole answer.
std::optional<AnswerHeader> whole_answer(const std::string& received) {
  AnswerHeader header;
  if (received.size() < sizeof header) return std::nullopt;
  std::memcpy(&header, received.data(), sizeof header);
  if (received.size() - sizeof header < header.bytes) return std::nullopt;
  return header;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("physplan-bench: " + what + ": " + std::strerror(errno));
}

sigset_t pool_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCHLD);
  return set;
}

// The last `lines` lines of `text`, without the blank lines around them.
std::string last_lines(const std::string& text, int lines) {
  const auto blank = [](char c) { return c == '\n' || c == '\r'; };
  std::size_t end = text.size();
  while (end > 0 && blank(text[end - 1])) --end;
  std::size_t begin = end;
  for (int n = 0; begin > 0; --begin)
    if (text[begin - 1] == '\n' && ++n == lines) break;
  while (begin < end && blank(text[begin])) ++begin;
  return text.substr(begin, end - begin);
}

// ---------------------------------------------------------------------------------------------
// A worker's life

// Right after fork: its own process group, death with the parent, the signal mask the parent
// had, stderr into the pipe, the parent's ends and the other workers' closed, the limit.
void become_worker(pid_t parent, const sigset_t& mask, int stderr_fd,
                   const std::vector<int>& close_fds, std::int64_t memory_limit_mb) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl
  for (int fd : close_fds) ::close(fd);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGPIPE, SIG_DFL);
  ::sigprocmask(SIG_SETMASK, &mask, nullptr);
  ::dup2(stderr_fd, STDERR_FILENO);
  ::close(stderr_fd);
  if (memory_limit_mb > 0 && can_limit_address_space()) {
    const rlim_t bytes = static_cast<rlim_t>(memory_limit_mb) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &limit);
  }
}

// Reads exactly `size` bytes; false at end of file (the pool closed the socket).
bool receive_all(int fd, void* data, std::size_t size) {
  auto* bytes = static_cast<char*>(data);
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::read(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void send_all(int fd, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const char*>(data);
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(1);  // the parent is gone
    done += static_cast<std::size_t>(n);
  }
}

// Job after job until the pool closes the socket; never returns. _exit, not exit: no atexit
// handlers, no static destructors, they are the parent's.
[[noreturn]] void serve(const ProcessPool::Work& work, int channel) {
  for (;;) {
    std::uint64_t job = 0;
    if (!receive_all(channel, &job, sizeof job)) ::_exit(0);
    Answer answer;
    try {
      answer = work(static_cast<std::size_t>(job));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "physplan-bench: uncaught exception in a run: %s\n", e.what());
      ::_exit(1);
    } catch (...) {
      std::fprintf(stderr, "physplan-bench: uncaught exception in a run\n");
      ::_exit(1);
    }
    std::cout.flush();
    std::fflush(nullptr);  // what the job printed, before its answer
    const AnswerHeader header{.bytes = answer.message.size(),
                              .replace_worker = answer.replace_worker ? 1U : 0U};
    send_all(channel, &header, sizeof header);
    send_all(channel, answer.message.data(), answer.message.size());
    if (answer.replace_worker) ::_exit(0);
  }
}

}  // namespace

bool can_limit_address_space() {
#if defined(__SANITIZE_ADDRESS__)  // g++, and clang since 11
  return false;
#else
  return true;
#endif
}

Interrupted::Interrupted(int s)
    : std::runtime_error("interrupted by " + describe_signal(s)), signal(s) {}

std::string describe_signal(int signal) {
  const char* abbreviation = ::sigabbrev_np(signal);
  const char* text = ::strsignal(signal);
  return (abbreviation != nullptr ? "SIG" + std::string(abbreviation)
                                  : "signal " + std::to_string(signal)) +
         (text != nullptr ? " (" + std::string(text) + ")" : "");
}

// ---------------------------------------------------------------------------------------------
// The pool: forking workers, handing out jobs

ProcessPool::ProcessPool(Work work, int workers, std::int64_t memory_limit_mb)
    : work_(std::move(work)),
      workers_(static_cast<std::size_t>(std::max(1, workers))),
      memory_limit_mb_(memory_limit_mb) {
  const sigset_t set = pool_signals();
  if (::sigprocmask(SIG_BLOCK, &set, &old_mask_) != 0) fail("sigprocmask");
  signal_fd_ = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (signal_fd_ < 0) {
    ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
    fail("signalfd");
  }
}

ProcessPool::~ProcessPool() {
  kill_all();  // an idle worker holds nothing: it waits for a job
  ::close(signal_fd_);
  // What is pending now is delivered as the mask is restored: a SIGCHLD is ignored by default,
  // and a late Ctrl-C does what it would have done without the pool.
  ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
}

std::size_t ProcessPool::busy() const {
  return static_cast<std::size_t>(
      std::count_if(pool_.begin(), pool_.end(), [](const Worker& w) { return w.busy; }));
}

ProcessPool::Worker& ProcessPool::fork_worker() {
  int channel[2], err[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, channel) != 0) fail("socketpair");
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(channel[0]);
    ::close(channel[1]);
    fail("pipe");
  }
  std::vector<int> close_in_worker{channel[0], err[0], signal_fd_};
  for (const Worker& w : pool_)
    for (int fd : {w.channel, w.stderr_fd})
      if (fd >= 0) close_in_worker.push_back(fd);
  std::cout.flush();  // what is buffered would otherwise be written twice, by both processes
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {channel[0], channel[1], err[0], err[1]}) ::close(fd);
    fail("fork");
  }
  if (pid == 0) {
    become_worker(parent, old_mask_, err[1], close_in_worker, memory_limit_mb_);
    serve(work_, channel[1]);
  }
  ::close(channel[1]);
  ::close(err[1]);
  for (int fd : {channel[0], err[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  Worker& worker = pool_.emplace_back();
  worker.pid = pid;
  worker.channel = channel[0];
  worker.stderr_fd = err[0];
  return worker;
}

void ProcessPool::start(std::size_t job, double kill_after) {
  if (busy() >= workers_) throw std::logic_error("ProcessPool::start: every worker is busy");
  const auto idle = std::find_if(pool_.begin(), pool_.end(), [](const Worker& w) {
    return !w.busy && !w.killed && w.channel >= 0;
  });
  Worker* worker = idle != pool_.end() ? &*idle : &fork_worker();
  const std::uint64_t number = job;
  if (::send(worker->channel, &number, sizeof number, MSG_NOSIGNAL) != sizeof number) {
    // The idle worker has died since its last job: a new one.
    ::kill(worker->pid, SIGKILL);
    reap(*worker, false);
    pool_.erase(pool_.begin() + (worker - pool_.data()));
    worker = &fork_worker();
    if (::send(worker->channel, &number, sizeof number, MSG_NOSIGNAL) != sizeof number)
      fail("cannot hand a run to a new worker process");
  }
  const auto now = Clock::now();
  worker->busy = true;
  worker->job = job;
  worker->started = now;
  worker->deadline =
      now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kill_after));
}

void ProcessPool::kill_all() {
  for (Worker& w : pool_) ::kill(w.pid, SIGKILL);
  for (Worker& w : pool_) reap(w, false);
  pool_.clear();
}

// ---------------------------------------------------------------------------------------------
// The pool: the ends of jobs

// Closes the parent's ends of the worker's socket and pipe; unless `ended` (waitpid has seen
// it end), first waits for its end: it has been killed, or is exiting.
void ProcessPool::reap(Worker& worker, bool ended) {
  while (!ended && ::waitpid(worker.pid, nullptr, 0) < 0 && errno == EINTR) {
  }
  for (int fd : {worker.channel, worker.stderr_fd})
    if (fd >= 0) ::close(fd);
  worker.channel = worker.stderr_fd = -1;
}

void ProcessPool::read_available(Worker& worker) {
  char buffer[65536];
  for (int* fd : {&worker.channel, &worker.stderr_fd}) {
    while (*fd >= 0) {
      const ssize_t n = ::read(*fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;  // EAGAIN: nothing more for now
      if (n == 0) {      // end of file: the worker ended
        ::close(*fd);
        *fd = -1;
        break;
      }
      std::string& text = fd == &worker.channel ? worker.answer : worker.stderr_text;
      text.append(buffer, static_cast<std::size_t>(n));
      if (fd == &worker.stderr_fd && text.size() > 2 * kStderrKeptBytes)
        text.erase(0, text.size() - kStderrKeptBytes);
    }
  }
}

// The end of the worker's job: its answer if it sent one whole, else how it ended (`status`,
// from waitpid). The worker is idle again (or gone).
JobEnd ProcessPool::end_job(Worker& worker, int status) {
  JobEnd end;
  end.job = worker.job;
  end.worker = worker.pid;
  end.killed = worker.killed;
  const std::optional<AnswerHeader> header = whole_answer(worker.answer);
  end.answered = !worker.killed && header.has_value();
  if (end.answered) {
    end.message = worker.answer.substr(sizeof *header, header->bytes);
  } else if (WIFSIGNALED(status)) {
    end.how = describe_signal(WTERMSIG(status));
  } else if (WIFEXITED(status)) {
    end.how = "exit status " + std::to_string(WEXITSTATUS(status));
  }
  end.stderr_tail = last_lines(worker.stderr_text, kStderrTailLines);
  end.seconds = std::chrono::duration<double>(Clock::now() - worker.started).count();
  worker.answer.clear();
  worker.stderr_text.clear();
  worker.busy = false;
  return end;
}

std::vector<JobEnd> ProcessPool::wait() {
  std::vector<JobEnd> ended;
  while (ended.empty() && busy() > 0) {
    // Sleep until output, a signal (SIGCHLD included) or the nearest deadline.
    std::vector<pollfd> fds{{signal_fd_, POLLIN, 0}};
    auto nearest = Clock::time_point::max();
    for (const Worker& w : pool_) {
      for (int fd : {w.channel, w.stderr_fd})
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
      if (w.busy && !w.killed) nearest = std::min(nearest, w.deadline);
    }
    const auto wait_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(nearest - Clock::now()).count();
    const int timeout = nearest == Clock::time_point::max()
                            ? 1000
                            : static_cast<int>(std::clamp<long long>(wait_ms + 1, 0, 1000));
    if (::poll(fds.data(), fds.size(), timeout) < 0 && errno != EINTR) fail("poll");

    for (signalfd_siginfo info{}; ::read(signal_fd_, &info, sizeof info) == sizeof info;) {
      const int s = static_cast<int>(info.ssi_signo);
      if (s == SIGINT || s == SIGTERM) {
        kill_all();
        throw Interrupted(s);
      }
    }
    const auto now = Clock::now();
    for (std::size_t i = 0; i < pool_.size();) {
      Worker& w = pool_[i];
      int status = 0;
      pid_t done = 0;
      while ((done = ::waitpid(w.pid, &status, WNOHANG)) < 0 && errno == EINTR) {
      }
      const bool gone = done == w.pid;
      read_available(w);  // after waitpid: an ended worker's last words are all in the pipes
      const std::optional<AnswerHeader> answer = whole_answer(w.answer);
      const bool replace = w.busy && !w.killed && answer && answer->replace_worker != 0;
      if (w.busy && ((!w.killed && answer) || gone)) {
        ended.push_back(end_job(w, status));
      } else if (w.busy && !w.killed && now >= w.deadline) {
        ::kill(w.pid, SIGKILL);  // its end is read once it is gone
        w.killed = true;
      }
      if (gone || replace) {
        if (!gone) ::kill(w.pid, SIGKILL);  // it exits after its answer: no need to let it
        reap(w, gone);
        pool_.erase(pool_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  }
  return ended;
}

}  // namespace physplan::bench
