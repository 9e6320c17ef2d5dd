#include "common/program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace grainwave::common {
namespace {

// Owns a posix_spawn_file_actions_t: stdin from /dev/null, stdout and stderr into the pipe's
// write end, the working folder changed in the child only.
class SpawnActions {
 public:
  SpawnActions(int write_end, int read_end, const std::filesystem::path& working_dir) {
    posix_spawn_file_actions_init(&actions_);
    posix_spawn_file_actions_addopen(&actions_, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions_, write_end, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions_, write_end, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions_, write_end);
    posix_spawn_file_actions_addclose(&actions_, read_end);
    if (!working_dir.empty()) {
      posix_spawn_file_actions_addchdir_np(&actions_, working_dir.c_str());
    }
  }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
  const posix_spawn_file_actions_t* get() const { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_{};
};

std::string read_all(int fd) {
  std::string text;
  std::array<char, 4096> buffer{};
  for (;;) {
    const ssize_t n = read(fd, buffer.data(), buffer.size());
    if (n > 0) {
      text.append(buffer.data(), static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return text;
    }
  }
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

ProgramOutput run_program(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_dir) {
  if (argv.empty()) throw std::invalid_argument("run_program: no program given");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  std::array<int, 2> pipe_ends{};
  if (pipe2(pipe_ends.data(), O_CLOEXEC) != 0) {
    return {-1, std::string("cannot create a pipe: ") + std::strerror(errno)};
  }
  pid_t pid = 0;
  int spawned = 0;
  {
    const SpawnActions actions(pipe_ends[1], pipe_ends[0], working_dir);
    spawned = posix_spawn(&pid, argv[0].c_str(), actions.get(), nullptr, args.data(), environ);
  }
  close(pipe_ends[1]);
  if (spawned != 0) {
    close(pipe_ends[0]);
    return {-1, "cannot start " + argv[0] + ": " + std::strerror(spawned)};
  }
  ProgramOutput out;
  out.text = read_all(pipe_ends[0]);
  close(pipe_ends[0]);
  out.status = wait_for(pid);
  return out;
}

}  // namespace grainwave::common
