// Runs the intervote binary in a child process under resource limits: an address-space bound
// (RLIMIT_AS) and a CPU-time bound (RLIMIT_CPU). Exceeding either fails the run visibly (a
// signal, or "out of memory" with status 3) instead of passing slowly: a bound, not a timing.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace intervote::test {

// Sanitizers reserve terabytes of address space: the AS bound is left off under them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kAddressBound = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kAddressBound = false;
#else
inline constexpr bool kAddressBound = true;
#endif
#else
inline constexpr bool kAddressBound = true;
#endif

struct Bound {
  std::size_t memory_mib = 512;  // address space of the whole process
  unsigned cpu_seconds = 20;
};

struct Bounded {
  int status = -1;  // exit status, or -1 when killed
  int signal = 0;   // the signal that killed it (SIGXCPU: the CPU bound; SIGKILL: the hard one)
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `bin ARGS` with standard input from `stdin_path`, `env` added to the environment.
inline Bounded run_bounded(const std::string& bin, const std::vector<std::string>& args,
                           const std::string& stdin_path, const std::string& scratch, Bound bound,
                           const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const std::string out = scratch + ".out", err = scratch + ".err";
  const pid_t pid = fork();
  if (pid == 0) {
    if (kAddressBound) {
      const rlim_t as = static_cast<rlim_t>(bound.memory_mib) << 20;
      const rlimit r{as, as};
      setrlimit(RLIMIT_AS, &r);
    }
    const rlimit cpu{bound.cpu_seconds, bound.cpu_seconds + 1};
    setrlimit(RLIMIT_CPU, &cpu);
    for (const auto& [k, v] : env)
      setenv(k.c_str(), v.c_str(), 1);
    const int in = open(stdin_path.c_str(), O_RDONLY);
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0) _exit(126);
    dup2(in, 0);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(bin.c_str())};
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  Bounded r;
  int raw = 0;
  if (pid > 0 && waitpid(pid, &raw, 0) == pid) {
    if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    if (WIFSIGNALED(raw)) r.signal = WTERMSIG(raw);
  }
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

}  // namespace intervote::test
