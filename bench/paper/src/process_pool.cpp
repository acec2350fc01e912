// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

namespace physplan::bench {

namespace {

using Clock = std::chrono::steady_clock;

// What is kept of a child's stderr while it runs (its end, for the failure's reason).
constexpr std::size_t kStderrKeptBytes = std::size_t{16} * 1024;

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

// In the child, right after fork: its own process group, death with the parent, the signal
// mask the parent had, stderr into the pipe, the other children's pipes closed, the limit.
void become_child(pid_t parent, const sigset_t& mask, int stderr_fd,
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

ProcessPool::ProcessPool() {
  const sigset_t set = pool_signals();
  if (::sigprocmask(SIG_BLOCK, &set, &old_mask_) != 0) fail("sigprocmask");
  signal_fd_ = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (signal_fd_ < 0) {
    ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
    fail("signalfd");
  }
}

ProcessPool::~ProcessPool() {
  kill_all();
  ::close(signal_fd_);
  // What is pending now is delivered as the mask is restored: a SIGCHLD is ignored by default,
  // and a late Ctrl-C does what it would have done without the pool.
  ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
}

void ProcessPool::start(std::size_t id, const std::function<void(int fd)>& work, double kill_after,
                        std::int64_t memory_limit_mb) {
  int message[2], err[2];
  if (::pipe2(message, O_CLOEXEC) != 0) fail("pipe");
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(message[0]);
    ::close(message[1]);
    fail("pipe");
  }
  std::vector<int> close_in_child{message[0], err[0], signal_fd_};
  for (const Child& c : children_)
    close_in_child.insert(close_in_child.end(), {c.message_fd, c.stderr_fd});
  close_in_child.erase(std::remove(close_in_child.begin(), close_in_child.end(), -1),
                       close_in_child.end());
  std::cout.flush();  // what is buffered would otherwise be written twice, by both processes
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {message[0], message[1], err[0], err[1]}) ::close(fd);
    fail("fork");
  }
  if (pid == 0) {
    become_child(parent, old_mask_, err[1], close_in_child, memory_limit_mb);
    int status = 0;
    try {
      work(message[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "physplan-bench: uncaught exception in a run: %s\n", e.what());
      status = 1;
    } catch (...) {
      std::fprintf(stderr, "physplan-bench: uncaught exception in a run\n");
      status = 1;
    }
    std::fflush(nullptr);
    ::_exit(status);  // no atexit handlers, no static destructors: they are the parent's
  }
  ::close(message[1]);
  ::close(err[1]);
  for (int fd : {message[0], err[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  const auto now = Clock::now();
  const auto allowed =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kill_after));
  children_.push_back({.id = id,
                       .pid = pid,
                       .message_fd = message[0],
                       .stderr_fd = err[0],
                       .message = {},
                       .stderr_text = {},
                       .started = now,
                       .deadline = now + allowed,
                       .killed = false});
}

void ProcessPool::read_available(Child& child) {
  char buffer[65536];
  for (int* fd : {&child.message_fd, &child.stderr_fd}) {
    while (*fd >= 0) {
      const ssize_t n = ::read(*fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;  // EAGAIN: nothing more for now
      if (n == 0) {      // end of file: the child closed it or ended
        ::close(*fd);
        *fd = -1;
        break;
      }
      std::string& text = fd == &child.message_fd ? child.message : child.stderr_text;
      text.append(buffer, static_cast<std::size_t>(n));
      if (fd == &child.stderr_fd && text.size() > 2 * kStderrKeptBytes)
        text.erase(0, text.size() - kStderrKeptBytes);
    }
  }
}

ChildEnd ProcessPool::finish(Child& child, int status) {
  read_available(child);  // what it wrote before it ended
  for (int fd : {child.message_fd, child.stderr_fd})
    if (fd >= 0) ::close(fd);
  ChildEnd end;
  end.id = child.id;
  end.message = std::move(child.message);
  end.stderr_tail = last_lines(child.stderr_text, kStderrTailLines);
  end.killed = child.killed;
  end.clean = !child.killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (WIFSIGNALED(status))
    end.how = describe_signal(WTERMSIG(status));
  else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    end.how = "exit status " + std::to_string(WEXITSTATUS(status));
  end.seconds = std::chrono::duration<double>(Clock::now() - child.started).count();
  return end;
}

std::vector<ChildEnd> ProcessPool::wait() {
  std::vector<ChildEnd> ended;
  while (ended.empty() && !children_.empty()) {
    // Sleep until output, a signal (SIGCHLD included) or the nearest deadline.
    std::vector<pollfd> fds{{signal_fd_, POLLIN, 0}};
    auto nearest = Clock::time_point::max();
    for (const Child& c : children_) {
      for (int fd : {c.message_fd, c.stderr_fd})
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
      if (!c.killed) nearest = std::min(nearest, c.deadline);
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
    for (std::size_t i = 0; i < children_.size();) {
      Child& c = children_[i];
      read_available(c);
      if (!c.killed && now >= c.deadline) {
        ::kill(c.pid, SIGKILL);
        c.killed = true;
      }
      int status = 0;
      pid_t done = 0;
      while ((done = ::waitpid(c.pid, &status, WNOHANG)) < 0 && errno == EINTR) {
      }
      if (done == c.pid) {
        ended.push_back(finish(c, status));
        children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  }
  return ended;
}

void ProcessPool::kill_all() {
  for (Child& c : children_) ::kill(c.pid, SIGKILL);
  for (Child& c : children_) {
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
    for (int fd : {c.message_fd, c.stderr_fd})
      if (fd >= 0) ::close(fd);
  }
  children_.clear();
}

}  // namespace physplan::bench
