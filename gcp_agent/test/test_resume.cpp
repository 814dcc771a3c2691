// Nothing lost on a crash: gcp_train killed with SIGKILL, or stopped by SIGTERM, and resumed ends with the run an
// uninterrupted process makes, byte for byte; damaged state files are named and the previous good one is used; a
// folder that holds a run is not overwritten by accident.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "gcp_core/util/files.h"

#include "tool_run.h"

namespace fs = std::filesystem;

namespace {
using gcp::test::Result;
using gcp::test::run;

/// train.csv without its last column (steps_per_s, wall clock).
std::string withoutWallClock(const fs::path& p) { return gcp::core::comparable(p); }

/// A short Dubins run with a small network: 12000 steps, an evaluation (and so a resume state) every 500.
const std::vector<std::string> kArgs = {"--agent", "gcp2", "--seed", "3", "--steps", "12000", "--random-steps", "300", "--eval-every", "500",
                                        "--transitions", "true"};

class Resume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("gcp_resume_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "small.yaml") << "sac:\n  hidden: [32, 32]\n  batch_size: 32\n";
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run(command(dir_ / "full"));
    ASSERT_EQ(r.code, 0) << r.out;
    full_ms_ = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string command(const fs::path& out) {
    std::string c = GCP_TRAIN;
    for (const auto& a : kArgs) c += " " + a;
    return c + " --config " + (dir_ / "small.yaml").string() + " --out " + out.string();
  }
  /// Every file of an uninterrupted run that a resumed one must reproduce (checkpoint.bin: the final networks;
  /// resume.bin records train.csv's size, which its wall-clock column changes).
  static void expectSameRun(const fs::path& a, const fs::path& b) {
    for (const char* f : {"config.yaml", "eval.csv", "value.csv", "transitions.csv", "checkpoint.bin", "best.bin"})
      EXPECT_TRUE(gcp::core::comparable(a / f) == gcp::core::comparable(b / f)) << f << " of " << b << " differs from the uninterrupted run's";
    EXPECT_EQ(withoutWallClock(a / "train.csv"), withoutWallClock(b / "train.csv"));
  }
  static fs::path dir_;
  static int full_ms_;  ///< how long the uninterrupted run took
};
fs::path Resume::dir_;
int Resume::full_ms_ = 0;

/// Start gcp_train on `out` (its output to `log`) and send it `sig` `delay` after its first resume state appears
/// (one it wrote: a resumed run's folder holds the killed process's already); returns its wait status.
int startAndKill(const std::string& cmd, const fs::path& out, std::chrono::milliseconds delay, int sig = SIGKILL,
                 const std::string& log = "/dev/null") {
  const auto started = fs::file_time_type::clock::now();
  const auto written = [&] {
    std::error_code e;
    const auto t = fs::last_write_time(out / "resume.bin", e);
    return !e && t >= started;
  };
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >" + log + " 2>&1").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!written() && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(delay);
  ::kill(pid, sig);  // the shell exec'd gcp_train, so this is gcp_train itself
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}
}  // namespace

TEST_F(Resume, KilledTwiceAtRandomPointsAndResumedGivesTheUninterruptedRunByteForByte) {
  std::random_device seed;
  std::mt19937 pick(seed());
  const fs::path out = dir_ / "killed";
  const std::string resume = std::string(GCP_TRAIN) + " --resume " + out.string();
  std::uniform_int_distribution<int> ms(0, full_ms_ * 2 / 5);  // both kills within the run
  const auto first = std::chrono::milliseconds(ms(pick)), second = std::chrono::milliseconds(ms(pick));
  SCOPED_TRACE("kills " + std::to_string(first.count()) + " ms and " + std::to_string(second.count()) + " ms after a resume state");
  startAndKill(command(out), out, first);
  startAndKill(resume, out, second);
  const Result r = run(resume);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming " + out.string() + " at step "), std::string::npos) << r.out;
  expectSameRun(dir_ / "full", out);
  // meta.yaml: one session per process that trained, the killed ones without an end
  const YAML::Node meta = YAML::LoadFile((out / "meta.yaml").string());
  ASSERT_EQ(meta["sessions"].size(), 3u);
  EXPECT_EQ(meta["sessions"][0]["end"].as<std::string>(), "");
  EXPECT_NE(meta["sessions"][1]["command"].as<std::string>().find("--resume"), std::string::npos);
  EXPECT_NE(meta["sessions"][2]["end"].as<std::string>(), "");
  const Result again = run(resume);  // nothing left to do
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("is complete (12000 steps); nothing to resume"), std::string::npos) << again.out;
}

