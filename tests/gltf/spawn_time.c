/* spawn_time CMD [ARGS...] — runs CMD once with posix_spawnp and wait4, its stdout and stderr
 * sent to /dev/null, and prints "WALL_NS CPU_NS STATUS RSS_KB MINFLT" on stdout:
 *   WALL_NS  CLOCK_MONOTONIC from just before posix_spawnp to just after wait4 returns
 *            (process creation, exec, dynamic loading, the work, exit: what a user waits for);
 *   CPU_NS   the child's user + system time from wait4's rusage (the kernel sums the exact
 *            run time; only the user/system split is sampled);
 *   STATUS   the exit code, or 128 + signal number;
 *   RSS_KB   the child's peak resident set (ru_maxrss, KiB);
 *   MINFLT   the child's minor page faults (ru_minflt).
 * Used by bench_convert.sh and tests/bench/bench_scale.sh instead of `date` around the command: each `date`
 * is a fork + exec of its own (~5 ms on a busy VM), which buried small conversions in the harness's own cost.
 * The measurement floor is what an empty program costs (the script prints it: /bin/true). */
#define _GNU_SOURCE
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char** environ;

static long long ns(struct timespec t) { return (long long)t.tv_sec * 1000000000LL + t.tv_nsec; }
static long long tv_ns(struct timeval t) {
  return (long long)t.tv_sec * 1000000000LL + (long long)t.tv_usec * 1000LL;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: spawn_time CMD [ARGS...]\n");
    return 2;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  struct timespec t0, t1;
  pid_t pid;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  if (posix_spawnp(&pid, argv[1], &fa, NULL, argv + 1, environ) != 0) {
    perror(argv[1]);
    return 2;
  }
  int status = 0;
  struct rusage ru;
  if (wait4(pid, &status, 0, &ru) < 0) {
    perror("wait4");
    return 2;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  printf("%lld %lld %d %ld %ld\n", ns(t1) - ns(t0), tv_ns(ru.ru_utime) + tv_ns(ru.ru_stime), code,
         ru.ru_maxrss, ru.ru_minflt);
  return 0;
}
