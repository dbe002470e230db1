// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

namespace aerocalc::server {

/// Request counters and latency histograms, written as Prometheus text.
/// Routes are known up front (the route table), so their histograms are
/// fixed arrays of atomics; counts by status sit behind a small mutex.
class Metrics {
 public:
  /// Upper bounds of the latency buckets [s].
  static constexpr std::array<double, 14> kBuckets = {0.00005, 0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005,
                                                      0.01,    0.025,  0.05,    0.1,   0.25,   0.5,   1.0};

  /// `routes`: every route label that will be recorded ("unmatched" is added).
  explicit Metrics(const std::vector<std::string>& routes);

  void request_started() { in_flight_.fetch_add(1, std::memory_order_relaxed); }
  /// A request has been answered.
  void request_finished(const std::string& route, const std::string& method, int status, double seconds);

  /// Extra lines (gauges and counters of other parts, e.g. the cache) are
  /// appended by the caller; this writes the request metrics.
  std::string prometheus_text() const;

 private:
  struct Histogram {
    std::array<std::atomic<std::uint64_t>, kBuckets.size() + 1> buckets{};  // last: +Inf
    std::atomic<std::uint64_t> count{0};
    std::atomic<std::uint64_t> sum_ns{0};
  };
  std::map<std::string, std::unique_ptr<Histogram>> histograms_;
  mutable std::mutex counts_mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> counts_;
  std::atomic<std::int64_t> in_flight_{0};
};

/// One Prometheus sample line with optional labels: name{k="v",...} value.
std::string prometheus_sample(const std::string& name, const std::vector<std::pair<std::string, std::string>>& labels,
                              double value);

}  // namespace aerocalc::server
