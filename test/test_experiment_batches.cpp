// The batch verbs of `experiment` (table2 and sweep with --jobs and --shard, merge): the rows do
// not depend on the number of worker processes nor on the sharding, merge refuses what is not
// one whole grid, and a worker that dies fails the command and leaves no process behind.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiment_invocation.h"

namespace {

// Short zero-latency episodes: the same seed gives the same episode bit for bit.
const std::string kEpisodes = " --latency zero --max-sim-time 4";
const std::string kSweep = "sweep --worlds " + kWorlds + "short_crossing.yaml," + kWorlds +
                           "two_robots.yaml --algorithms drrt --seeds 2" +
                           " --set iterations=200,400 --set horizon=4,8" + kEpisodes;

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The processes whose parent is `pid` (Linux: /proc/PID/task/PID/children).
std::vector<pid_t> children(const pid_t pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> found;
  for (pid_t child = 0; file >> child;) found.push_back(child);
  return found;
}

// Running: a process that has ended but is not reaped yet (a zombie, state Z) is not.
// `rows` with the wall-clock timings (every field named with "ms") as "T": they differ from
// run to run by nature, everything else is the same bit for bit at zero latency.
std::string withoutTimings(const std::string& rows) {
  static const std::regex timing("(\"[a-z_0-9.]*ms[a-z_0-9]*\": )(-?[0-9.e+-]+|null)");
  return std::regex_replace(rows, timing, "$1T");
}

bool alive(const pid_t pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  std::getline(file, stat);
  const size_t name_end = stat.rfind(')');
  return name_end != std::string::npos && name_end + 2 < stat.size() && stat[name_end + 2] != 'Z';
}

// `experiment ARGS` started in the background, stdout and stderr into files.
pid_t start(const std::string& args, const std::string& err_file) {
  const std::string command =
      "exec " + std::string(EXPERIMENT_EXECUTABLE) + " " + args + " >/dev/null 2>" + err_file;
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// The workers of `pid`, once it has started them (within 20 s).
std::vector<pid_t> workersOf(const pid_t pid, const size_t count) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::vector<pid_t> found;
  while (std::chrono::steady_clock::now() < until && (found = children(pid)).size() < count) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return found;
}

// A long enough table2 for a worker to be caught in the middle of it.
const std::string kLongTable2 = "table2 --world " + kWorlds +
                                "traffic.yaml --seeds 6 --iterations 1000 --algorithms drrt "
                                "--latency zero --jobs 2";

}  // namespace

TEST(ExperimentBatches, Table2IsTheSameWithTwoWorkers) {
  const std::string table2 = "table2 --world " + kWorlds +
                             "short_crossing.yaml --seeds 3 --iterations 200,400" + kEpisodes;
  const Invocation one = experiment(table2);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(lines(one.out), 4) << one.out;
  const Invocation two = experiment(table2 + " --jobs 2");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(withoutTimings(two.out), withoutTimings(one.out));
}

TEST(ExperimentBatches, Table1IsTheSameWithTwoWorkers) {
  const std::string table1 =
      "table1 --world " + kWorlds + "report_static.yaml --seeds 3 --iterations 300,600 --with-ompl";
  const Invocation one = experiment(table1);
  ASSERT_EQ(one.status, 0) << one.err;
  const Invocation two = experiment(table1 + " --jobs 2");
  ASSERT_EQ(two.status, 0) << two.err;
  // Costs and counts as one process has them; times (and their ratios) are the machine's.
  static const std::regex timing("(\"[a-z_0-9.]*(ms|ratio)[a-z_0-9]*\": )(-?[0-9.e+-]+|null)");
  EXPECT_EQ(std::regex_replace(two.out, timing, "$1T"), std::regex_replace(one.out, timing, "$1T"));
  EXPECT_EQ(lines(two.out), 4);
}

