#include "server/job_status.h"

namespace reachgraph::server {

namespace {

constexpr JobStatus kAll[] = {JobStatus::kQueued, JobStatus::kRunning, JobStatus::kSucceeded,
                              JobStatus::kFailed, JobStatus::kCancelled};

}  // namespace

const char* jobStatusName(JobStatus status) {
  switch (status) {
    case JobStatus::kQueued:
      return "queued";
    case JobStatus::kRunning:
      return "running";
    case JobStatus::kSucceeded:
      return "succeeded";
    case JobStatus::kFailed:
      return "failed";
    case JobStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

std::optional<JobStatus> jobStatusFromName(std::string_view name) {
  for (JobStatus status : kAll)
    if (name == jobStatusName(status)) return status;
  return std::nullopt;
}

}  // namespace reachgraph::server
