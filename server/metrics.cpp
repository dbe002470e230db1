// SPDX-License-Identifier: MIT
#include "metrics.hpp"

#include <charconv>
#include <cmath>

namespace aerocalc::server {
namespace {

std::string escape_label(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

}  // namespace

std::string prometheus_sample(const std::string& name, const std::vector<std::pair<std::string, std::string>>& labels,
                              double value) {
  std::string line = name;
  if (!labels.empty()) {
    line += '{';
    for (std::size_t i = 0; i < labels.size(); ++i)
      line += (i ? "," : "") + labels[i].first + "=\"" + escape_label(labels[i].second) + '"';
    line += '}';
  }
  return line + ' ' + number(value) + '\n';
}

Metrics::Metrics(const std::vector<std::string>& routes) {
  for (const auto& r : routes) histograms_.try_emplace(r, std::make_unique<Histogram>());
  histograms_.try_emplace("unmatched", std::make_unique<Histogram>());
}

void Metrics::request_finished(const std::string& route, const std::string& method, int status, double seconds) {
  in_flight_.fetch_sub(1, std::memory_order_relaxed);
  auto it = histograms_.find(route);
  if (it == histograms_.end()) it = histograms_.find("unmatched");
  Histogram& h = *it->second;
  std::size_t bucket = 0;
  while (bucket < kBuckets.size() && seconds > kBuckets[bucket]) ++bucket;
  h.buckets[bucket].fetch_add(1, std::memory_order_relaxed);
  h.count.fetch_add(1, std::memory_order_relaxed);
  h.sum_ns.fetch_add(static_cast<std::uint64_t>(seconds * 1e9), std::memory_order_relaxed);
  std::lock_guard lock(counts_mutex_);
  ++counts_[{it->first, method, status}];
}

std::string Metrics::prometheus_text() const {
  std::string out;
  out += "# HELP aerocalc_requests_total Requests answered, by route, method and status.\n"
         "# TYPE aerocalc_requests_total counter\n";
  {
    std::lock_guard lock(counts_mutex_);
    for (const auto& [key, count] : counts_) {
      const auto& [route, method, status] = key;
      out += prometheus_sample("aerocalc_requests_total",
                               {{"route", route}, {"method", method}, {"status", std::to_string(status)}},
                               static_cast<double>(count));
    }
  }
  out += "# HELP aerocalc_request_duration_seconds Time from request headers read to response written.\n"
         "# TYPE aerocalc_request_duration_seconds histogram\n";
  for (const auto& [route, h] : histograms_) {
    std::uint64_t cumulative = 0;
    for (std::size_t b = 0; b <= kBuckets.size(); ++b) {
      cumulative += h->buckets[b].load(std::memory_order_relaxed);
      const double le = b < kBuckets.size() ? kBuckets[b] : INFINITY;
      out += prometheus_sample("aerocalc_request_duration_seconds_bucket", {{"route", route}, {"le", number(le)}},
                               static_cast<double>(cumulative));
    }
    out += prometheus_sample("aerocalc_request_duration_seconds_sum", {{"route", route}},
                             static_cast<double>(h->sum_ns.load(std::memory_order_relaxed)) * 1e-9);
    out += prometheus_sample("aerocalc_request_duration_seconds_count", {{"route", route}},
                             static_cast<double>(h->count.load(std::memory_order_relaxed)));
  }
  out += "# HELP aerocalc_requests_in_flight Requests being processed now.\n"
         "# TYPE aerocalc_requests_in_flight gauge\n";
  out += prometheus_sample("aerocalc_requests_in_flight", {},
                           static_cast<double>(in_flight_.load(std::memory_order_relaxed)));
  return out;
}

}  // namespace aerocalc::server
