// Test helper: runs the `aclight` program the build made, as a user at a shell would, and returns
// its exit code with stdout and stderr captured apart (every CLI test uses this one runner).
// ACLIGHT_CLI (set by the test's CMakeLists) names the program; otherwise it is looked for in the
// build tree.
#pragma once

#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <filesystem>
#include <string>

namespace aclight::test {

struct CliRun {
  int code = -1;           // the exit status; -1 when the program did not exit normally
  bool signalled = false;  // killed by a signal (a crash)
  std::string out, err;
};

inline std::string cli_path() {
#if defined(ACLIGHT_CLI)
  return ACLIGHT_CLI;
#elif defined(ACLIGHT_BINARY_DIR)
  return std::string(ACLIGHT_BINARY_DIR) + "/tools/aclight/aclight";
#else
  return {};
#endif
}

inline bool cli_built() {
  return std::filesystem::exists(cli_path());
}

namespace cli_detail {

inline CliRun finish(pid_t pid, CliRun r) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.signalled = WIFSIGNALED(status);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

[[noreturn]] inline void exec_shell(const std::string& args) {
  const std::string cmd = "\"" + cli_path() + "\" " + args;
  execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
  _exit(127);
}

}  // namespace cli_detail

// `aclight ARGS` (ARGS in shell syntax: quoting and redirections work), stdin from /dev/null.
inline CliRun run_cli(const std::string& args) {
  CliRun r;
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0) return r;
  if (pipe(err_pipe) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    return r;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(err_pipe[1], STDERR_FILENO);
    close(out_pipe[0]);
    close(err_pipe[0]);
    close(out_pipe[1]);
    close(err_pipe[1]);
    cli_detail::exec_shell(args + " </dev/null");
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (pid < 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    return r;
  }
  std::array<pollfd, 2> fds{pollfd{out_pipe[0], POLLIN, 0}, pollfd{err_pipe[0], POLLIN, 0}};
  std::array<std::string*, 2> sinks{&r.out, &r.err};
  std::array<char, 8192> buf{};
  int open_count = 2;
  while (open_count > 0) {
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = read(fds[i].fd, buf.data(), buf.size());
      if (n > 0) {
        sinks[i]->append(buf.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_count;
      }
    }
  }
  return cli_detail::finish(pid, std::move(r));
}

// As run_cli, with stdin, stdout and stderr on a new pseudo-terminal (a user at an interactive
// shell); everything written there lands in `out`. code == kNoTerminal when the system has no
// pseudo-terminals.
inline constexpr int kNoTerminal = -2;
inline CliRun run_cli_on_terminal(const std::string& args) {
  CliRun r;
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) {
    r.code = kNoTerminal;
    return r;
  }
  if (pid == 0) cli_detail::exec_shell(args);
  std::array<char, 4096> buf{};
  for (;;) {
    const ssize_t n = read(master, buf.data(), buf.size());
    if (n > 0) {
      r.out.append(buf.data(), static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO once the program has closed the terminal
    }
  }
  close(master);
  return cli_detail::finish(pid, std::move(r));
}

}  // namespace aclight::test
