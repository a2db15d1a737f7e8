#pragma once

#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace reachgraph::server {

/// The counters /metrics adds to the store's job counts: HTTP requests by
/// route template and status (never a job id as a label), and a histogram
/// of planning time. Shared by the HTTP threads and the workers.
class ServiceMetrics {
 public:
  void countRequest(const std::string& route, int status) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++requests_[{route, status}];
  }
  /// A connection given up on before its request was whole (too slow, too
  /// large, too many).
  void countRefusal(const std::string& reason) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++refusals_[reason];
  }
  void observePlanning(double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < kBounds.size(); ++i)
      if (seconds <= kBounds[i]) ++buckets_[i];
    ++count_;
    sum_ += seconds;
  }
  /// Prometheus text for both.
  std::string text() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string out =
        "# HELP reachgraph_http_requests_total HTTP requests by route and status.\n"
        "# TYPE reachgraph_http_requests_total counter\n";
    for (const auto& [key, count] : requests_) {
      out += "reachgraph_http_requests_total{route=\"" + key.first + "\",status=\"" +
             std::to_string(key.second) + "\"} " + std::to_string(count) + "\n";
    }
    out +=
        "# HELP reachgraph_http_refused_total Connections cut off before their request was whole, "
        "by reason.\n"
        "# TYPE reachgraph_http_refused_total counter\n";
    for (const auto& [reason, count] : refusals_)
      out += "reachgraph_http_refused_total{reason=\"" + reason + "\"} " + std::to_string(count) +
             "\n";
    out +=
        "# HELP reachgraph_planning_seconds Time a worker spent planning a job.\n"
        "# TYPE reachgraph_planning_seconds histogram\n";
    for (std::size_t i = 0; i < kBounds.size(); ++i) {
      out += "reachgraph_planning_seconds_bucket{le=\"" + format(kBounds[i]) + "\"} " +
             std::to_string(buckets_[i]) + "\n";
    }
    out += "reachgraph_planning_seconds_bucket{le=\"+Inf\"} " + std::to_string(count_) + "\n";
    out += "reachgraph_planning_seconds_sum " + format(sum_) + "\n";
    out += "reachgraph_planning_seconds_count " + std::to_string(count_) + "\n";
    return out;
  }

 private:
  static std::string format(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
  }
  inline static const std::vector<double> kBounds = {0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100, 300};
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, long> requests_;
  std::map<std::string, long> refusals_;
  std::vector<long> buckets_ = std::vector<long>(kBounds.size(), 0);
  long count_ = 0;
  double sum_ = 0.0;
};

}  // namespace reachgraph::server
