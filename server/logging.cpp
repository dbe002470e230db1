// SPDX-License-Identifier: MIT
#include "logging.hpp"

#include <memory>

#include <nlohmann/json.hpp>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace aerocalc::server {
namespace {

bool g_json = false;
std::shared_ptr<spdlog::logger> g_access;  // set once by setup_logging, before serving

// %* : the message as the inside of a JSON string (escaped).
class JsonEscapedMessage : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    std::string text(msg.payload.data(), msg.payload.size());
    std::string quoted = nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    dest.append(quoted.data() + 1, quoted.data() + quoted.size() - 1);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<JsonEscapedMessage>(); }
};

// stdout through a 64 KiB stdio buffer, flushed by flush() (spdlog's
// periodic flusher, every second) instead of after every line as spdlog's
// stdout sinks do: a write syscall per request under one mutex costs the
// whole server latency (bench/README.md, --access-log false vs true). The
// lock is held only to format into the buffer.
class BufferedStdoutSink : public spdlog::sinks::base_sink<std::mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t line;
    formatter_->format(msg, line);
    std::fwrite(line.data(), 1, line.size(), stdout);
  }
  void flush_() override { std::fflush(stdout); }
};

void set_pattern(spdlog::logger& logger, const std::string& pattern) {
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<JsonEscapedMessage>('*').set_pattern(pattern);
  logger.set_formatter(std::move(formatter));
}

// Service messages: few, written and flushed at once (tests and operators
// read the "listening on" line the moment it is logged).
std::shared_ptr<spdlog::logger> make_service_logger(const std::string& pattern) {
  auto logger = std::make_shared<spdlog::logger>("aerocalc", std::make_shared<spdlog::sinks::stdout_sink_mt>());
  set_pattern(*logger, pattern);
  return logger;
}

// Access lines: one per request, formatted by the worker into the buffer.
// (An async logger was tried: its queue wakes the logging thread with a futex
// call per line and was slower here.)
std::shared_ptr<spdlog::logger> make_access_logger(const std::string& pattern) {
  static char buffer[1 << 16];
  std::setvbuf(stdout, buffer, _IOFBF, sizeof buffer);
  auto logger = std::make_shared<spdlog::logger>("access", std::make_shared<BufferedStdoutSink>());
  set_pattern(*logger, pattern);
  return logger;
}

}  // namespace

void setup_logging(const std::string& level, const std::string& format) {
  g_json = format == "json";
  const std::string time = "%Y-%m-%dT%H:%M:%S.%f%z";
  auto service = make_service_logger(
                             g_json ? R"({"time":")" + time + R"(","level":"%l","message":"%*"})"
                                    : "[" + time + "] [%l] %v");
  // Access lines carry their own fields: in JSON mode %v is a list of members.
  auto access = make_access_logger(
                            g_json ? R"({"time":")" + time + R"(","level":"%l","type":"access",%v})"
                                   : "[" + time + "] [access] %v");
  const auto lvl = spdlog::level::from_str(level);
  service->set_level(lvl);
  access->set_level(lvl);
  service->flush_on(spdlog::level::info);
  access->flush_on(spdlog::level::warn);
  spdlog::drop_all();
  spdlog::register_logger(access);
  g_access = access;
  spdlog::set_default_logger(service);
  spdlog::flush_every(std::chrono::seconds(1));
}

void log_access(const AccessRecord& r) {
  const auto& access = g_access ? g_access : spdlog::default_logger();
  if (!access->should_log(spdlog::level::info)) return;
  if (g_json) {
    nlohmann::json fields = {{"request_id", r.request_id}, {"method", r.method}, {"path", r.path},
                             {"status", r.status},         {"us", r.microseconds}, {"cache", r.cache},
                             {"remote", r.remote}};
    std::string members = fields.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    access->info(std::string_view(members).substr(1, members.size() - 2));
  } else {
    access->info("{} {} {} {} {}us cache={} {}", r.request_id, r.method, r.path, r.status, r.microseconds, r.cache,
                 r.remote);
  }
}

void shutdown_logging() {
  g_access.reset();
  spdlog::shutdown();
}

}  // namespace aerocalc::server
