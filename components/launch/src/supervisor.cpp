#include "groove/launch/supervisor.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace groove::launch {

namespace fs = std::filesystem;

std::string ProcessExit::describe() const {
  if (signaled) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exited with code " + std::to_string(exit_code);
}

Supervisor::Supervisor(std::string log_dir, bool echo) : log_dir_(std::move(log_dir)), echo_(echo) {
  if (!log_dir_.empty()) fs::create_directories(log_dir_);
}

Supervisor::~Supervisor() { stop_all(std::chrono::milliseconds(2000)); }

void Supervisor::start(const std::string& name, const std::string& executable, const std::vector<std::string>& arguments,
                       const std::map<std::string, std::string>& extra, int realtime_priority) {
  // Everything the child needs is built before fork(): only async-signal-safe calls after it.
  std::vector<std::string> environment_strings;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string variable(*entry);
    const std::string key = variable.substr(0, variable.find('='));
    if (extra.count(key) == 0) environment_strings.push_back(variable);
  }
  for (const auto& [key, value] : extra) environment_strings.push_back(key + "=" + value);
  std::vector<char*> envp;
  for (auto& entry : environment_strings) envp.push_back(entry.data());
  envp.push_back(nullptr);
  std::vector<std::string> argument_strings{executable};
  argument_strings.insert(argument_strings.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& argument : argument_strings) argv.push_back(argument.data());
  argv.push_back(nullptr);

  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the supervisor died before prctl took effect
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    if (realtime_priority > 0) {
      sched_param param{};
      param.sched_priority = realtime_priority;
      if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
        const char refused[] = "groove-launch: SCHED_FIFO refused (needs root, CAP_SYS_NICE or RLIMIT_RTPRIO): "
                               "running with the default scheduler\n";
        (void)!write(STDERR_FILENO, refused, sizeof refused - 1);
      }
    }
    execve(executable.c_str(), argv.data(), envp.data());
    const char message[] = "groove-launch: exec failed\n";
    (void)!write(STDERR_FILENO, message, sizeof message - 1);
    _exit(127);
  }
  close(pipe_fds[1]);
  fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  Child child;
  child.name = name;
  child.pid = pid;
  child.output_fd = pipe_fds[0];
  child.running = true;
  if (!log_dir_.empty()) {
    child.log_fd = open((log_dir_ + "/" + name + ".log").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  children_.push_back(std::move(child));
}

void Supervisor::forward(Child& child, bool flush_partial) {
  char buffer[4096];
  while (child.output_fd >= 0) {
    const ssize_t n = read(child.output_fd, buffer, sizeof buffer);
    if (n > 0) {
      if (child.log_fd >= 0) (void)!write(child.log_fd, buffer, static_cast<std::size_t>(n));
      child.partial_line.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {  // the child closed its output: it is gone
      close(child.output_fd);
      child.output_fd = -1;
      flush_partial = true;
    }
    break;
  }
  if (!echo_) {
    child.partial_line.clear();
    return;
  }
  std::size_t start = 0;
  for (std::size_t newline; (newline = child.partial_line.find('\n', start)) != std::string::npos; start = newline + 1) {
    std::printf("[%s] %.*s\n", child.name.c_str(), static_cast<int>(newline - start), child.partial_line.data() + start);
  }
  child.partial_line.erase(0, start);
  if (flush_partial && !child.partial_line.empty()) {
    std::printf("[%s] %s\n", child.name.c_str(), child.partial_line.c_str());
    child.partial_line.clear();
  }
  std::fflush(stdout);
}

void Supervisor::close_child_files(Child& child) {
  forward(child, true);
  if (child.output_fd >= 0) close(child.output_fd);
  if (child.log_fd >= 0) close(child.log_fd);
  child.output_fd = -1;
  child.log_fd = -1;
}

std::vector<ProcessExit> Supervisor::poll(std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  for (const auto& child : children_) {
    if (child.output_fd >= 0) fds.push_back({child.output_fd, POLLIN, 0});
  }
  if (!fds.empty()) {
    ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));
  } else {
    usleep(static_cast<useconds_t>(timeout.count()) * 1000U);
  }
  std::vector<ProcessExit> exits;
  for (auto& child : children_) {
    forward(child, false);
    if (!child.running) continue;
    int status = 0;
    if (waitpid(child.pid, &status, WNOHANG) != child.pid) continue;
    child.running = false;
    close_child_files(child);
    ProcessExit exit;
    exit.name = child.name;
    exit.signaled = WIFSIGNALED(status);
    exit.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    exit.signal = exit.signaled ? WTERMSIG(status) : 0;
    exits.push_back(exit);
  }
  return exits;
}

bool Supervisor::running(const std::string& name) const {
  return std::any_of(children_.begin(), children_.end(), [&](const Child& c) { return c.name == name && c.running; });
}

pid_t Supervisor::pid(const std::string& name) const {
  for (const auto& child : children_) {
    if (child.name == name) return child.pid;
  }
  return -1;
}

void Supervisor::stop_all(std::chrono::milliseconds grace) {
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
    if (!it->running) continue;
    kill(it->pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    int status = 0;
    while (waitpid(it->pid, &status, WNOHANG) != it->pid) {
      forward(*it, false);
      if (std::chrono::steady_clock::now() >= deadline) {
        if (echo_) {
          std::printf("[%s] did not stop within %lld ms of SIGTERM: SIGKILL\n", it->name.c_str(),
                      static_cast<long long>(grace.count()));
        }
        kill(it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
        break;
      }
      usleep(10'000);
    }
    it->running = false;
    close_child_files(*it);
  }
}

std::string find_executable(const std::string& name, const std::string& self) {
  if (name.find('/') != std::string::npos) {
    if (access(name.c_str(), X_OK) == 0) return name;
    throw std::runtime_error("executable '" + name + "' not found or not executable");
  }
  const fs::path beside = fs::path(self).parent_path() / name;
  if (access(beside.c_str(), X_OK) == 0) return beside.string();
  const char* path = std::getenv("PATH");
  std::string directories = path != nullptr ? path : "";
  std::size_t start = 0;
  while (start <= directories.size()) {
    const std::size_t colon = directories.find(':', start);
    const std::string directory = directories.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const fs::path candidate = fs::path(directory.empty() ? "." : directory) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  throw std::runtime_error("executable '" + name + "' not found next to " + self + " nor on PATH");
}

}  // namespace groove::launch
