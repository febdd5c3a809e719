// A case's status in the queue, the one set of names the store, the API and the metrics
// use. queued -> running -> succeeded | failed | cancelled; a queued case can also be
// cancelled before it runs. An executor that hands a case to a scheduler keeps it queued
// while the scheduler holds it pending (docs/cluster.md).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace aeroel::db {

enum class JobStatus { Queued, Running, Succeeded, Failed, Cancelled };

inline constexpr std::array<JobStatus, 5> kJobStatuses = {
    JobStatus::Queued, JobStatus::Running, JobStatus::Succeeded, JobStatus::Failed,
    JobStatus::Cancelled};

// "queued", "running", ...: the names in the database, the API and the metrics.
std::string_view name(JobStatus s);
std::optional<JobStatus> parse_job_status(std::string_view text);
bool is_finished(JobStatus s);

}  // namespace aeroel::db