TEST(ExperimentBatches, SweepRowsAreTheSameWithWorkersAndShards) {
  const Invocation one = experiment(kSweep);
  ASSERT_EQ(one.status, 0) << one.err;
  // 2 worlds x 2 budgets x 2 horizons.
  ASSERT_EQ(lines(one.out), 8) << one.out;
  EXPECT_NE(one.out.find("{\"world\": \"two_robots\", \"algorithm\": \"drrt\", \"iterations\": "
                         "400, \"horizon\": 8, \"seeds\": 2, \"reached\": "),
            std::string::npos)
      << one.out;
  const Invocation two = experiment(kSweep + " --jobs 3");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(withoutTimings(two.out), withoutTimings(one.out));

  std::string files, reversed, all_records;
  long records = 0;
  for (int k = 0; k < 3; ++k) {
    const Invocation shard = experiment(kSweep + " --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(shard.status, 0) << shard.err;
    records += lines(shard.out);
    all_records += shard.out;
    const std::string file = writeFile("shard_" + std::to_string(k) + ".jsonl", shard.out);
    files += " " + file;
    reversed = " " + file + reversed;
  }
  EXPECT_EQ(records, 2 * 4 * 2 + 4 * 2);  // two_robots: a record per robot
  const Invocation merged = experiment("merge" + files);
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(withoutTimings(merged.out), withoutTimings(one.out));
  EXPECT_EQ(experiment("merge" + reversed).out, merged.out);  // the same records: every digit
  const Invocation piped = experiment("merge < " + writeFile("all.jsonl", all_records));
  EXPECT_EQ(piped.out, merged.out) << piped.err;
}

TEST(ExperimentBatches, Table2MergedFromShardsIsTable2) {
  const std::string table2 =
      "table2 --world " + kWorlds + "short_crossing.yaml --seeds 3 --iterations 300" + kEpisodes;
  const std::string first = writeFile("t2_0.jsonl", experiment(table2 + " --shard 0/2").out);
  const std::string second = writeFile("t2_1.jsonl", experiment(table2 + " --shard 1/2").out);
  const Invocation merged = experiment("merge " + first + " " + second);
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(withoutTimings(merged.out), withoutTimings(experiment(table2).out));
}

TEST(ExperimentBatches, MergeRefusesWhatIsNotOneWholeGrid) {
  const std::string small =
      "sweep --worlds " + kWorlds + "short_crossing.yaml --algorithms drrt --seeds 2" + kEpisodes;
  const std::string a = writeFile("a.jsonl", experiment(small + " --shard 0/2").out);
  const std::string b = writeFile("b.jsonl", experiment(small + " --shard 1/2").out);
  const std::string other =
      writeFile("other.jsonl", experiment(small + " --horizon 4 --shard 1/2").out);
  const std::string junk = writeFile("junk.jsonl", "{\"reached\": 1}\n");
  const std::vector<std::pair<std::string, std::string>> refusals{
      {a, "incomplete grid"},
      {a + " " + b + " " + b, "given twice"},
      {a + " " + other, "records of different grids"},
      {a + " " + b + " " + junk, "junk.jsonl:1: not a record"},
      {writeFile("empty.jsonl", ""), "no records"},
      {"/nonexistent/shard.jsonl", "cannot read"}};
  for (const auto& [files, reason] : refusals) {
    SCOPED_TRACE(files);
    const Invocation run = experiment("merge " + files);
    EXPECT_EQ(run.status, 2);
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find(reason), std::string::npos) << run.err;
  }
  EXPECT_EQ(experiment("merge " + a + " " + b).status, 0);
}

TEST(ExperimentBatches, BadJobsShardAndSetAreOneLineAndExitTwo) {
  const std::string table2 = "table2 --world " + kWorlds + "short_crossing.yaml --seeds 1";
  const std::string sweep = "sweep --worlds " + kWorlds + "short_crossing.yaml --seeds 1";
  for (const std::string& args : {"table1 --world " + kWorlds + "report_static.yaml --jobs 0",
                                  table2 + " --jobs 0",
                                  table2 + " --jobs 1.5",
                                  table2 + " --jobs two",
                                  table2 + " --jobs -2",
                                  table2 + " --shard 2/2",
                                  table2 + " --shard 1",
                                  table2 + " --shard -1/2",
                                  table2 + " --shard 0/0",
                                  table2 + " --shard a/b",
                                  sweep + " --jobs 0",
                                  sweep + " --set bogus=1",
                                  sweep + " --set horizon=",
                                  sweep + " --set horizon=4,x",
                                  sweep + " --set horizon=4 --set horizon=8",
                                  sweep + " --set horizon=4 --horizon 8",
                                  sweep + " --set iterations=0",
                                  std::string("sweep --seeds 1"),
                                  sweep + " --set",
                                  std::string("merge --jobs 2")}) {
    expectUsageError(args);
  }
}

TEST(ExperimentBatches, AWorkerThatDiesFailsTheCommandNamingItsUnit) {
  const std::string err_file = ::testing::TempDir() + "crash_stderr.txt";
  const pid_t pid = start(kLongTable2, err_file);
  const std::vector<pid_t> workers = workersOf(pid, 2);
  ASSERT_EQ(workers.size(), 2u);
  kill(workers[1], SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream file(err_file);
  const std::string err((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("experiment: worker " + std::to_string(workers[1]) +
                     " was killed by signal Killed during unit "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("(traffic drrt iterations=1000 seed "), std::string::npos) << err;
  EXPECT_FALSE(alive(workers[0]));  // the other one was killed and reaped
}

TEST(ExperimentBatches, WorkersDieWithTheCommand) {
  for (const int signal : {SIGINT, SIGKILL}) {
    SCOPED_TRACE(signal);
    const pid_t pid = start(kLongTable2, ::testing::TempDir() + "killed_stderr.txt");
    const std::vector<pid_t> workers = workersOf(pid, 2);
    ASSERT_EQ(workers.size(), 2u);
    kill(pid, signal);  // Ctrl-C reaches the workers too; a kill of the command alone as well
    waitpid(pid, nullptr, 0);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < until && (alive(workers[0]) || alive(workers[1]))) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_FALSE(alive(workers[0]));
    EXPECT_FALSE(alive(workers[1]));
  }
}
