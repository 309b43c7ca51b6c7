"""Client for the Repose HTTP API 0.1.0, generated from its OpenAPI document by
examples/generate_client.py: do not edit. Regenerate against a running server with
    python3 examples/generate_client.py --url http://127.0.0.1:8080 > examples/repose_client.py
Each method returns the decoded JSON answer (text for CSV, HTML and metrics answers) and raises
ApiError for an error answer (ServiceUnreachable, a kind of ApiError, when the service does not
answer at all). Standard library only; one Client may be shared by threads.
"""
import json
import urllib.error
import urllib.parse
import urllib.request

DEFAULT_URL = 'http://127.0.0.1:8080'


class ApiError(Exception):
    """An error answer of the service: HTTP status, code, message and the field at fault."""

    def __init__(self, status, code, message, field=None):
        super().__init__(f"{status} {code}: {message}")
        self.status, self.code, self.message, self.field = status, code, message, field


class ServiceUnreachable(ApiError):
    """No answer from the service at all: connection refused, host unknown, timed out or dropped.
    status is None, code "unreachable", and url the request's."""

    def __init__(self, base_url, method, path, reason):
        reason = getattr(reason, "strerror", None) or str(reason)
        message = (f"cannot reach the Repose service at {base_url} ({method} {path}): "
                   f"{reason}")
        Exception.__init__(self, message)
        self.status, self.code, self.message, self.field = None, "unreachable", message, None
        self.url = base_url + path


