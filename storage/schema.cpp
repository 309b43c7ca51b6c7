#include "storage/schema.hpp"

#include <string>

namespace repose::storage {

const std::vector<std::string_view>& migrations() {
  static const std::vector<std::string_view> kMigrations = {
      // 1: jobs and their queue states, AoR series, steady-state results, model versions,
      // measurements, sweeps. Times are ISO-8601 UTC text.
      R"sql(
CREATE TABLE sweeps (
  id           INTEGER PRIMARY KEY,
  kind         TEXT NOT NULL,              -- grid | sobol | adaptive | ...
  request_json TEXT NOT NULL,              -- the POST /v1/sweeps body
  created_at   TEXT NOT NULL
);
CREATE TABLE jobs (
  id               INTEGER PRIMARY KEY,
  request_json     TEXT NOT NULL,          -- the spec as posted (kept as sent; runs use spec_json)
  spec_json        TEXT NOT NULL,          -- full resolved spec (spec::spec_to_json)
  spec_hash        TEXT NOT NULL,          -- spec::spec_hash, for de-duplication
  preset           TEXT NOT NULL,          -- fidelity: a preset name (spec/presets.hpp)
  status           TEXT NOT NULL CHECK (status IN ('queued','running','done','failed','cancelled')),
  progress         REAL NOT NULL DEFAULT 0, -- 0..1
  eta_s            REAL,
  phase            TEXT,                   -- pending | fill | settle | rotate while running
  current_aor_deg  REAL,
  steady           INTEGER NOT NULL DEFAULT 0,
  attempts         INTEGER NOT NULL DEFAULT 0, -- runs interrupted by a server crash
  error            TEXT,
  cancel_requested INTEGER NOT NULL DEFAULT 0,
  created_at       TEXT NOT NULL,
  started_at       TEXT,
  finished_at      TEXT,
  updated_at       TEXT NOT NULL
);
CREATE INDEX jobs_status ON jobs(status, id);
CREATE INDEX jobs_hash ON jobs(spec_hash);
CREATE TABLE sweep_jobs (
  sweep_id INTEGER NOT NULL REFERENCES sweeps(id),
  job_id   INTEGER NOT NULL REFERENCES jobs(id),
  PRIMARY KEY (sweep_id, job_id)
) WITHOUT ROWID;
CREATE TABLE series (
  job_id  INTEGER NOT NULL REFERENCES jobs(id) ON DELETE CASCADE,
  idx     INTEGER NOT NULL,
  t_s     REAL NOT NULL,                   -- rotation time
  aor_deg REAL NOT NULL,
  PRIMARY KEY (job_id, idx)
) WITHOUT ROWID;
CREATE TABLE results (
  id               INTEGER PRIMARY KEY,
  job_id           INTEGER UNIQUE REFERENCES jobs(id),  -- NULL for imported results
  source           TEXT NOT NULL,          -- engine | import:<tag>
  preset           TEXT NOT NULL,          -- fidelity; fits never mix presets
  mu_s             REAL NOT NULL,
  mu_r             REAL NOT NULL,
  rpm              REAL NOT NULL,
  drum_diameter_m  REAL NOT NULL,
  aor_mean_deg     REAL NOT NULL,
  aor_std_deg      REAL NOT NULL,
  steady_from_s    REAL,
  steady_to_s      REAL,
  steady           INTEGER NOT NULL,
  n_particles      INTEGER,
  wall_time_s      REAL,
  particle_steps_per_s REAL,
  engine_version   TEXT NOT NULL,          -- repose version that computed it, or the import tag
  contact_law      TEXT NOT NULL,          -- contact-law name and version
  spec_json        TEXT,
  created_at       TEXT NOT NULL
);
CREATE INDEX results_preset ON results(preset, id);
CREATE TABLE model_versions (
  id               INTEGER PRIMARY KEY,    -- the model version (0 is the built-in paper model)
  preset           TEXT NOT NULL,
  form             TEXT NOT NULL,
  coefficients_json TEXT NOT NULL,
  covariance_json  TEXT NOT NULL,
  stderr_json      TEXT NOT NULL,
  chi2_dof         REAL NOT NULL,
  n                INTEGER NOT NULL,
  domain_json      TEXT NOT NULL,
  result_ids_json  TEXT NOT NULL,          -- results used by the fit
  model_json       TEXT NOT NULL,          -- the whole fitted model (model::model_to_json)
  fitted_at        TEXT NOT NULL
);
CREATE TABLE measurements (
  id               INTEGER PRIMARY KEY,
  material         TEXT NOT NULL,
  rpm              REAL NOT NULL,
  aor_deg          REAL NOT NULL,
  aor_std_deg      REAL,
  drum_diameter_m  REAL,
  source           TEXT NOT NULL,
  created_at       TEXT NOT NULL
);
)sql",
      // 2 (closed loop, issue 6): named measured datasets with arbitrary columns, kept as the
      // posted document and re-parsed by model/measurements_csv; model extensions found on them
      // with their before/after figures.
      R"sql(
CREATE TABLE measurement_datasets (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  format      TEXT NOT NULL,               -- csv | json
  body        TEXT NOT NULL,               -- the dataset as posted
  n           INTEGER NOT NULL,
  columns_json TEXT NOT NULL,              -- {"covariates":[..],"labels":[..]}
  created_at  TEXT NOT NULL
);
CREATE TABLE model_extensions (
  id               INTEGER PRIMARY KEY,
  dataset_id       INTEGER NOT NULL REFERENCES measurement_datasets(id),
  baseline         TEXT NOT NULL,
  term             TEXT NOT NULL,
  model_version_id INTEGER REFERENCES model_versions(id),
  before_json      TEXT NOT NULL,
  after_json       TEXT NOT NULL,
  diagnosis_json   TEXT NOT NULL,
  created_at       TEXT NOT NULL
);
)sql",
      // 3: the measurements table of migration 1 was never used; measured data lives in
      // measurement_datasets.
      R"sql(
DROP TABLE measurements;
)sql",
      // 4 (issue 15): where a running job runs when that is outside this process (a Slurm job
      // id), so that a restarted daemon re-attaches to it instead of running it again.
      R"sql(
