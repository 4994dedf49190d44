// run.lock liveness: a run killed before its parent reaped it is a zombie whose
// pid still answers kill(pid, 0); its lock must read as dead, or `--resume`
// after a SIGKILL is refused ("another process is running in it").
#include "results/run_folder.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "cli_support.h"

namespace afcis {
namespace {

class RunLock : public cli_test::ScratchDirTest {
 protected:
  RunLock() : ScratchDirTest("run_lock") {}
};

TEST_F(RunLock, AnExitedButUnreapedHolderHoldsNoLock) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    TakeRunLock(dir_);
    ::_exit(0);  // a zombie until waited for
  }
  // Wait until the child has taken the lock and exited (it stays unreaped).
  for (int i = 0; i < 500 && ReadRunLock(dir_) == LockState::kNone; ++i) ::usleep(10000);
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, child, &info, WEXITED | WNOWAIT), 0);  // exited, not reaped
  EXPECT_EQ(ReadRunLock(dir_), LockState::kDead);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(ReadRunLock(dir_), LockState::kDead);
}

TEST_F(RunLock, ALiveHolderHoldsIt) {
  TakeRunLock(dir_);
  EXPECT_EQ(ReadRunLock(dir_), LockState::kAlive);
}

}  // namespace
}  // namespace afcis
