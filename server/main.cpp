// SPDX-License-Identifier: MIT
// aerocalc-server: flags → logging → cache → HTTP until SIGINT/SIGTERM.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <pthread.h>
#include <thread>

#include <spdlog/spdlog.h>

#include "aerocalc/api/api.hpp"
#include "aerocalc/version.hpp"
#include "config.hpp"
#include "http_server.hpp"
#include "logging.hpp"
#include "result_cache.hpp"

extern char** environ;

int main(int argc, char** argv) {
  using namespace aerocalc::server;
  std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  const ParsedConfig parsed = parse_config(args, env);
  if (!parsed.config) {
    (parsed.exit_code == 0 ? std::cout : std::cerr) << parsed.message;
    return parsed.exit_code;
  }
  const Config& config = *parsed.config;
  // Block the stop signals in every thread (so before any is started, spdlog's
  // flusher included); one thread waits for them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  setup_logging(config.log_level, config.log_format);


  try {
    aerocalc::api::Api api;
    ResultCache cache({config.db, static_cast<std::int64_t>(config.cache_max_mb) << 20, 4, 0});
    HttpServer server(config, api, cache);
    const int port = server.bind();

    std::atomic<bool> signalled{false}, returned{false};
    std::thread waiter([&] {
      int signal = 0;
      sigwait(&stop_signals, &signal);
      signalled = true;
      if (!returned)
        spdlog::info("received {}: finishing in-flight requests, then stopping", signal == SIGINT ? "SIGINT" : "SIGTERM");
      // A signal that lands before run() has started listening would be lost
      // on a single stop(): repeat until run() has returned.
      while (!returned) {
        server.stop();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    spdlog::info("aerocalc-server {} listening on http://{}:{} (threads {}, db {}, cache {})", aerocalc::kEngineVersion,
                 config.host, port, config.effective_threads(), config.db, cache.status());
    spdlog::default_logger()->flush();
    server.run();
    // run() returned: either stopped by the waiter, or the listener failed.
    returned = true;
    if (!signalled) pthread_kill(waiter.native_handle(), SIGTERM);
    waiter.join();
    spdlog::info("stopped");
  } catch (const std::exception& e) {
    spdlog::critical("aerocalc-server cannot start: {}", e.what());
    shutdown_logging();
    return 1;
  }
  shutdown_logging();
  return 0;
}
