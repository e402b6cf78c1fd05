// Aborts the process when one fuzz input keeps a loader busy for longer than a limit. A hang would
// otherwise stall the suite until CI's own timeout without naming the input; this writes the input
// to a file and says which edits made it before aborting.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace rrt_replanner {
namespace testing {

class InputWatchdog {
 public:
  // `dump_file` receives the input that overran.
  InputWatchdog(std::chrono::milliseconds limit, std::string dump_file);
  ~InputWatchdog();
  InputWatchdog(const InputWatchdog&) = delete;
  InputWatchdog& operator=(const InputWatchdog&) = delete;

  // Starts timing an input; `text` and `recipe` must stay alive until disarm().
  void arm(const std::string& text, const std::string& recipe);
  void disarm();

 private:
  void watch();
  [[noreturn]] void abortWithInput() const;

  const std::chrono::milliseconds limit_;
  const std::string dump_file_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_{false};
  const std::string* text_{nullptr};  // the armed input, or null
  const std::string* recipe_{nullptr};
  std::chrono::steady_clock::time_point armed_at_;
  std::thread thread_;  // last: it starts once the members it reads exist
};

}  // namespace testing
}  // namespace rrt_replanner
