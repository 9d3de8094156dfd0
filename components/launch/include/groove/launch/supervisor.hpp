#pragma once
// Starts processes, forwards their output line by line with a "[name] " prefix (and to
// DIR/<name>.log), reaps them, and stops them in reverse start order: SIGTERM, then SIGKILL after
// a grace period. Each child runs in its own process group (a terminal's Ctrl-C reaches only the
// supervisor, which then stops the children in order) and dies with the supervisor
// (PR_SET_PDEATHSIG), so nothing is left running when the supervisor is killed.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include <sys/types.h>

namespace groove::launch {

struct ProcessExit {
  std::string name;
  int exit_code = 0;      // valid when !signaled
  int signal = 0;         // valid when signaled
  bool signaled = false;
  std::string describe() const;  // "exited with code 3" / "killed by signal 9 (Killed)"
};

class Supervisor {
 public:
  // `log_dir`: where <name>.log files go (created); empty: no log files. `echo` false: the output
  // goes to the log files only (groove-sweep keeps each run's output in its cell's folder).
  explicit Supervisor(std::string log_dir, bool echo = true);
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Starts `executable` (a path) with `arguments`; the environment is the supervisor's plus `extra`.
  // `realtime_priority` > 0: SCHED_FIFO at that priority from before the exec (so every thread
  // inherits it); when that is not permitted the child says so in its output and runs anyway.
  // Throws std::runtime_error when it cannot be started.
  void start(const std::string& name, const std::string& executable, const std::vector<std::string>& arguments,
             const std::map<std::string, std::string>& extra, int realtime_priority = 0);

  // Forwards output for up to `timeout` and returns the processes that ended meanwhile.
  std::vector<ProcessExit> poll(std::chrono::milliseconds timeout);

  bool running(const std::string& name) const;
  pid_t pid(const std::string& name) const;
  // Stops every running process, newest first; returns once all are reaped.
  void stop_all(std::chrono::milliseconds grace);

 private:
  struct Child {
    std::string name;
    pid_t pid = -1;
    int output_fd = -1;
    int log_fd = -1;
    std::string partial_line;
    bool running = false;
  };
  void forward(Child& child, bool flush_partial);
  void close_child_files(Child& child);

  std::string log_dir_;
  bool echo_;
  std::vector<Child> children_;
};

// Finds a groove executable: next to `self` (the running program) first, then on PATH.
std::string find_executable(const std::string& name, const std::string& self);

}  // namespace groove::launch