ALTER TABLE jobs ADD COLUMN executor_ref TEXT;
)sql",
      // 5 (issue 16): the error of a result's mean AoR, which the fit weights by: for an engine
      // run the standard error from the steady window's autocorrelation, for an import the
      // stated aor_sd_deg. NULL for rows made before (the fit then uses aor_std_deg).
      R"sql(
ALTER TABLE results ADD COLUMN aor_sd_deg REAL;
)sql",
      // 6 (issue 18): the latest particle state of each job, for the dashboard's picture of the
      // bed: the drum's cross-section (x, z), radius and speed of every particle as four arrays
      // of float32 (the host's byte order) in one BLOB, 16 bytes a particle. One row per job,
      // replaced by each newer state.
      R"sql(
CREATE TABLE job_snapshots (
  job_id          INTEGER PRIMARY KEY REFERENCES jobs(id) ON DELETE CASCADE,
  t_s             REAL NOT NULL,           -- rotation time of the state
  drum_diameter_m REAL NOT NULL,
  n_particles     INTEGER NOT NULL,
  particles       BLOB NOT NULL,           -- x_m[n], z_m[n], radius_m[n], speed_m_s[n] (float32)
  updated_at      TEXT NOT NULL
);
)sql",
      // 7 (issue 16): warm starts. A job may ask to rotate on from the flowing state of the
      // nearest finished job of its branch (same spec but friction and speed) instead of its bed
      // at rest; its result names the job it branched from (NULL: it started cold).
      R"sql(
ALTER TABLE jobs ADD COLUMN warm_start INTEGER NOT NULL DEFAULT 0;
ALTER TABLE results ADD COLUMN warm_start_job_id INTEGER REFERENCES jobs(id);
)sql",
      // 8 (issue 34): a job's campaign label (NULL: none), and the idempotency keys of POST
      // /v1/jobs and POST /v1/sweeps: the request each first came with (its canonical JSON) and
      // the job or sweep it answered with, kept 24 h (storage/idempotency.hpp).
      R"sql(
ALTER TABLE jobs ADD COLUMN label TEXT;
CREATE INDEX jobs_label ON jobs(label, id);
CREATE TABLE idempotency_keys (
  scope      TEXT NOT NULL,                -- jobs | sweeps
  key        TEXT NOT NULL,                -- the Idempotency-Key header
  request    TEXT NOT NULL,                -- the request it came with, canonical JSON
  target_id  INTEGER NOT NULL,             -- the job or sweep it answered with
  created_at TEXT NOT NULL,
  PRIMARY KEY (scope, key)
) WITHOUT ROWID;
)sql",
  };
  return kMigrations;
}

int migrate(Connection& connection) {
  const auto& all = migrations();
  int version = 0;
  {
    Statement query(connection.handle(), "PRAGMA user_version");
    if (query.step()) version = static_cast<int>(query.column_int(0));
  }
  if (version > static_cast<int>(all.size())) {
    throw StorageError("database schema version " + std::to_string(version) +
                       " is newer than this build knows (" + std::to_string(all.size()) + ")");
  }
  for (int next = version + 1; next <= static_cast<int>(all.size()); ++next) {
    Transaction tx(connection);
    connection.exec(all[static_cast<std::size_t>(next - 1)]);
    connection.exec("PRAGMA user_version = " + std::to_string(next));
    tx.commit();
    version = next;
  }
  return version;
}

}  // namespace repose::storage
