// apps/line_writer: the live lines actors print, written by a thread of their own.
#include "../../apps/line_writer.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <condition_variable>
#include <future>
#include <mutex>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

using teamtree::cli::line_writer;

namespace {

// An output that blocks until opened, as a pipe whose reader has stopped reading.
class gated_buf : public std::stringbuf {
 public:
  void open() {
    std::lock_guard<std::mutex> g(m_);
    open_ = true;
    cv_.notify_all();
  }

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    wait_open();
    return std::stringbuf::xsputn(s, n);
  }
  int_type overflow(int_type c) override {
    wait_open();
    return std::stringbuf::overflow(c);
  }

 private:
  void wait_open() {
    std::unique_lock<std::mutex> g(m_);
    cv_.wait(g, [this] { return open_; });
  }
  std::mutex m_;
  std::condition_variable cv_;
  bool open_ = false;
};

}  // namespace

TEST_CASE("line_writer/lines from many threads arrive whole and in each thread's order", "[line_writer]") {
  std::ostringstream out;
  {
    line_writer w(out);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&w, t] {
        for (int i = 0; i < 5000; ++i) w.write("t" + std::to_string(t) + " " + std::to_string(i) + "\n");
      });
    for (auto& th : threads) th.join();
    w.flush();
    // flush returned: everything queued is out, before the writer ends.
    std::string text = out.str();
    CHECK(std::count(text.begin(), text.end(), '\n') == 20000);
  }
  std::istringstream in(out.str());
  std::vector<int> next(4, 0);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    int t = line[1] - '0';
    REQUIRE(t >= 0);
    REQUIRE(t < 4);
    CHECK(line == "t" + std::to_string(t) + " " + std::to_string(next[static_cast<size_t>(t)]++));
    ++lines;
  }
  CHECK(lines == 20000);
}

TEST_CASE("line_writer/a caller never waits for an output that is blocked", "[line_writer]") {
  gated_buf buf;
  std::ostream out(&buf);
  auto w = std::make_unique<line_writer>(out);
  auto writes = std::async(std::launch::async, [&] {
    for (int i = 0; i < 1000; ++i) w->write("line " + std::to_string(i) + "\n");
  });
  // The writer thread is stuck in the output; the 1,000 writes still return.
  REQUIRE(writes.wait_for(std::chrono::seconds(30)) == std::future_status::ready);
  buf.open();
  w->flush();
  CHECK(buf.str().rfind("line 999\n") != std::string::npos);
  w.reset();  // ends with nothing left
  std::string text = buf.str();
  CHECK(std::count(text.begin(), text.end(), '\n') == 1000);
}

TEST_CASE("line_writer/what is queued at its end is written", "[line_writer]") {
  std::ostringstream out;
  {
    line_writer w(out);
    for (int i = 0; i < 100; ++i) w.write("x\n");
  }
  std::string want;
  for (int i = 0; i < 100; ++i) want += "x\n";
  CHECK(out.str() == want);
}
