#include "ompl_bridge.h"

#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "ompl_planners.h"
#include "ompl_problem.h"

namespace rrt_replanner::experiment {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double planarLength(const og::PathGeometric& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.getStateCount(); ++i) {
    length += planarDistance(poseOf(path.getState(i - 1)), poseOf(path.getState(i)));
  }
  return length;
}

// Whether each edge of `path` is free under our checker.
bool pathFree(const og::PathGeometric& path, const MotionChecker& checker) {
  for (size_t i = 1; i < path.getStateCount(); ++i) {
    if (checker.checkEdge(poseOf(path.getState(i - 1)), poseOf(path.getState(i))).collides) {
      return false;
    }
  }
  return true;
}

// The anytime trace of one solve(): from the problem's intermediate-solution callback where a
// planner calls it (RRTstar, InformedRRTstar, BIT*, ABIT*, RRTsharp), and from the exact
// solutions a planner posts to the problem (AIT*, RRT, RRTConnect), polled by the termination
// condition, which every planner evaluates between its iterations.
class TraceRecorder {
 public:
  TraceRecorder(ob::ProblemDefinitionPtr pdef, AnytimeTrace& trace)
      : pdef_(std::move(pdef)), trace_(trace) {
    pdef_->setIntermediateSolutionCallback(
        [this](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
          noteImprovement(trace_, elapsedMs(), cost.value());
        });
  }
  void start() { begin_ = std::chrono::steady_clock::now(); }
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin_)
        .count();
  }
  void poll() {
    const size_t count = pdef_->getSolutionCount();
    if (count == seen_) return;
    seen_ = count;
    if (pdef_->hasExactSolution()) {
      const double cost = planarLength(*pdef_->getSolutionPath()->as<og::PathGeometric>());
      noteImprovement(trace_, elapsedMs(), cost);
    }
  }

 private:
  ob::ProblemDefinitionPtr pdef_;
  AnytimeTrace& trace_;
  std::chrono::steady_clock::time_point begin_;
  size_t seen_{0};
};

OmplRun runHere(const std::string& planner_name,
                const std::shared_ptr<const MotionChecker>& checker, const PlanningProblem& problem,
                const PlannerParams& params, const OmplBudget& budget) {
  const ob::SpaceInformationPtr si = omplSpaceInformation(checker);
  const ob::ProblemDefinitionPtr pdef =
      omplProblemDefinition(si, problem, params, budget.cost_target);
  OmplRun run;
  TraceRecorder recorder(pdef, run.trace);
  const ob::PlannerPtr planner = makeOmplPlanner(planner_name, si, params);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // An iteration budget as OMPL counts it (the condition's evaluations), or a time limit polled
  // for solutions: the budget measure's times stay free of the polling.
  ob::IterationTerminationCondition iterations(static_cast<unsigned int>(budget.iterations));
  const ob::PlannerTerminationCondition timed =
      ob::timedPlannerTerminationCondition(budget.seconds);
  const ob::PlannerTerminationCondition termination =
      budget.iterations > 0 ? ob::PlannerTerminationCondition(iterations)
                            : ob::PlannerTerminationCondition([&] {
                                recorder.poll();
                                return timed();
                              });

  recorder.start();
  const ob::PlannerStatus status = planner->solve(termination);
  run.time_ms = recorder.elapsedMs();
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();
  if (run.solved) {
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    run.cost = planarLength(path);
    run.path_free = pathFree(path, *checker);
    noteImprovement(run.trace, run.time_ms, run.cost);  // one posted as solve() ended
  }
  run.motion_checks = motionChecks(*si);
  return run;
}

bool writeAll(const int fd, const void* data, const size_t size) {
  const char* bytes = static_cast<const char*>(data);
  for (size_t done = 0; done < size;) {
    const ssize_t n = write(fd, bytes + done, size - done);
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

bool readAll(const int fd, void* data, const size_t size) {
  char* bytes = static_cast<char*>(data);
  for (size_t done = 0; done < size;) {
    const ssize_t n = read(fd, bytes + done, size - done);
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The child's answer on the pipe: the fixed fields in this order through `io(data, size)` (a
// read or a write), then the trace.
template <class Io>
bool transferFixedFields(OmplRun& run, size_t& trace_size, Io&& io) {
  return io(&run.solved, sizeof(run.solved)) && io(&run.path_free, sizeof(run.path_free)) &&
         io(&run.cost, sizeof(run.cost)) && io(&run.time_ms, sizeof(run.time_ms)) &&
         io(&run.motion_checks, sizeof(run.motion_checks)) && io(&trace_size, sizeof(trace_size));
}

bool sendRun(const int fd, OmplRun run) {
  size_t trace_size = run.trace.size();
  const auto write = [fd](const void* data, const size_t size) { return writeAll(fd, data, size); };
  return transferFixedFields(run, trace_size, write) &&
         write(run.trace.data(), trace_size * sizeof(SolutionImprovement));
}

std::optional<OmplRun> receiveRun(const int fd) {
  OmplRun run;
  size_t trace_size = 0;
  const auto read = [fd](void* data, const size_t size) { return readAll(fd, data, size); };
  if (!transferFixedFields(run, trace_size, read)) return std::nullopt;
  run.trace.resize(trace_size);
  if (!read(run.trace.data(), trace_size * sizeof(SolutionImprovement))) return std::nullopt;
  return run;
}

}  // namespace

OmplRun runOmpl(const std::string& planner_name,
                const std::shared_ptr<const MotionChecker>& checker, const PlanningProblem& problem,
                const PlannerParams& params, const OmplBudget& budget, const unsigned long seed) {
  checkOmplPlannerNames({planner_name});
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("OMPL run: cannot create a pipe");
  std::cout.flush();
  std::cerr.flush();
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error("OMPL run: cannot fork");
  }
  if (child == 0) {
    close(fds[0]);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // not its notes on its own settings
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed) + 1);  // OMPL refuses seed 0
    try {
      const OmplRun run = runHere(planner_name, checker, problem, params, budget);
      _exit(sendRun(fds[1], run) ? 0 : 1);
    } catch (const std::exception& error) {
      std::cerr << "OMPL " << planner_name << ": " << error.what() << std::endl;
      _exit(1);  // never back into the parent's code
    }
  }
  close(fds[1]);
  const std::optional<OmplRun> run = receiveRun(fds[0]);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!run || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("OMPL run failed (" + planner_name + ", seed " + std::to_string(seed) +
                             ")");
  }
  return *run;
}

}  // namespace rrt_replanner::experiment
