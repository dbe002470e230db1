// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace aerocalc::server {

/// Configure spdlog: the default logger for service messages and an "access"
/// logger for one line per request, both on stdout, as text or as one JSON
/// object per line. `level`: trace|debug|info|warn|error|off.
void setup_logging(const std::string& level, const std::string& format);

/// One answered request.
struct AccessRecord {
  std::string request_id;
  std::string method;
  std::string path;
  int status = 0;
  long long microseconds = 0;
  std::string cache;  ///< hit | miss | bypass | "-" (not a computation)
  std::string remote;
};

void log_access(const AccessRecord& record);

/// Write out every queued line and stop the logging thread (at exit).
void shutdown_logging();

}  // namespace aerocalc::server
