#pragma once
// A stub OpenAI-compatible chat server on 127.0.0.1 (cpp-httplib), started by a test: it
// answers POST /v1/chat/completions with the content, HTTP status or delay the test sets, and
// keeps what it received (bodies, Authorization headers) for the test to inspect.

#include <httplib.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tts::endpoint::testing {

class StubChatServer {
 public:
  StubChatServer() {
    server_.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      Behaviour b;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        bodies_.push_back(req.body);
        authorizations_.push_back(req.get_header_value("Authorization"));
        b = behaviour_;
      }
      if (b.delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(b.delay_ms));
      res.status = b.status;
      if (!b.raw_body.empty()) {
        res.set_content(b.raw_body, "application/json");
        return;
      }
      nlohmann::json reply = {{"choices", {{{"message", {{"role", "assistant"}, {"content", b.content}}}}}}};
      res.set_content(reply.dump(), "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~StubChatServer() {
    server_.stop();
    thread_.join();
  }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_); }

  struct Behaviour {
    std::string content = "on";
    int status = 200;
    int delay_ms = 0;
    std::string raw_body;  // replaces the chat completion when set
  };
  void Set(const Behaviour& b) {
    std::lock_guard<std::mutex> lock(mutex_);
    behaviour_ = b;
  }
  std::vector<std::string> bodies() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bodies_;
  }
  std::vector<std::string> authorizations() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return authorizations_;
  }

 private:
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  mutable std::mutex mutex_;
  Behaviour behaviour_;
  std::vector<std::string> bodies_, authorizations_;
};

}  // namespace tts::endpoint::testing
