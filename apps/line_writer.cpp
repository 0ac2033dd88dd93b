#include "line_writer.hpp"

namespace teamtree::cli {

line_writer::line_writer(std::ostream& out, std::mutex* guard)
    : out_(out), guard_(guard), thread_([this] { run(); }) {}

line_writer::~line_writer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void line_writer::write(const std::string& lines) {
  bool wake;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queued_ += lines;
    wake = idle_;
  }
  if (wake) wake_.notify_one();  // only a sleeping writer costs the caller a wake-up
}

void line_writer::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  drained_.wait(lock, [this] { return queued_.empty() && !writing_; });
}

void line_writer::run() {
  std::string lines;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    idle_ = true;
    wake_.wait(lock, [this] { return !queued_.empty() || stop_; });
    idle_ = false;
    if (queued_.empty()) return;  // stopped, with everything written
    lines.clear();
    lines.swap(queued_);
    writing_ = true;
    lock.unlock();
    {
      std::unique_lock<std::mutex> g;
      if (guard_) g = std::unique_lock<std::mutex>(*guard_);
      out_ << lines << std::flush;
    }
    lock.lock();
    writing_ = false;
    if (queued_.empty()) drained_.notify_all();
  }
}

}  // namespace teamtree::cli