// SIGTERM (what a sweep, Slurm at its time limit or `kill` sends) stops gcp_train at the next episode end with
// resume.bin written and exit status 143; the resumed run is the uninterrupted one, byte for byte.
TEST_F(Resume, StoppedBySigtermAtAnEpisodeEndAndResumedGivesTheUninterruptedRun) {
  const fs::path out = dir_ / "terminated", log = dir_ / "terminated.log";
  const int status = startAndKill(command(out), out, std::chrono::milliseconds(full_ms_ / 4), SIGTERM, log.string());
  ASSERT_TRUE(WIFEXITED(status)) << "gcp_train did not exit by itself on SIGTERM (wait status " << status << ")";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const std::string said = gcp::core::readFile(log);
  const auto at = said.find("] stopped at step ");
  ASSERT_NE(at, std::string::npos) << said;
  const long step = std::stol(said.substr(at + 18));
  EXPECT_GT(step, 0);
  EXPECT_LT(step, 12000);
  EXPECT_NE(said.find("gcp_train --resume " + out.string() + " continues it exactly"), std::string::npos) << said;
  const YAML::Node meta = YAML::LoadFile((out / "meta.yaml").string());
  ASSERT_EQ(meta["sessions"].size(), 1u);
  EXPECT_NE(meta["sessions"][0]["end"].as<std::string>(), "");
  EXPECT_EQ(meta["sessions"][0]["stopped"].as<std::string>(), "signal 15 at step " + std::to_string(step));
  const Result r = run(std::string(GCP_TRAIN) + " --resume " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming " + out.string() + " at step " + std::to_string(step)), std::string::npos) << r.out;
  expectSameRun(dir_ / "full", out);
}

TEST_F(Resume, ADamagedResumeStateIsNamedAndThePreviousGoodOneIsUsed) {
  for (const std::string damage : {"truncate", "bit flip"}) {
    const fs::path out = dir_ / ("damaged_" + damage.substr(0, 3));
    fs::copy(dir_ / "full", out, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    const fs::path state = out / "resume.bin";
    if (damage == "truncate") {
      fs::resize_file(state, fs::file_size(state) / 2);
    } else {
      std::fstream f(state, std::ios::in | std::ios::out | std::ios::binary);
      f.seekg(static_cast<std::streamoff>(fs::file_size(state) / 3));
      char c = 0;
      f.get(c);
      f.seekp(static_cast<std::streamoff>(fs::file_size(state) / 3));
      f.put(static_cast<char>(c ^ 0x10));
    }
    const Result r = run(std::string(GCP_TRAIN) + " --resume " + out.string());
    ASSERT_EQ(r.code, 0) << damage << ": " << r.out;
    const std::string problem = damage == "truncate" ? "truncated or corrupt" : "checksum mismatch: the file is corrupt";
    EXPECT_NE(r.out.find("warning: " + state.string() + ": "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(problem), std::string::npos) << damage << ": " << r.out;
    EXPECT_NE(r.out.find("resuming from the one before, " + state.string() + ".prev"), std::string::npos) << r.out;
    expectSameRun(dir_ / "full", out);
  }
}

TEST_F(Resume, AFolderThatHoldsARunIsRefusedWithoutResumeOrForce) {
  const fs::path out = dir_ / "twice";
  fs::copy(dir_ / "full", out, fs::copy_options::recursive);
  Result r = run(command(out));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("gcp_train: error: " + out.string() + " already holds a run (eval.csv): resume it (gcp_train --resume"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(gcp::core::readFile(out / "checkpoint.bin") == gcp::core::readFile(dir_ / "full" / "checkpoint.bin")) << "the refused run changed the folder";
  r = run(std::string(GCP_TRAIN) + " --resume " + out.string() + " --steps 10");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--resume continues a run as its config.yaml says; drop --steps"), std::string::npos) << r.out;
  r = run(std::string(GCP_TRAIN) + " --resume " + (dir_ / "nothing").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("has no config.yaml"), std::string::npos) << r.out;
  {  // a process training in the folder holds its lock
    const int fd = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    r = run(std::string(GCP_TRAIN) + " --resume " + out.string());
    ::close(fd);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("another process is training in " + out.string()), std::string::npos) << r.out;
  }
  r = run(command(out) + " --force");
  ASSERT_EQ(r.code, 0) << r.out;
  expectSameRun(dir_ / "full", out);
}

TEST_F(Resume, DamagedOrForeignCheckpointsAreNamedByTheEvaluator) {
  const fs::path out = dir_ / "ckpt";
  fs::copy(dir_ / "full", out, fs::copy_options::recursive);
  const std::string eval = std::string(GCP_EVAL) + " --run " + out.string();
  {
    std::fstream f(out / "checkpoint.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put('\x7f');
  }
  Result r = run(eval);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((out / "checkpoint.bin").string() + ": checksum mismatch: the file is corrupt; the one before it is " +
                       (out / "checkpoint.bin.prev").string()),
            std::string::npos)
      << r.out;
  fs::resize_file(out / "best.bin", 20);
  r = run(eval + " --checkpoint best");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("shorter than a state file's header: truncated"), std::string::npos) << r.out;
  // the run's config.yaml says gcp_final: the checkpoint's own record of its agent is checked
  fs::copy_file(dir_ / "full" / "checkpoint.bin", out / "checkpoint.bin", fs::copy_options::overwrite_existing);
  std::string yaml = gcp::core::readFile(out / "config.yaml");
  yaml.replace(yaml.find("agent: gcp2"), 11, "agent: gcp_final");
  std::ofstream(out / "config.yaml") << yaml;
  r = run(eval);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("was written by a run of gcp2 on dubins_hallway, but " + out.string() + "/config.yaml is gcp_final"),
            std::string::npos)
      << r.out;
}
