#include "fuzz/input_watchdog.h"

#include <cstdlib>
#include <fstream>
#include <iostream>

namespace rrt_replanner {
namespace testing {

InputWatchdog::InputWatchdog(const std::chrono::milliseconds limit, std::string dump_file)
    : limit_(limit), dump_file_(std::move(dump_file)), thread_([this] { watch(); }) {}

InputWatchdog::~InputWatchdog() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void InputWatchdog::arm(const std::string& text, const std::string& recipe) {
  const std::lock_guard<std::mutex> lock(mutex_);
  text_ = &text;
  recipe_ = &recipe;
  armed_at_ = std::chrono::steady_clock::now();
}

void InputWatchdog::disarm() {
  const std::lock_guard<std::mutex> lock(mutex_);
  text_ = nullptr;
  recipe_ = nullptr;
}

void InputWatchdog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, std::chrono::milliseconds(100));
    if (text_ != nullptr && std::chrono::steady_clock::now() - armed_at_ > limit_) {
      abortWithInput();
    }
  }
}

void InputWatchdog::abortWithInput() const {
  std::ofstream(dump_file_, std::ios::binary) << *text_;
  std::cerr << "fuzz input still running after " << limit_.count() << " ms (" << *recipe_
            << "), written to " << dump_file_ << std::endl;
  std::abort();
}

}  // namespace testing
}  // namespace rrt_replanner
