#pragma once

#include <optional>
#include <string_view>

namespace reachgraph::server {

/// Where a job is in its life: queued -> running -> succeeded or failed;
/// queued or running -> cancelled; running -> queued when a shutdown or a
/// crash left it unfinished.
enum class JobStatus { kQueued, kRunning, kSucceeded, kFailed, kCancelled };

/// The word the API and the store's status column use.
const char* jobStatusName(JobStatus status);
/// The status a word names; nullopt for any other word.
std::optional<JobStatus> jobStatusFromName(std::string_view name);
/// Succeeded, failed or cancelled: it will not change again.
inline bool isFinal(JobStatus status) {
  return status != JobStatus::kQueued && status != JobStatus::kRunning;
}

}  // namespace reachgraph::server
