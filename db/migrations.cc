#include "db/migrations.h"

namespace aeroel::db {

namespace {

// Times are milliseconds since the Unix epoch (UTC). A case's samples are the rows of its
// series, keyed by output step; `row` is the text the server stores (a CSV line today) and
// `series_header` on the case names its columns.
constexpr std::string_view kMigrations[] = {
    // 1: cases, samples, files.
    R"sql(
CREATE TABLE cases (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  name TEXT NOT NULL,
  kind TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
  case_json TEXT NOT NULL,
  progress REAL NOT NULL DEFAULT 0,
  created_ms INTEGER NOT NULL,
  started_ms INTEGER,
  finished_ms INTEGER,
  error TEXT,
  summary_json TEXT,
  series_header TEXT,
  attempts INTEGER NOT NULL DEFAULT 0,
  cancel_requested INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX cases_by_status ON cases (status, id);
CREATE TABLE samples (
  case_id INTEGER NOT NULL REFERENCES cases (id) ON DELETE CASCADE,
  step INTEGER NOT NULL,
  t REAL NOT NULL,
  row TEXT NOT NULL,
  PRIMARY KEY (case_id, step)
) WITHOUT ROWID;
CREATE TABLE files (
  case_id INTEGER NOT NULL REFERENCES cases (id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  content_type TEXT NOT NULL,
  body BLOB NOT NULL,
  PRIMARY KEY (case_id, name)
) WITHOUT ROWID;
)sql",
    // 2: the executor that took a case ('threads', 'slurm') and the scheduler's job id when
    // it went to one; a queued case with a job id is held by the scheduler (pending).
    R"sql(
ALTER TABLE cases ADD COLUMN executor TEXT;
ALTER TABLE cases ADD COLUMN job_id TEXT;
CREATE INDEX cases_by_job ON cases (job_id) WHERE job_id IS NOT NULL;
)sql",
    // 3: a case made of child cases (a flutter boundary's Mach points): the parent counts its
    // children and is never claimed; each child names its parent.
    R"sql(
ALTER TABLE cases ADD COLUMN parent_id INTEGER REFERENCES cases (id);
ALTER TABLE cases ADD COLUMN children INTEGER NOT NULL DEFAULT 0;
CREATE INDEX cases_by_parent ON cases (parent_id) WHERE parent_id IS NOT NULL;
)sql",
};

}  // namespace

std::span<const std::string_view> migrations() { return kMigrations; }

}  // namespace aeroel::db