class Client:
    """The service at `base_url`; `token` is sent as a bearer token on every request (a server
    started with --token-file needs it on POST and DELETE)."""

    def __init__(self, base_url=DEFAULT_URL, token=None, timeout=60.0):
        self.base_url = base_url.rstrip("/")
        self.token = token
        self.timeout = timeout

    def _call(self, method, path, query=None, body=None, content_type=None, accept=None,
              headers=None):
        pairs = []
        for name, value in (query or {}).items():
            if value is None:
                continue
            pairs.append((name, ("true" if value else "false") if isinstance(value, bool)
                          else str(value)))
        url = self.base_url + path + ("?" + urllib.parse.urlencode(pairs) if pairs else "")
        data = None
        headers = dict({"Accept": accept or "application/json"},
                       **{k: v for k, v in (headers or {}).items() if v is not None})
        if body is not None:
            content_type = content_type or "application/json"
            data = (json.dumps(body) if content_type == "application/json" else body).encode()
            headers["Content-Type"] = content_type
        if self.token:
            headers["Authorization"] = "Bearer " + self.token
        request = urllib.request.Request(url, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as answer:
                text = answer.read().decode()
                kind = answer.headers.get("Content-Type", "")
        except urllib.error.HTTPError as e:
            text = e.read().decode()
            try:
                error = json.loads(text)["error"]
            except (ValueError, KeyError, TypeError):
                raise ApiError(e.code, "http_error", text or e.reason) from None
            raise ApiError(e.code, error.get("code"), error.get("message"),
                           error.get("field")) from None
        except (urllib.error.URLError, OSError) as e:  # HTTPError, an answer, is caught above
            raise ServiceUnreachable(self.base_url, method, path,
                                     getattr(e, "reason", e)) from None
        return json.loads(text) if kind.startswith("application/json") else text

    def get_root(self):
        """The dashboard (web/index.html): jobs and sweeps, one job's AoR trace and bed, the
        model's surface and intervals, measurements and diagnosis.

        Fed by the public routes only; its scripts and the plotting library are /assets/{name}.

        GET /

        Returns:
            text/html text (str)

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/")

    def get_asset(self, name, *, accept='text/css'):
        """A file of the dashboard: its scripts, style sheet and the vendored plotting library
        (Observable Plot, d3).

        Served from the binary with an ETag and Cache-Control: no-cache.

        GET /assets/{name}

        Args:
            name (str, required): the resource's name (an unknown one is a 404)
            accept: the answer's media type, one of text/css, text/javascript

        Returns:
            text/css text (str); text/javascript text (str)

        Raises:
            ApiError: 403, 404, or any other error status
        """
        return self._call("GET", f"/assets/{urllib.parse.quote(str(name), safe='')}",
                          accept=accept)

    def get_metrics(self):
        """Prometheus metrics: jobs by status, queue depth, request counts and latency, engine
        particle-steps/s.

        GET /metrics

        Returns:
            text/plain text (str)

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/metrics")

    def get_openapi_json(self):
        """This document (OpenAPI 3.1).

        GET /openapi.json

        Returns:
            OpenApiDocument (dict): info, openapi, paths

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/openapi.json")

    def post_calibrate(self, body):
        """Friction locus and chosen (mu_s, mu_r) from AoR measured at several speeds.

        The measurements come as a list (in the drum of drum_diameter_m, default the preset's) or
        as a stored dataset's name (each row in its own drum); exactly one of the two.
        model_version pins the model (0: the paper model). warnings says what makes the result
        weak: a single measurement leaves dof 0, so nothing tests it.

        POST /v1/calibrate

        Args:
            body: the request body, as
                application/json (dict): a JSON object
                    dataset (str matching ^[A-Za-z0-9._-]{1,64}$): a stored measured dataset (POST
                        /v1/measurements) to calibrate from instead of measurements: its rows'
                        speed, aor_deg, aor_sd_deg (default 0.5 when it has none), drum_diameter_m
                        and covariates; its mu_s and mu_r are what is found, not read
                    drum_diameter_m (float in [0.01, 10]): drum diameter, m; default the preset's
                        drum (paper 0.14, quick 0.14, coarse 0.14, tiny 0.08)
                    measurements (list[dict], at most 10000 items): AoR measured at drum speeds, in
                        the drum of drum_diameter_m
                    model_version (int in [0, 9007199254740992]): answer with this stored version
                        (0: the paper model) instead of the preset's current one; 404 when unknown
                    preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the
                        fidelity whose current model answers
                    prior_mu_s (float in [0.05, 1], default 0.8): the sliding friction to choose on
                        the locus, inside the searched mu_s range (as `repose calibrate
                        --prior-mu-s`)

        Returns:
            Calibration (dict): chi2_min, chosen, dataset, dof, found, friction_factor,
                friction_factor_se, identifiability, locus, model_version, n, preset,
                prior_on_locus, separable, warnings

        Raises:
            ApiError: 400, 403, 404, 413, 415, 422, or any other error status
        """
        return self._call("POST", "/v1/calibrate", body=body, content_type='application/json')

    def get_diagnosis(self, *, dataset=None, results=None, baseline=None, preset=None, alpha=None,
                      exclude_outliers=None):
        """Residual diagnosis of a stored dataset: the effects the model lacks, accepted one at a
        time, what remains, and outlying rows.

        By default against the model the preset answers predictions with (baseline current). Every
        answer compares the data with that serving model (serving: its version, error and a refit
        of its free parameters) and says what to do next in words, with the request that does it
        (next_step: extend, refit, calibrate or none). Refused with 422 too_costly (field dataset)
        before any fit when the dataset would need more than 2500 candidate tests or 250000
        row-fits (rows x (tests + rows)). Stops when its client closes the connection; answers 503
        cancelled when the server stops first.

        GET /v1/diagnosis

        Args:
            dataset (str): a stored dataset's name (this or results is required)
            results (str, one of "paper", "quick", "coarse", "tiny"): diagnose the stored results
                of this preset instead of a dataset: the model's own simulations as the data
            baseline (str, one of "current", "refit", "paper", "paper-table4", default "current"):
                the model the residuals are taken from: current (default: the model the preset
                answers predictions with, held fixed), refit (the base form refit to the data), or
                a reference model held fixed. Every answer also compares the data with the serving
                model (serving) whatever the baseline
            preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the preset
                `current` means, and the one an extension is stored for
            alpha (float in [1e-09, 0.5], default 0.01): family-wise false-discovery probability
            exclude_outliers (bool, default false): diagnose again without the rows whose residual
                from the final model lies beyond 4 robust standard deviations (listed in outliers,
                their rows in excluded_rows)

        Returns:
            Diagnosis (dict): after, baseline, baseline_free, before, candidates, criteria,
                dataset, effect, effects, excluded_rows, model, n, next_step, outliers, remaining,
                result_ids, results, serving, skipped_constant, steps, verdict

        Raises:
            ApiError: 400, 403, 404, 422, 503, or any other error status
        """
        query = {
            "dataset": dataset,
            "results": results,
            "baseline": baseline,
            "preset": preset,
            "alpha": alpha,
            "exclude_outliers": exclude_outliers,
        }
        return self._call("GET", "/v1/diagnosis", query=query)

    def get_executor(self):
        """Where jobs run: the executor (local or slurm), its settings and its job counts.

        GET /v1/executor

        Returns:
            Executor (dict): config, kind, pending, running, submitted

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/v1/executor")

    def get_health(self):
        """Liveness and versions.

        GET /v1/health

        Returns:
            Health (dict): executor, schema_version, status, version

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/v1/health")

    def get_jobs(self, *, status=None, label=None, limit=None, offset=None, cursor=None):
        """List jobs, newest first, with the total count.

        Pages by cursor (next_cursor, null on the last page: pages do not shift as jobs arrive) or
        by offset; total counts the jobs matching status and label.

        GET /v1/jobs

        Args:
            status (str, one of "queued", "running", "done", "failed", "cancelled"): only the jobs
                in this status
            label (str matching ^[A-Za-z0-9._-]{1,64}$): only the jobs posted with this label
            limit (int in [1, 1000], default 100): page size
            offset (int in [0, 9007199254740992], default 0): jobs to skip (newest first)
            cursor (str matching ^[1-9][0-9]{0,17}$): the next_cursor of the previous page: this
                page goes on with the older jobs after it, whatever arrived meanwhile (opaque; not
                with offset)

        Returns:
            JobList (dict): jobs, limit, next_cursor, offset, total

        Raises:
            ApiError: 400, 403, 422, or any other error status
        """
        query = {
            "status": status,
            "label": label,
            "limit": limit,
            "offset": offset,
            "cursor": cursor,
        }
        return self._call("GET", "/v1/jobs", query=query)

    def post_jobs(self, body, *, idempotency_key=None):
        """Queue a drum run: a preset plus spec overrides.

        preset is required (400 bad_request listing every preset with its cost): a job never
        silently gets a fidelity. 202 with the new job; 200 with the existing job when an identical
        resolved spec was posted before ("force": true queues it again). A run that may cost more
        particle-steps than the server's --max-job-particle-steps is refused (422 too_costly). An
        Idempotency-Key header (1-128 visible ASCII characters, e.g. a UUID) makes a retry safe:
        the same key with the same body (force included) answers 200 with what its first post
        created (same id, "replayed": true) and queues nothing; the same key with another body is
        422 idempotency_key_reused. Keys are stored with the work they created and kept 24 h.

        POST /v1/jobs

        Args:
            idempotency_key (str matching ^[!-~]{1,128}$): makes a retry safe: the same key with
                the same body answers what its first post created (kept 24 h)
            body: the request body, as
                application/json (dict): A preset plus overrides of its fields. Also checked:
                    stats_from_s below duration_s (fixed mode), steady_window_s below
                    max_duration_s and spin_up_s below max_duration_s minus the steady window (auto
                    mode), and the fill needing at most max_particles (at most 300000) particles
                    bulk_density_kg_m3 (float in [10, 20000]): Preset values: paper 368, quick 368,
                        coarse 368, tiny 368
                    contact_law (any): ignored (resolved specs carry it)
                    cylinder_mu_r (float in [0, 10] or "inf"): a number, or "inf" (no slip). Preset
                        values: paper inf, quick inf, coarse inf, tiny inf
                    cylinder_mu_s (float in [0, 10] or "inf"): a number, or "inf" (no slip). Preset
                        values: paper inf, quick inf, coarse inf, tiny inf
                    drum_diameter_m (float in [0.01, 10]): Preset values: paper 0.14, quick 0.14,
                        coarse 0.14, tiny 0.08
                    drum_length_m (float in (0.002, 2]): Preset values: paper 0.18, quick 0.027138,
                        coarse 0.0289472, tiny 0.02
                    dt_rayleigh_fraction (float in (0, 0.5]): Preset values: paper 0.2, quick 0.2,
                        coarse 0.2, tiny 0.2
                    dt_s (float in [0, 0.001]): Preset values: paper 0, quick 0, coarse 0, tiny 0
                    duration_s (float in [0.2, 600]): Preset values: paper 30, quick 30, coarse 30,
                        tiny 30
                    end_wall_mu_r (float in [0, 10] or "inf"): a number, or "inf" (no slip). Preset
                        values: paper 0, quick 0, coarse 0, tiny 0
                    end_wall_mu_s (float in [0, 10] or "inf"): a number, or "inf" (no slip). Preset
                        values: paper 0, quick 0, coarse 0, tiny 0
                    engine_version (str): ignored (resolved specs carry it)
                    fill_fraction (float in (0.02, 0.85]): Preset values: paper 0.4, quick 0.4,
                        coarse 0.4, tiny 0.4
                    force (bool, default false): queue even when an identical spec was posted
                        before
                    gravity_m_s2 (float in [0.1, 100]): Preset values: paper 9.81, quick 9.81,
                        coarse 9.81, tiny 9.81
                    label (str matching ^[A-Za-z0-9._-]{1,64}$): a campaign's name for the job
                        (1-64 characters of A-Z a-z 0-9 . _ -), returned with it and matched by GET
                        /v1/jobs?label=; not part of the job's identity: a post answered with an
                        identical job keeps that job's own label
                    max_duration_s (float in [0.2, 600]): Preset values: paper 60, quick 60, coarse
                        40, tiny 5
                    max_particles (int in [1, 300000])
                    mode (str, one of "fixed", "auto"): fixed: statistics over [stats_from_s,
                        duration_s]; auto: stop once steady, without drift, for steady_window_s and
                        steady_window_turns with the mean's standard error within steady_sem_deg
                        (or at max_duration_s), the window beginning no earlier than spin_up_s into
                        a cold start
                    modulus_convention (str, one of "literal", "physical")
                    mu_r (float in [0, 10]): Preset values: paper 0.35, quick 0.35, coarse 0.35,
                        tiny 0.35
                    mu_s (float in [0, 10]): Preset values: paper 0.8, quick 0.8, coarse 0.8, tiny
                        0.8
                    packing_fraction (float in [0.3, 0.74]): Preset values: paper 0.58, quick 0.58,
                        coarse 0.58, tiny 0.58
                    periodic_axial (bool)
                    poisson_ratio (float in [0, 0.499]): Preset values: paper 0.4, quick 0.4,
                        coarse 0.4, tiny 0.4
                    preset (str, one of "paper", "quick", "coarse", "tiny", required): the fidelity
                        whose values every field not given takes; required (no default: a job names
                        what it costs): paper (0.14 m drum, about 25835 particles, at most 3.7e+10
                        particle-steps: about 62 min on one core at 1e7 particle-steps/s); quick
                        (0.14 m drum, about 3895 particles, at most 1e+10 particle-steps: about 17
                        min on one core at 1e7 particle-steps/s); coarse (0.14 m drum, about 1014
                        particles, at most 1.2e+09 particle-steps: about 117 s on one core at 1e7
                        particle-steps/s); tiny (0.08 m drum, about 229 particles, at most 3.5e+07
                        particle-steps: about 4 s on one core at 1e7 particle-steps/s)
                    psd (list[dict], at most 100 items): particle size distribution: cumulative
                        volume fraction (0-1) at each diameter, both increasing
                    psd_scale (float in (0, 100]): Preset values: paper 5, quick 5, coarse 8, tiny
                        8
                    restitution (float in (0, 1]): Preset values: paper 0.5, quick 0.5, coarse 0.5,
                        tiny 0.5
                    rolling_damping_kg_s (float in [0, 1000]): Preset values: paper 0, quick 0,
                        coarse 0, tiny 0
                    rpm (float in [0.1, 200]): Preset values: paper 20, quick 20, coarse 20, tiny
                        20
                    sample_interval_s (float in [0.01, 1]): Preset values: paper 0.1, quick 0.1,
                        coarse 0.1, tiny 0.1
                    seed (int in [0, 9007199254740992])
                    settle_energy_ratio (float in (0, 1]): Preset values: paper 0.001, quick 0.001,
                        coarse 0.001, tiny 0.001
                    settle_max_s (float in [0.05, 60]): Preset values: paper 5, quick 5, coarse 5,
                        tiny 1
                    settle_mu_r (float in [0, 10]): Preset values: paper 0, quick 0, coarse 0, tiny
                        0
                    settle_mu_s (float in [0, 10]): Preset values: paper 0.5, quick 0.5, coarse
                        0.5, tiny 0.5
                    shear_modulus_pa (float in [1000, 1000000000000]): Preset values: paper 400000,
                        quick 400000, coarse 400000, tiny 400000
                    spin_up_s (float in [0, 600]): Preset values: paper 0, quick 5, coarse 5, tiny
                        0
                    stats_from_s (float in [0, 600]): Preset values: paper 15, quick 15, coarse 15,
                        tiny 15
                    steady_sem_deg (float in [0, 10]): Preset values: paper 0, quick 0.2, coarse
                        0.3, tiny 0
                    steady_window_s (float in [0.2, 600]): Preset values: paper 10, quick 10,
                        coarse 6, tiny 2
                    steady_window_turns (float in [0, 100]): Preset values: paper 0, quick 2,
                        coarse 2, tiny 0
                    tangential_damping (float in [0, 10]): Preset values: paper 0, quick 0, coarse
                        0, tiny 0
                    warm_start (bool, default false): rotate on from the flowing state of the
                        nearest finished warm-start job of the same branch (the same spec but mu_s,
                        mu_r, rpm and the stopping fields) instead of from the bed at rest,
                        skipping the spin-up; the result's warm_start_job_id names that job.
                        Without one the job starts cold
                    youngs_modulus_pa (float in [1000, 1000000000000]): Preset values: paper
                        1.325e+06, quick 1.325e+06, coarse 1.325e+06, tiny 1.325e+06

        Returns:
            Job (dict): attempts, cancel_requested, created, created_at, current_aor_deg, error,
                eta_s, executor_ref, finished_at, id, inputs, label, phase, preset, progress,
                replayed, result, spec, spec_hash, started_at, status, steady, updated_at,
                warm_start

        Raises:
            ApiError: 400, 401, 403, 413, 415, 422, or any other error status
        """
        return self._call("POST", "/v1/jobs", body=body, content_type='application/json',
                          headers={"Idempotency-Key": idempotency_key})

    def delete_job(self, id):
        """Cancel a job.

        A queued job is cancelled at once (200), a running one stops within 1 s (202); a finished
        one is a 409.

        DELETE /v1/jobs/{id}

        Args:
            id (int >= 1, required): the resource's id (a positive integer; else 404)

        Returns:
            Job (dict): attempts, cancel_requested, created, created_at, current_aor_deg, error,
                eta_s, executor_ref, finished_at, id, inputs, label, phase, preset, progress,
                replayed, result, spec, spec_hash, started_at, status, steady, updated_at,
                warm_start

        Raises:
            ApiError: 401, 403, 404, 409, or any other error status
        """
        return self._call("DELETE", f"/v1/jobs/{int(id)}")

    def get_job(self, id, *, wait_s=None):
        """One job: status, progress, eta_s, result when done, error when failed.

        With wait_s, a long-poll: the answer comes when the job ends or after wait_s seconds (at
        most 30, below the server's 60 s timeouts), whichever is first; a client may ask again at
        once.

        GET /v1/jobs/{id}

        Args:
            id (int >= 1, required): the resource's id (a positive integer; else 404)
            wait_s (float in [0, 30]): long-poll: answer when the job has ended (done, failed or
                cancelled) or after this many seconds, whichever comes first; no thread is held
                meanwhile

        Returns:
            Job (dict): attempts, cancel_requested, created, created_at, current_aor_deg, error,
                eta_s, executor_ref, finished_at, id, inputs, label, phase, preset, progress,
                replayed, result, spec, spec_hash, started_at, status, steady, updated_at,
                warm_start

        Raises:
            ApiError: 400, 403, 404, or any other error status
        """
        query = {"wait_s": wait_s}
        return self._call("GET", f"/v1/jobs/{int(id)}", query=query)

    def get_job_series(self, id, *, accept='application/json'):
        """AoR time series of a job (JSON, or CSV with Accept: text/csv).

        GET /v1/jobs/{id}/series

        Args:
            id (int >= 1, required): the resource's id (a positive integer; else 404)
            accept: the answer's media type, one of application/json, text/csv

        Returns:
            Series (dict): aor_deg, job_id, status, t_s; text/csv text (str)

        Raises:
            ApiError: 403, 404, or any other error status
        """
        return self._call("GET", f"/v1/jobs/{int(id)}/series", accept=accept)

    def get_job_snapshot(self, id):
        """The latest particle state of a job, for a picture of the bed.

        Stored about every simulated second while the job rotates, and at its end (jobs run by the
        local executor; Slurm runs have none). Positions are in the drum's cross-section (x
        horizontal, z up, from the axis). Before the first one, t_s is null and the arrays are
        empty.

        GET /v1/jobs/{id}/snapshot

        Args:
            id (int >= 1, required): the resource's id (a positive integer; else 404)

        Returns:
            Snapshot (dict): drum_diameter_m, job_id, n_particles, particles, status, t_s

        Raises:
            ApiError: 403, 404, or any other error status
        """
        return self._call("GET", f"/v1/jobs/{int(id)}/snapshot")

    def get_measurements(self):
        """List the stored measured datasets.

        GET /v1/measurements

        Returns:
            DatasetList (dict): datasets

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/v1/measurements")

    def post_measurements(self, body, *, name=None, replace=None, content_type='application/json'):
        """Store a named measured dataset (text/csv with ?name=, or JSON {name, rows}).

        Nothing is stored unless every row is valid; a name is used once (409) unless
        ?replace=true, which replaces the stored dataset (200, same id) unless a model extension
        was found on it (409).

        POST /v1/measurements

        Args:
            name (str matching ^[A-Za-z0-9._-]{1,64}$): the dataset's name (CSV bodies; a JSON body
                names it in its own name field)
            replace (bool, default false): store the dataset in place of one of the same name (200)
                instead of refusing it (409); refused still (409) when a stored model extension was
                found on that dataset
            body: the request body, as
                application/json (dict): a JSON object
                    drum_diameter_m (float in [0.01, 10], default 0.14): drum diameter of every row
                        without such a column, m
                    mu_r (float in [0, 10]): rolling friction of every row without a mu_r column
                    mu_s (float in [0, 10]): sliding friction of every row without a mu_s column
                    name (str matching ^[A-Za-z0-9._-]{1,64}$, required): the dataset's name
                    rows (list[dict], required): the measurements, every row with the same keys
                text/csv (str): A header row, then one row per observation. Columns: aor_deg (0,
                    90) and rpm [0.1, 200] or froude [0.0001, 1) required (given both, they must
                    agree within 0.1 %), mu_s [0, 10] and mu_r [0, 10] required, aor_sd_deg [0.01,
                    45] and drum_diameter_m [0.01, 10] (default 0.14) optional. Every other numeric
                    column is a covariate, every text column a label (a results export's seed,
                    warm_start, spec_hash and engine_version are always text).
            content_type: the body's media type, one of application/json, text/csv

        Returns:
            Dataset (dict): covariates, created_at, id, labels, n, name

        Raises:
            ApiError: 400, 401, 403, 409, 413, 415, or any other error status
        """
        query = {"name": name, "replace": replace}
        return self._call("POST", "/v1/measurements", query=query, body=body,
                          content_type=content_type)

    def delete_measurement(self, name):
        """Delete a stored dataset.

        Refused (409) when a stored model extension was found on the dataset: the extension's
        provenance names it.

        DELETE /v1/measurements/{name}

        Args:
            name (str, required): the resource's name (an unknown one is a 404)

        Returns:
            DatasetDeleted (dict): deleted, name

        Raises:
            ApiError: 401, 403, 404, 409, or any other error status
        """
        return self._call("DELETE", f"/v1/measurements/{urllib.parse.quote(str(name), safe='')}")

    def get_measurement(self, name):
        """One stored dataset's rows, column by column, as the model reads them.

        Speeds as both froude and rpm, every covariate, and the label columns.

        GET /v1/measurements/{name}

        Args:
            name (str, required): the resource's name (an unknown one is a 404)

        Returns:
            DatasetRows (dict): columns, covariates, labels, n, name

        Raises:
            ApiError: 403, 404, or any other error status
        """
        return self._call("GET", f"/v1/measurements/{urllib.parse.quote(str(name), safe='')}")

    def get_model(self, *, preset=None, model_version=None):
        """The model answering predictions for a preset: version, form, coefficients, stderr,
        chi2_dof, n, domain, fitted_at.

        preset is the preset asked for (default paper); fitted_preset the one the version was
        fitted for (null for version 0, the paper reference model, which answers for every preset
        without a fit of its own); served_by says which in words. n, chi2_dof and fitted_at are the
        version's, as GET /v1/model/versions lists them.

        GET /v1/model

        Args:
            preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the fidelity
                whose current model answers
            model_version (int in [0, 9007199254740992]): answer with this stored version (0: the
                paper model) instead of the preset's current one; 404 when unknown

        Returns:
            Model (dict): at_bound, chi2, chi2_dof, coefficients, converged, covariance, dof,
                domain, error_model, fill_sd_deg, fitted_at, fitted_preset, fixed, form,
                iterations, message, model, n, preset, prior, provenance, reference, regularised,
                residual_sd_deg, rests_on, rmse_deg, served_by, stderr, stderr_scaled, version,
                weighted

        Raises:
            ApiError: 400, 403, 404, 422, or any other error status
        """
        query = {"preset": preset, "model_version": model_version}
        return self._call("GET", "/v1/model", query=query)

    def post_model_extend(self, body):
        """Turn the accepted effects of a dataset into a new model version of the preset.

        The accepted effects become the new version (adopted: effects). When none is accepted, a
        refit of the serving model's free parameters to the data that predicts better by
        cross-validation (by min_cv_gain) becomes it instead (adopted: refit; unless allow_refit is
        false); its note says that the preset's next refit to simulation results replaces it. 422
        no_effect when there is nothing to adopt (nothing is stored then). Refused with 422
        too_costly (field dataset) before any fit when the dataset would need more than 2500
        candidate tests or 250000 row-fits (rows x (tests + rows)). Stops when its client closes
        the connection; answers 503 cancelled when the server stops first.

        POST /v1/model/extend

        Args:
            body: the request body, as
                application/json (dict): a JSON object
                    allow_refit (bool, default true): when no effect is accepted, adopt a refit of
                        the serving model's free parameters to the data if it predicts better by
                        cross-validation (false: 422 no_effect instead)
                    alpha (float in [1e-09, 0.5], default 0.01): family-wise false-discovery
                        probability
                    baseline (str, one of "current", "refit", "paper", "paper-table4", default
                        "current"): the model the residuals are taken from: current (default: the
                        model the preset answers predictions with, held fixed), refit (the base
                        form refit to the data), or a reference model held fixed. Every answer also
                        compares the data with the serving model (serving) whatever the baseline
                    dataset (str): a stored dataset's name (this or results is required)
                    exclude_outliers (bool, default false): diagnose again without the rows whose
                        residual from the final model lies beyond 4 robust standard deviations
                        (listed in outliers, their rows in excluded_rows)
                    preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the
                        preset `current` means, and the one an extension is stored for
                    results (str, one of "paper", "quick", "coarse", "tiny"): diagnose the stored
                        results of this preset instead of a dataset: the model's own simulations as
                        the data

        Returns:
            Extension (dict): adopted, after, baseline, before, dataset, effect, effects,
                excluded_rows, extension_id, model, model_version, note, outliers, preset,
                remaining, results, serving

        Raises:
            ApiError: 400, 401, 403, 404, 413, 415, 422, 503, or any other error status
        """
        return self._call("POST", "/v1/model/extend", body=body, content_type='application/json')

    def get_model_versions(self, *, preset=None):
        """Every model version: 0 (the built-in paper model) and each stored fit.

        GET /v1/model/versions

        Args:
            preset (str, one of "paper", "quick", "coarse", "tiny"): only the fits of this fidelity
                (default: all)

        Returns:
            ModelVersions (dict): versions

        Raises:
            ApiError: 400, 403, 422, or any other error status
        """
        query = {"preset": preset}
        return self._call("GET", "/v1/model/versions", query=query)

    def get_predict(self, mu_s, mu_r, rpm, *, drum_diameter_m=None, particle_d50_m=None,
                    preset=None, model_version=None, covariates=None):
        """Predicted dynamic AoR with its 95 % intervals (mean and new observation).

        model_version pins the answer to one stored version (0: the paper model), so a search sees
        one model while refits land; without it the preset's current model answers. Numbers are the
        shortest decimals that read back exactly, in GET and POST alike. At or above the critical
        speed (Fr >= 1) the answer is 422 not_physical. outside_domain names the inputs outside the
        model's fitted domain (GET /v1/model domain) when extrapolation is true.

        GET /v1/predict

        Args:
            mu_s (float in [0, 10], required): sliding friction coefficient
            mu_r (float in [0, 10], required): rolling friction coefficient
            rpm (float in [0.1, 200], required): drum speed, rpm
            drum_diameter_m (float in [0.01, 10]): drum diameter, m; default the preset's drum
                (paper 0.14, quick 0.14, coarse 0.14, tiny 0.08)
            particle_d50_m (float in [1e-06, 0.1]): the powder's volume median particle diameter
                d50, m: when given, scale_up compares the drum-to-particle ratio D/d50 with the
                model's runs'
            preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the fidelity
                whose current model answers
            model_version (int in [0, 9007199254740992]): answer with this stored version (0: the
                paper model) instead of the preset's current one; 404 when unknown
            covariates (dict[str, float in [-1000000000000, 1000000000000]]): the covariates a
                model's extra terms read (e.g. humidity_pct=55), one number parameter each, named
                as in GET /v1/model form.terms[].x; required by such a model, refused by others

        Returns:
            Prediction (dict): aor_deg, ci95_deg, drum_diameter_m, extrapolation, froude,
                model_version, outside_domain, pi95_deg, preset, scale_up, se_mean_deg

        Raises:
            ApiError: 400, 403, 404, 422, or any other error status
        """
        query = {
            "mu_s": mu_s,
            "mu_r": mu_r,
            "rpm": rpm,
            "drum_diameter_m": drum_diameter_m,
            "particle_d50_m": particle_d50_m,
            "preset": preset,
            "model_version": model_version,
            **(covariates or {}),
        }
        return self._call("GET", "/v1/predict", query=query)

    def post_predict(self, body, *, preset=None, model_version=None,
                     content_type='application/json', accept='application/json'):
        """Batch prediction, answered point by point, in order, by one model version.

        model_version pins the answer to one stored version (0: the paper model), so a search sees
        one model while refits land; without it the preset's current model answers. Numbers are the
        shortest decimals that read back exactly, in GET and POST alike. At most 10000 points. A
        point whose values cannot be predicted (a value missing, not a number or out of range: 400
        bad_request or 422 out_of_range; Fr >= 1: 422 not_physical) answers {"error": {code,
        message, field}} in its place, field naming it as points[i].x, and the others their
        predictions: the answer is 200 with n_failed counting them. A request malformed as a whole
        (not an object, points not an array or too long, a point not an object or with an unknown
        key, an unknown preset or version) is refused whole with its 400, 404 or 422. Larger
        batches come as application/x-ndjson: one point object per line (blank lines skipped), at
        most 100000 points and 8388608 bytes, preset and model_version in the query (a JSON body
        may name them in the query too; its own win); the answer is NDJSON too: line i is what
        predictions[i] of the JSON answer would be, and a last line {model_version, preset, n,
        n_failed}. A line that is not a JSON object refuses the batch (400 bad_json, field
        points[i]).

        POST /v1/predict

        Args:
            preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the fidelity
                whose current model answers
            model_version (int in [0, 9007199254740992]): answer with this stored version (0: the
                paper model) instead of the preset's current one; 404 when unknown
            body: the request body, as
                application/json (dict): a JSON object
                    model_version (int in [0, 9007199254740992]): answer with this stored version
                        (0: the paper model) instead of the preset's current one; 404 when unknown
                    points (list[dict], at most 10000 items, required): the points to predict,
                        answered in order
                    preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the
                        fidelity whose current model answers
                application/x-ndjson (str): one point per line, as a JSON object {mu_s, mu_r, rpm[,
                    drum_diameter_m][, covariates]} (the JSON batch's points[i]); at most 100000
                    lines
            content_type: the body's media type, one of application/json, application/x-ndjson
            accept: the answer's media type, one of application/json, application/x-ndjson

        Returns:
            BatchPrediction (dict): model_version, n, n_failed, predictions, preset;
                application/x-ndjson text (str)

        Raises:
            ApiError: 400, 403, 404, 413, 415, 422, or any other error status
        """
        query = {"preset": preset, "model_version": model_version}
        return self._call("POST", "/v1/predict", query=query, body=body, content_type=content_type,
                          accept=accept)

    def get_predict_rpm(self, mu_s, mu_r, aor_deg, *, drum_diameter_m=None, extrapolate=None,
                        preset=None, model_version=None, covariates=None):
        """Drum speed giving a target AoR at given frictions.

        model_version pins the answer to one stored version (0: the paper model), so a search sees
        one model while refits land; without it the preset's current model answers. Numbers are the
        shortest decimals that read back exactly, in GET and POST alike. Searches the model's
        fitted Froude domain unless extrapolate=true; an unreachable target answers 200 with
        reachable false.

        GET /v1/predict/rpm

        Args:
            mu_s (float in [0, 10], required): sliding friction coefficient
            mu_r (float in [0, 10], required): rolling friction coefficient
            aor_deg (float > 0, required): dynamic angle of repose, deg
            drum_diameter_m (float in [0.01, 10]): drum diameter, m; default the preset's drum
                (paper 0.14, quick 0.14, coarse 0.14, tiny 0.08)
            extrapolate (bool, default false): search every speed below the critical one (0 < Fr <
                1), not only the model's fitted Froude domain
            preset (str, one of "paper", "quick", "coarse", "tiny", default "paper"): the fidelity
                whose current model answers
            model_version (int in [0, 9007199254740992]): answer with this stored version (0: the
                paper model) instead of the preset's current one; 404 when unknown
            covariates (dict[str, float in [-1000000000000, 1000000000000]]): the covariates a
                model's extra terms read (e.g. humidity_pct=55), one number parameter each, named
                as in GET /v1/model form.terms[].x; required by such a model, refused by others

        Returns:
            SpeedSolution (dict): aor_range_deg, drum_diameter_m, extrapolation, froude, message,
                model_version, preset, reachable, rpm, rpm_range

        Raises:
            ApiError: 400, 403, 404, 422, or any other error status
        """
        query = {
            "mu_s": mu_s,
            "mu_r": mu_r,
            "aor_deg": aor_deg,
            "drum_diameter_m": drum_diameter_m,
            "extrapolate": extrapolate,
            "preset": preset,
            "model_version": model_version,
            **(covariates or {}),
        }
        return self._call("GET", "/v1/predict/rpm", query=query)

    def get_presets(self):
        """Every preset (fidelity) the engine knows: its purpose, drum, particles, run length and
        stored results, and the routes that default to it.

        Read-only. route_defaults is read from the routes' own parameter and body documentation, so
        it is what a request without a preset gets.

        GET /v1/presets

        Returns:
            PresetList (dict): presets, route_defaults

        Raises:
            ApiError: 403, or any other error status
        """
        return self._call("GET", "/v1/presets")

    def get_results(self, *, preset=None, limit=None, offset=None, cursor=None, format=None,
                    accept='application/json'):
        """Steady-state results, oldest first (CSV with Accept: text/csv or format=csv).

        Pages by cursor (the JSON answer's next_cursor, null on the last page: pages do not shift
        as results arrive) or by offset.

        GET /v1/results

        Args:
            preset (str, one of "paper", "quick", "coarse", "tiny"): only the results of this
                fidelity
            limit (int in [1, 100000], default 1000): page size
            offset (int in [0, 9007199254740992], default 0): results to skip (oldest first)
            cursor (str matching ^[1-9][0-9]{0,17}$): the next_cursor of the previous page: this
                page goes on with the newer results after it, whatever arrived meanwhile (opaque;
                not with offset)
            format (str, one of "csv", "json"): the body's format (default: JSON, or CSV when
                Accept names text/csv)
            accept: the answer's media type, one of application/json, text/csv

        Returns:
            ResultList (dict): limit, next_cursor, offset, results, total; text/csv text (str)

        Raises:
            ApiError: 400, 403, 422, or any other error status
        """
        query = {
            "preset": preset,
            "limit": limit,
            "offset": offset,
            "cursor": cursor,
            "format": format,
        }
        return self._call("GET", "/v1/results", query=query, accept=accept)

    def post_results_import(self, preset, body, *, source=None):
        """Import results computed elsewhere (CSV in the `repose fit` format).

        At most 100000 rows (422 too_many_rows) in a body of at most 1 MiB (413). Every row is
        checked before any is stored, and all are stored in one transaction or none; a refit of the
        preset follows.

        POST /v1/results/import

        Args:
            preset (str, one of "paper", "quick", "coarse", "tiny", required): the fidelity the
                results belong to
            source (str matching ^[A-Za-z0-9._-]{1,64}$, default "external"): where they come from,
                stored as import:<source>
            body: the request body, as
                text/csv (str): A header row, then one row per observation. Columns: aor_deg (0,
                    90) and rpm [0.1, 200] or froude [0.0001, 1) required (given both, they must
                    agree within 0.1 %), mu_s [0, 10] and mu_r [0, 10] required, aor_sd_deg [0.01,
                    45] and drum_diameter_m [0.01, 10] (default 0.14) optional. Every other numeric
                    column is a covariate, every text column a label (a results export's seed,
                    warm_start, spec_hash and engine_version are always text).

        Returns:
            ImportReport (dict): already_present, ids, imported, not_restored, preset,
                restored_jobs, source

        Raises:
            ApiError: 400, 401, 403, 413, 415, 422, or any other error status
        """
        query = {"preset": preset, "source": source}
        return self._call("POST", "/v1/results/import", query=query, body=body,
                          content_type='text/csv')

    def get_sweeps(self, *, limit=None):
        """The newest sweeps, newest first, each with its per-status counts, overall progress and
        ETA, and the number of sweeps in all.

        GET /v1/sweeps

        Args:
            limit (int in [1, 100], default 20): page size

        Returns:
            SweepList (dict): limit, sweeps, total

        Raises:
            ApiError: 400, 403, 422, or any other error status
        """
        query = {"limit": limit}
        return self._call("GET", "/v1/sweeps", query=query)

    def post_sweeps(self, body, *, idempotency_key=None):
        """Queue a sweep of jobs.

        A grid (every combination of mu_s x mu_r x rpm), a design (paper-grid, sobol, lhs,
        adaptive) of n points over a box, or a list of points (a design made elsewhere, or a
        study's plan posted again); each job is the preset and base spec with that point. With
        warm_start, each job rotates on from the nearest finished warm-start flow of its branch and
        the points are queued as a chain. At most 2000 jobs. A label is given to each of its jobs
        (GET /v1/jobs?label=). An Idempotency-Key header (1-128 visible ASCII characters, e.g. a
        UUID) makes a retry safe: the same key with the same body (force included) answers 200 with
        what its first post created (same id, "replayed": true) and queues nothing; the same key
        with another body is 422 idempotency_key_reused. Keys are stored with the work they created
        and kept 24 h.

        POST /v1/sweeps

        Args:
            idempotency_key (str matching ^[!-~]{1,128}$): makes a retry safe: the same key with
                the same body answers what its first post created (kept 24 h)
            body: the request body, as
                application/json (dict): a JSON object
                    base (dict): spec fields every job of the sweep shares
                    box (dict): the sampled ranges (each _lo at most its _hi)
                    design (str, one of "paper-grid", "sobol", "lhs", "adaptive"): a design drawn
                        over `box`
                    force (bool, default false): queue even when an identical spec was posted
                        before
                    grid (dict): every combination becomes a job, at most 2000 in all
                    label (str matching ^[A-Za-z0-9._-]{1,64}$): given to every job of the sweep
                    n (int in [1, 2000]): points to draw (not for paper-grid)
                    points (list[dict]): each point becomes a job, in this order; at most 2000
                    preset (str, one of "paper", "quick", "coarse", "tiny"): the fidelity whose
                        values every field not given takes; required (no default: a job names what
                        it costs): paper (0.14 m drum, about 25835 particles, at most 3.7e+10
                        particle-steps: about 62 min on one core at 1e7 particle-steps/s); quick
                        (0.14 m drum, about 3895 particles, at most 1e+10 particle-steps: about 17
                        min on one core at 1e7 particle-steps/s); coarse (0.14 m drum, about 1014
                        particles, at most 1.2e+09 particle-steps: about 117 s on one core at 1e7
                        particle-steps/s); tiny (0.08 m drum, about 229 particles, at most 3.5e+07
                        particle-steps: about 4 s on one core at 1e7 particle-steps/s)
                    seed (int in [0, 1000000000000000000], default 1): seed of the design's sampler
                    warm_start (bool, default false): every job warm-starts (see Job.warm_start),
                        and the points are queued as a nearest-neighbour chain so that each can
                        branch from one before it

        Returns:
            SweepCreated (dict): created_at, id, job_ids, kind, replayed

        Raises:
            ApiError: 400, 401, 403, 413, 415, 422, or any other error status
        """
        return self._call("POST", "/v1/sweeps", body=body, content_type='application/json',
                          headers={"Idempotency-Key": idempotency_key})

    def delete_sweep(self, id):
        """Cancel a sweep's jobs.

        Each of the sweep's jobs as DELETE /v1/jobs/{id} would: queued ones are cancelled at once,
        running ones stop within 1 s, finished ones are left alone. 200, or 202 while some are
        stopping. A job the sweep reused from an identical earlier post is cancelled too. The sweep
        itself stays listed.

        DELETE /v1/sweeps/{id}

        Args:
            id (int >= 1, required): the resource's id (a positive integer; else 404)

        Returns:
            JSON (dict): cancelled, counts, finished, id, stopping

        Raises:
            ApiError: 401, 403, 404, or any other error status
        """
        return self._call("DELETE", f"/v1/sweeps/{int(id)}")

    def get_sweep(self, id):
        """A sweep, its jobs, their per-status counts, overall progress and ETA.

        GET /v1/sweeps/{id}

        Args:
            id (int >= 1, required): the resource's id (a positive integer; else 404)

        Returns:
            Sweep (dict): counts, created_at, eta_s, id, job_ids, kind, progress, request, total

        Raises:
            ApiError: 403, 404, or any other error status
        """
        return self._call("GET", f"/v1/sweeps/{int(id)}")
