// The dashboard in a real browser: starts `repose serve` on a fresh store in a temporary folder,
// imports 2000 results of the paper preset and the coarse study (docs/data/study.csv), runs three
// tiny jobs, posts a sweep through the API and stores two measured datasets, then drives Debian's
// chromium (playwright-core) through every view: each plot must hold the data (marks counted in
// the DOM against the API's own numbers), its axes must name their units without a label on a
// tick, every preset list must be the service's (GET /v1/presets, coarse included), the sweeps
// listed must be the API's (GET /v1/sweeps), the job chart must carry its legend, steady mean,
// padded axes and the planned duration, a missing job must say so, the replicates and contour
// values must be labelled, the diagnosis must show before and after side by side with error bars
// and the residuals against Fr by friction band, a bad form value must show the API's error
// beside its field, the job view must grow while the job runs, and no console error may occur
// (except the refusals the test provokes). Then a second server, whose executor is a stand-in
// Slurm, holds 2000 results and 50 running jobs to time the jobs and model views under that load
// and to check that an ETA the server raises does not rise on the page while progress grows.
// Saves a screenshot of every view and prints the first-paint and update times.
//
// Usage (from a folder holding node_modules, see CMakeLists.txt):
//   node dashboard_test.mjs PATH/TO/repose OUT_DIR PATH/TO/study.csv
// Exits 77 (CTest's skip) when /usr/bin/chromium is missing: deploy/setup.sh installs it.
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const [binary, outDir, studyCsv] = process.argv.slice(2);
if (!binary || !outDir || !studyCsv) {
  console.error("usage: node dashboard_test.mjs PATH/TO/repose OUT_DIR PATH/TO/study.csv");
  process.exit(2);
}
const kChromium = "/usr/bin/chromium";
if (!fs.existsSync(kChromium)) {
  console.log(`SKIP: ${kChromium} is missing (deploy/setup.sh installs Debian's chromium)`);
  process.exit(77);
}
const { chromium } = await import("playwright-core");

const t0 = Date.now();
const elapsed = () => `${((Date.now() - t0) / 1000).toFixed(1)} s`;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const failures = [];
function check(ok, what) {
  if (!ok) {
    failures.push(what);
    console.error("FAIL " + what);
  }
  return ok;
}
fs.mkdirSync(outDir, { recursive: true });

// --- the server ------------------------------------------------------------------------------

const state = fs.mkdtempSync(path.join(os.tmpdir(), "repose-web-"));
const servers = [];
// Starts `repose serve ARGS` on a store of its own in `state` and resolves to its base URL.
async function serve(name, args, env = process.env) {
  const server = spawn(binary, ["serve", "--db", path.join(state, `${name}.db`), "--port", "0", ...args],
    { stdio: ["ignore", "pipe", "pipe"], env });
  servers.push(server);
  let log = "";
  const port = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error("no listening line in 30 s:\n" + log)), 30000);
    const scan = (chunk) => {
      log = (log + chunk).slice(-20000);
      const found = /listening on http:\/\/127\.0\.0\.1:(\d+)/.exec(log);
      if (found) {
        clearTimeout(timer);
        resolve(Number(found[1]));
      }
    };
    server.stdout.on("data", scan);
    server.stderr.on("data", scan);
    server.on("exit", (code) => reject(new Error(`repose exited (${code}):\n${log}`)));
  });
  return `http://127.0.0.1:${port}`;
}
let base = await serve("repose", ["--workers", "3", "--threads-per-job", "1"]);

async function api(method, target, body, type = "application/json") {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.body = typeof body === "string" ? body : JSON.stringify(body);
    init.headers["Content-Type"] = type;
  }
  const r = await fetch(base + target, init);
  const text = await r.text();
  if (!r.ok) throw new Error(`${method} ${target} -> ${r.status}: ${text.slice(0, 300)}`);
  return JSON.parse(text);
}
async function until(what, probe, timeoutMs) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const got = await probe();
    if (got) return got;
    if (Date.now() > end) throw new Error(`${what}: not within ${timeoutMs / 1000} s`);
    await sleep(500);
  }
}

// Paper eq. 3 with its coefficients, the truth the imported results scatter around.
function eq3(mu_s, mu_r, rpm, d = 0.14) {
  const w = (rpm * Math.PI) / 30, fr = Math.sqrt((w * w * d) / (2 * 9.81));
  const friction = (1.37 * mu_s * mu_s * (mu_r + 0.11)) / ((mu_s * mu_s + 0.02) * (mu_r + 0.35));
  return 19.07 * (1 + 0.82 * fr) * (1 + friction);
}
let seed = 7;
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

const kSpeeds = [5, 10, 20, 30];
let csv = "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n";
for (const rpm of kSpeeds)
  for (let i = 0; i < 25; ++i)
    for (let j = 0; j < 20; ++j) {
      const mu_s = 0.1 + 0.0375 * i, mu_r = 0.02 + 0.025 * j;
      csv += `${rpm},${mu_s.toFixed(4)},${mu_r.toFixed(4)},${(eq3(mu_s, mu_r, rpm) + 0.6 * (random() - 0.5)).toFixed(4)},0.3\n`;
    }
const imported = await api("POST", "/v1/results/import?preset=paper&source=synthetic", csv, "text/csv");
check(imported.imported === 2000, `imported 2000 results (got ${imported.imported})`);
// The coarse study: 58 runs whose speed factor depends on mu_s (issue 32), with replicates.
const study = await api("POST", "/v1/results/import?preset=coarse&source=study", fs.readFileSync(studyCsv, "utf8"), "text/csv");
check(study.imported === 58, `imported the coarse study's 58 results (got ${study.imported})`);

// A stand-in for Slurm's commands (the executor's only contact with a cluster): every submitted
// job is RUNNING until scancel, and costs no CPU, so that 50 running jobs load the dashboard and
// the API, not this machine's two cores (50 local DEM runs would make every answer wait).
const fakeSlurm = path.join(state, "fake-slurm");
fs.mkdirSync(fakeSlurm);
const script = (name, body) => fs.writeFileSync(path.join(fakeSlurm, name), `#!/bin/sh\nd=${fakeSlurm}\n${body}\n`, { mode: 0o755 });
script("sbatch", 'n=$(cat $d/next 2>/dev/null || echo 1001); echo $((n + 1)) > $d/next; echo $n >> $d/jobs; echo $n');
script("squeue", 'touch $d/jobs; for id in $(cat $d/jobs); do echo "$id|RUNNING|None|/tmp"; done');
script("scancel", 'grep -vx "$1" $d/jobs > $d/jobs.new; mv $d/jobs.new $d/jobs');
script("scontrol", 'echo "JobId=$4 JobState=CANCELLED Reason=None ExitCode=0:0 WorkDir=/tmp"');
script("sacct", 'echo "CANCELLED|0:0|None|/tmp"');
const tinyJobs = [];
for (const [mu_s, mu_r, rpm] of [[0.5, 0.1, 20], [0.8, 0.35, 20]])
  tinyJobs.push((await api("POST", "/v1/jobs", { preset: "tiny", mu_s, mu_r, rpm })).id);
// The job the page watches while it runs: 60 s of rotation (tens of seconds of wall, where a plain
// tiny job now ends in about one), so that it still runs when its view opens; cancelled once seen.
const watched = (await api("POST", "/v1/jobs",
  { preset: "tiny", mu_s: 0.3, mu_r: 0.2, rpm: 30, steady_window_s: 59, max_duration_s: 60 })).id;
// A plant dataset whose AoR rises 4 % over the humidity range (the closed loop's test case).
const rows = [];
for (let i = 0; i < 30; ++i) {
  const rpm = 2 + 43 * random(), h = 20 + 60 * random(), t = 15 + 20 * random();
  const fr = Math.sqrt(((rpm * Math.PI) / 30) ** 2 * 0.14 / 19.62);
  const aor = 35.88 * (1 + 0.616 * fr) * (1 + (0.04 * (h - 50)) / 30) + 0.3 * (random() - 0.5);
  rows.push({ rpm, aor_deg: aor, aor_sd_deg: 0.3, humidity_pct: h, temperature_c: t });
}
await api("POST", "/v1/measurements", { name: "plant", mu_s: 0.8, mu_r: 0.35, rows });
// The paper's Table 4 (measured, four speeds): nothing to add to a refit of eq. 3.
await api("POST", "/v1/measurements", { name: "table4", mu_s: 0.8, mu_r: 0.35, rows: [
  { rpm: 5, aor_deg: 37.25, aor_sd_deg: 0.33 }, { rpm: 10, aor_deg: 37.94, aor_sd_deg: 1.4 },
  { rpm: 20, aor_deg: 40.28, aor_sd_deg: 0.67 }, { rpm: 30, aor_deg: 42.71, aor_sd_deg: 0.91 }] });
// A sweep posted elsewhere than the page (its one point is the first tiny job: no new job).
const apiSweep = await api("POST", "/v1/sweeps", { preset: "tiny", grid: { mu_s: [0.5], mu_r: [0.1], rpm: [20] } });
const presets = await api("GET", "/v1/presets");
const presetNames = presets.presets.map((p) => p.name);
const routeDefault = (method, path) => presets.route_defaults.find((d) => d.method === method && d.path === path)?.preset;
check(presetNames.includes("coarse") && presets.presets.find((p) => p.name === "coarse").n_results === 58,
  `GET /v1/presets lists coarse with its 58 results (${presetNames})`);
console.log(`server on ${base}: 2000 results imported, tiny jobs ${[...tinyJobs, watched].join(", ")} posted (${elapsed()})`);

// --- the browser ---------------------------------------------------------------------------

const browser = await chromium.launch({ executablePath: kChromium, args: ["--no-sandbox"] });
const page = await browser.newPage({ viewport: { width: 1500, height: 1100 } });
const consoleErrors = [];
let expectedRefusals = 0; // failed loads the test provokes on purpose (a 422 per bad form value)
page.on("console", (m) => {
  if (m.type() !== "error") return;
  if (expectedRefusals > 0 && /status of (400|404|422)/.test(m.text())) {
    expectedRefusals--;
    return;
  }
  consoleErrors.push(`${m.text()} (${m.location().url})`);
});
page.on("pageerror", (e) => consoleErrors.push(`page error: ${e.message}`));

const timings = {};
let loads = 0;
async function open(hash, view, timeout = 60000) {
  const started = Date.now();
  // A fresh load each time (the query makes it another document, where only the hash differs).
  await page.goto(`${base}/?load=${++loads}${hash}`);
  await page.waitForFunction((v) => document.body.dataset.painted === v, view, { timeout });
  const t = await page.evaluate(() => window.reposeTimings.firstPaint_ms);
  console.log(`view ${hash || "/"}: first paint ${t.toFixed(0)} ms after navigation (${Date.now() - started} ms wall)`);
  return t;
}
const count = (selector) => page.locator(selector).count();
async function axisText(container) {
  return page.evaluate((c) => [...document.querySelectorAll(`${c} svg text, ${c} figure div`)]
    .map((t) => t.textContent).join(" | "), container);
}
function checkLabels(text, labels, where) {
  for (const label of labels) check(text.includes(label), `${where}: axis label "${label}" (has: ${text.slice(0, 400)})`);
}
async function shot(name) {
  const file = path.join(outDir, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  console.log(`screenshot ${file}`);
}
// The option values of a <select>, and the selected one.
async function options(selector) {
  return page.evaluate((s) => {
    const select = document.querySelector(s);
    return select ? { values: [...select.options].map((o) => o.value), texts: [...select.options].map((o) => o.textContent),
                      selected: select.value } : { values: [], texts: [], selected: null };
  }, selector);
}
// A chart's scale domain (Plot's figure.scale(name)), or null.
async function domain(container, scale) {
  return page.evaluate(([c, k]) => {
    const chart = document.querySelector(`${c} .chart`);
    return chart && chart.scale(k) ? chart.scale(k).domain : null;
  }, [container, scale]);
}
// The axes of a chart whose label's box meets one of its tick labels' boxes.
async function labelsOnTicks(container) {
  return page.evaluate((c) => {
    const boxes = (sel) => [...document.querySelectorAll(`${c} ${sel} text`)].map((t) => t.getBoundingClientRect());
    const meet = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const out = [];
    for (const axis of ["x", "y"]) {
      const labels = boxes(`g[aria-label="${axis}-axis label"]`), ticks = boxes(`g[aria-label="${axis}-axis tick label"]`);
      if (!labels.length || !ticks.length) out.push(`${axis}: no label or ticks`);
      else if (labels.some((l) => ticks.some((t) => meet(l, t)))) out.push(axis);
    }
    return out;
  }, container);
}
// How many results share each (mu_s, mu_r): the sizes of the stacks of replicates.
function d3groups(results) {
  const n = new Map();
  for (const r of results) n.set(`${r.mu_s}|${r.mu_r}`, (n.get(`${r.mu_s}|${r.mu_r}`) ?? 0) + 1);
  return [...n.values()];
}
const texts = (selector) => page.evaluate((s) => [...document.querySelectorAll(s)].map((t) => t.textContent), selector);

// Points of a Plot line (one path: M, then an L per further point).
async function linePoints(selector) {
  return page.evaluate((s) => {
    const p = document.querySelector(s);
    return p ? (p.getAttribute("d").match(/[ML]/g) || []).length : 0;
  }, selector);
}

try {
  // Jobs and sweeps: the table, progress bars, a refused value beside its field, a sweep posted.
  await open("#jobs", "jobs");
  check(await count("#jobs-table tbody tr") === 3, "jobs view lists the 3 jobs");
  check(await count("#jobs-table .bar .fill") === 3, "jobs view: a progress bar per job");
  const formPresets = await options('#post-form select[name="preset"]');
  // POST /v1/jobs names no default preset (a job must name one): the form chooses none.
  const jobDefault = routeDefault("POST", "/v1/jobs");
  const formListed = jobDefault ? formPresets.values : formPresets.values.filter((v) => v !== "");
  check(JSON.stringify(formListed) === JSON.stringify(presetNames),
    `job form: the presets of GET /v1/presets, coarse included (has ${formPresets.values})`);
  check(formPresets.selected === (jobDefault || ""),
    `job form: POST /v1/jobs's default preset selected, none when it has none (${formPresets.selected})`);
  await page.selectOption('#post-form select[name="preset"]', "tiny");
  check(formPresets.texts.find((t) => t.startsWith("coarse "))?.includes("58 results"), `job form: coarse with its 58 results (${formPresets.texts})`);
  await page.locator(`#sweeps li[data-sweep="${apiSweep.id}"]`).waitFor({ timeout: 10000 }).catch(() => {});
  check(await count(`#sweeps li[data-sweep="${apiSweep.id}"]`) === 1, `jobs view: sweep ${apiSweep.id}, posted through the API, listed`);
  // Issue 34: the form's ranges are the service's (GET /openapi.json, generated from the one range
  // table), shown beside each input; the range a refusal names is the one shown.
  const openapiDoc = await api("GET", "/openapi.json");
  const interval = (q) => `${q.exclusiveMinimum !== undefined ? "(" : "["}${q.exclusiveMinimum ?? q.minimum}, ` +
    `${q.exclusiveMaximum ?? q.maximum}${q.exclusiveMaximum !== undefined ? ")" : "]"}`;
  // The shown interval's ends and brackets against the schema's numbers.
  const sameInterval = (shown, q) => {
    const m = /^([[(])([^,]+), ([^\])]+)([\])])$/.exec(shown || "");
    return !!m && (m[1] === "(") === (q.exclusiveMinimum !== undefined) && (m[4] === ")") === (q.exclusiveMaximum !== undefined) &&
      Number(m[2]) === (q.exclusiveMinimum ?? q.minimum) && Number(m[3]) === (q.exclusiveMaximum ?? q.maximum);
  };
  const specProps = openapiDoc.components.schemas.Spec.properties;
  await page.locator('#post-form .range-hint').first().waitFor({ timeout: 10000 });
  for (const name of ["mu_s", "mu_r", "rpm"]) {
    const shown = await page.textContent(`#post-form label:has(input[name="${name}"]) .range-hint`);
    check(sameInterval(shown, specProps[name]), `job form: ${name}'s range ${shown} is the API's ${interval(specProps[name])}`);
  }
  await page.fill('#post-form input[name="mu_s"]', "-1");
  expectedRefusals++;
  await page.click('#post-form button[type="submit"]');
  const fieldError = page.locator('#post-form .field-error[data-field="mu_s"]');
  await fieldError.filter({ hasText: /mu_s/ }).waitFor({ timeout: 10000 });
  console.log(`bad mu_s shows beside the field: "${await fieldError.textContent()}"`);
  const muSHint = await page.textContent('#post-form label:has(input[name="mu_s"]) .range-hint');
  check((await fieldError.textContent()).includes(muSHint), `job form: the refusal names the range shown (${muSHint})`);
  await shot("jobs-form-error");
  await page.selectOption('#post-form select[name="kind"]', "sweep");
  await page.selectOption('#post-form select[name="preset"]', "tiny");
  await page.fill('#post-form input[name="mu_s"]', "0.5");
  await page.fill('#post-form input[name="mu_r"]', "0.1");
  await page.fill('#post-form input[name="rpm"]', "20");
  await page.click('#post-form button[type="submit"]');
  await page.waitForFunction((id) => Number(document.querySelector("#sweeps li")?.dataset.sweep) > id, apiSweep.id, { timeout: 10000 });
  const listed = await api("GET", "/v1/sweeps");
  check(await count("#sweeps li") === listed.total && listed.total === 2, `jobs view: both sweeps listed (${listed.total})`);
  check(/1 jobs/.test(await page.textContent("#sweeps li")), "the posted sweep is listed first with its job");
  check((await fieldError.textContent()) === "", "a good value clears the field's error");
  await shot("jobs");

  // One job while it runs: the series grows in the page; then it is cancelled.
  await until(`job ${watched} running`, async () => (await api("GET", `/v1/jobs/${watched}`)).status === "running", 240000);
  await open(`#job/${watched}`, "job");
  const seen = [];
  await until(`the series of job ${watched} drawn at three lengths`, async () => {
    const job = await api("GET", `/v1/jobs/${watched}`);
    const n = await linePoints("#series-chart .aor-line path");
    if (job.status === "running" && n > 0 && n !== seen[seen.length - 1]) seen.push(n);
    return seen.length >= 3 || job.status !== "running";
  }, 60000);
  check(seen.length >= 2 && seen[seen.length - 1] > seen[0],
    `job view: the AoR series grows while job ${watched} runs (points seen: ${seen.join(", ")})`);
  if ((await api("GET", `/v1/jobs/${watched}`)).status === "running") {
    const planned = await domain("#series-chart", "x");
    check(planned && planned[1] >= 60, `job view: a running job's time axis spans its planned 60 s (${planned})`);
    const rows = await texts("#result-table th");
    check(rows.includes("ETA") && !rows.includes("error"), `job view: a running job's table has its ETA and no empty error row (${rows})`);
  } else {
    check(false, `job ${watched} still running when its axis is checked`);
  }
  console.log(`job view: the series of running job ${watched} drawn with ${seen.join(", ")} points`);
  await api("DELETE", `/v1/jobs/${watched}`);
  await until(`job ${watched} cancelled`, async () => (await api("GET", `/v1/jobs/${watched}`)).status === "cancelled", 30000);

  // Finished jobs: Fig. 5 and the bed.
  for (const id of tinyJobs)
    await until(`tiny job ${id} done`, async () => (await api("GET", `/v1/jobs/${id}`)).status === "done", 240000);
  const jobId = tinyJobs[0];
  await open(`#job/${jobId}`, "job");
  const job = await api("GET", `/v1/jobs/${jobId}`);
  const series = await api("GET", `/v1/jobs/${jobId}/series`);
  const snap = await api("GET", `/v1/jobs/${jobId}/snapshot`);
  await page.waitForFunction((n) => document.querySelectorAll("#bed-chart .particles circle").length === n,
    snap.n_particles, { timeout: 10000 }).catch(() => {});
  check(await linePoints("#series-chart .aor-line path") === series.t_s.length, `job view: ${series.t_s.length} AoR samples drawn`);
  check(await linePoints("#series-chart .moving-mean path") === series.t_s.length, "job view: the moving mean drawn");
  check(await linePoints("#std-chart .moving-std path") === series.t_s.length, "job view: the moving std drawn");
  check(await count("#series-chart .steady-window rect") === 1, "job view: the steady window shaded");
  const legend = (await texts("#series-legend [class$='-swatch']")).join(" | ");
  for (const name of ["AoR samples", "1 s moving mean", "steady window", "steady mean"])
    check(legend.includes(name), `job view: the legend names "${name}" (has: ${legend})`);
  check(await count("#series-chart .steady-mean line") === 1, "job view: a line at the steady mean");
  check((await texts("#series-chart .steady-mean-label text")).join("").includes(job.result.aor_mean_deg.toPrecision(4)),
    "job view: the steady mean's value written at its line");
  const [yLo, yHi] = (await domain("#series-chart", "y")) ?? [NaN, NaN];
  const [aorLo, aorHi] = [Math.min(...series.aor_deg), Math.max(...series.aor_deg)];
  const margin = 0.05 * (aorHi - aorLo);
  check(yLo <= aorLo - margin && yHi >= aorHi + margin, `job view: the AoR axis [${yLo}, ${yHi}] pads the data [${aorLo}, ${aorHi}]`);
  const [, tHi] = (await domain("#series-chart", "x")) ?? [];
  check(Math.abs(tHi - series.t_s[series.t_s.length - 1]) < 1e-9, `job view: a finished job's time axis ends at its last sample (${tHi})`);
  const [sdLo, sdHi] = (await domain("#std-chart", "y")) ?? [NaN, NaN];
  check(sdLo === 0 && sdHi > 0, `job view: the moving std axis starts at 0 with room above (${sdLo}, ${sdHi})`);
  check(!(await texts("#result-table th")).includes("error"), "job view: no error row for a job without an error");
  for (const chart of ["#series-chart", "#std-chart", "#bed-chart"]) {
    const hits = await labelsOnTicks(chart);
    check(hits.length === 0, `job view: ${chart}'s axis labels clear of its ticks (${hits})`);
  }
  check(snap.n_particles === job.result.n_particles && snap.t_s > 0, `the snapshot holds the result's ${job.result.n_particles} particles`);
  check(await count("#bed-chart .particles circle") === snap.n_particles, `job view: ${snap.n_particles} particles drawn`);
  checkLabels(await axisText("#view"), ["t [s]", "AoR [deg]", "moving std [deg]", "x [m]", "z [m]", "speed [m/s]"], "job view");
  check((await page.textContent("#result-table")).includes(job.result.aor_mean_deg.toPrecision(5)), "job view: the result's mean AoR");
  await shot("job");

  // The jobs table's AoR: the steady mean with its standard error, not the series' scatter.
  await open("#jobs", "jobs");
  const cell = await page.textContent(`#jobs-table tr[data-job="${jobId}"] td.aor`).catch(() => "");
  const se = job.result.aor_sd_deg.toPrecision(2), sd = job.result.aor_std_deg.toPrecision(2);
  check(cell.includes(`± ${se}`) && !cell.includes(`± ${sd}`),
    `jobs table: "${cell}" gives the mean ± its standard error ${se}, not the samples' sd ${sd}`);

  // A job the server does not have.
  expectedRefusals++;
  await open("#job/999999", "job", 15000);
  check((await page.textContent("#job-missing").catch(() => "")).includes("no job 999999"), "job view: a missing job says so");
  check(await count("#series-chart") === 0 && await count("#result-table") === 0, "job view: a missing job draws no empty charts");
  await shot("job-missing");

  // The model: its fit of the 2000 results, Fig. 6 and Fig. 7, the predict form.
  await until("a fitted paper model", async () =>
    (await api("GET", "/v1/model/versions?preset=paper")).versions.some((v) => v.version > 0), 60000);
  timings.model = await open("#model", "model");
  const modelPresets = await options("#model-preset");
  check(JSON.stringify(modelPresets.values) === JSON.stringify(presetNames),
    `model view: the presets of GET /v1/presets, coarse included (has ${modelPresets.values})`);
  check(modelPresets.selected === routeDefault("GET", "/v1/model"), `model view: GET /v1/model's default preset first (${modelPresets.selected})`);
  const atSpeed = 500; // imported results at 20 rpm
  check(await count("#surface-chart .result-markers circle") === atSpeed, `model view: ${atSpeed} result markers at 20 rpm`);
  check(await count("#surface-chart .surface image") === 1, "model view: the predicted surface");
  check(await count("#surface-chart .contours path") >= 5, "model view: contour lines");
  const [cLo, cHi] = (await domain("#surface-chart", "color")) ?? [NaN, NaN];
  const levels = (await texts("#surface-chart .contour-labels text")).map(Number);
  check(levels.length >= 5 && levels.every((v) => v > cLo && v < cHi) && new Set(levels).size === levels.length,
    `model view: each contour labelled with its value inside [${cLo}, ${cHi}] (${levels})`);
  for (const chart of ["#surface-chart", "#section-chart"]) {
    const hits = await labelsOnTicks(chart);
    check(hits.length === 0, `model view: ${chart}'s axis labels clear of its ticks (${hits})`);
  }
  check(await count("#section-chart .section-points circle") === 25, "model view: the 25 results of the cross-section");
  check(await count("#section-chart .band-pi95 path") === 1 && await count("#section-chart .band-ci95 path") === 1, "model view: both 95 % bands");
  check(await linePoints("#section-chart .prediction-line path") === 41, "model view: the prediction along mu_s");
  check(await count("#coefficients tr") === 7, "model view: six coefficients with standard errors");
  check(await count("#versions tr.version") >= 2, "model view: the version history");
  checkLabels(await axisText("#view"), ["mu_s [-]", "mu_r [-]", "AoR [deg]", "predicted AoR [deg]"], "model view");
  const predictParams = Object.fromEntries(openapiDoc.paths["/v1/predict"].get.parameters.map((q) => [q.name, q.schema]));
  await page.locator('#predict-form .range-hint').first().waitFor({ timeout: 10000 });
  for (const name of ["mu_s", "mu_r", "rpm", "drum_diameter_m", "particle_d50_m"]) {
    const shown = await page.textContent(`#predict-form label:has(input[name="${name}"]) .range-hint`).catch(() => null);
    check(sameInterval(shown, predictParams[name]), `predict form: ${name}'s range ${shown} is GET /v1/predict's ${interval(predictParams[name])}`);
  }
  // A plant drum: the answer says it is a scale-up by Froude similarity (docs/scale-up.md).
  await page.fill('#predict-form input[name="drum_diameter_m"]', "0.5");
  await page.click('#predict-form button[type="submit"]');
  await page.locator("#prediction").filter({ hasText: "Froude similarity" }).waitFor({ timeout: 10000 });
  const plantAnswer = await api("GET", `/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&drum_diameter_m=0.5&preset=${await page.inputValue("#model-preset")}`);
  check((await page.textContent("#prediction")).includes(`as ${plantAnswer.scale_up.model_drum_rpm.toPrecision(3)} rpm in the model's`),
    `predict form: the model drum's speed of the scale-up (${plantAnswer.scale_up.model_drum_rpm})`);
  // Each range is worded as the service's refusals word it ("[1e-06, 0.1]", not "[0.000001, 0.1]").
  const d50Refusal = await fetch(`${base}/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&particle_d50_m=1`).then((r) => r.json());
  const d50Hint = await page.textContent('#predict-form label:has(input[name="particle_d50_m"]) .range-hint');
  check(d50Refusal.error.message.endsWith(d50Hint), `predict form: d50's range ${d50Hint} as the refusal words it (${d50Refusal.error.message})`);
  await page.fill('#predict-form input[name="drum_diameter_m"]', "");
  await page.fill('#predict-form input[name="rpm"]', "0");
  expectedRefusals++;
  await page.click('#predict-form button[type="submit"]');
  await page.locator('#predict-form .field-error[data-field="rpm"]').filter({ hasText: /rpm/ }).waitFor({ timeout: 10000 });
  await page.fill('#predict-form input[name="rpm"]', "20");
  await page.fill('#predict-form input[name="mu_s"]', "1.5");
  await page.click('#predict-form button[type="submit"]');
  await page.locator("#prediction").filter({ hasText: "EXTRAPOLATION" }).waitFor({ timeout: 10000 });
  check(/interval of the mean \[.*of a new run \[/.test(await page.textContent("#prediction")), "predict form: both intervals");
  await shot("model");

  // The coarse study in the model view: its replicates (the same inputs) labelled with their count.
  await until("a fitted coarse model", async () =>
    (await api("GET", "/v1/model/versions?preset=coarse")).versions.some((v) => v.version > 0), 60000);
  const coarse = (await api("GET", "/v1/results?preset=coarse&limit=1000")).results.filter((r) => Math.abs(r.rpm - 20) <= 0.5);
  await page.selectOption("#model-preset", "coarse");
  await page.waitForFunction((n) => document.getElementById("surface-caption").textContent.includes(`${n} simulated results`),
    coarse.length, { timeout: 30000 });
  const stacks = d3groups(coarse);
  const stacked = stacks.filter((n) => n > 1);
  check(await count("#surface-chart .result-markers circle") === stacks.length,
    `model view, coarse: ${coarse.length} results at 20 rpm drawn as ${stacks.length} markers, one per inputs`);
  const replicateLabels = (await texts("#surface-chart .replicate-labels text")).sort();
  check(stacked.length > 0 && JSON.stringify(replicateLabels) === JSON.stringify(stacked.map((n) => `×${n}`).sort()),
    `model view, coarse: replicates labelled with their count (${replicateLabels}; expected ${stacked.map((n) => `×${n}`)})`);
  const caption = await page.textContent("#surface-caption");
  check(caption.includes(`${coarse.length} simulated results`) && caption.includes(`${stacks.length} markers`) &&
    caption.includes(`${stacked.reduce((a, b) => a + b, 0)} of them are replicates`), `model view, coarse: the caption counts what is drawn ("${caption}")`);
  await shot("model-coarse");

  // Measurements and diagnosis.
  await open("#diagnosis", "diagnosis");
  const sources = await options("#dataset");
  check(["dataset:plant", "dataset:table4", ...presetNames.map((p) => `results:${p}`)].every((v) => sources.values.includes(v)),
    `diagnosis view: every dataset and every preset's results to choose from (has ${sources.values})`);
  check(await count("#parity-chart .parity-points circle") === 60, "diagnosis view: 30 rows before and after");
  const panels = await page.evaluate(() => [...document.querySelectorAll("#parity-chart .parity-points")].map((g) => g.querySelectorAll("circle").length));
  check(JSON.stringify(panels) === "[30,30]", `diagnosis view: before and after side by side, neither hidden under the other (${panels})`);
  check(await count("#parity-chart .error-bars line") === 60, "diagnosis view: an error bar per row and stage");
  for (const v of ["rpm", "humidity_pct", "temperature_c"])
    check(await count(`#residuals-${v} .residual-points circle`) === 60, `diagnosis view: residuals against ${v}`);
  checkLabels(await axisText("#view"), ["predicted AoR [deg]", "measured AoR [deg]", "residual [deg]", "speed [rpm]", "humidity_pct [pct]"], "diagnosis view");
  check(/accepting/.test(await page.textContent("#diagnosis-summary")), "diagnosis view: the accepted effect named");
  await shot("diagnosis");

  // Table 4: nothing accepted, so one panel (before = after), and a tick at each of its speeds.
  const diagnosed = (choice) => page.waitForFunction((c) => {
    const t = document.getElementById("diagnosis-summary").textContent;
    return document.getElementById("dataset").value === c && t !== "" && !t.startsWith("diagnosing");
  }, choice, { timeout: 120000 });
  await page.selectOption("#dataset", "dataset:table4");
  await diagnosed("dataset:table4");
  check(await count("#parity-chart .parity-points circle") === 4 && await count("#parity-chart .parity-points") === 1,
    "diagnosis view, table4: no effect accepted, so one series, not a before hidden under an after");
  check((await axisText("#parity-chart")).includes("no effect accepted"), "diagnosis view, table4: the panel says before = after");
  const speedTicks = await texts('#residuals-rpm g[aria-label="x-axis tick label"] text');
  check(["5", "10", "20", "30"].every((t) => speedTicks.includes(t)), `diagnosis view, table4: a tick at every speed (${speedTicks})`);
  check(await count("#residuals-rpm .error-bars line") === 4, "diagnosis view, table4: error bars on the residuals");
  await shot("diagnosis-table4");

  // The coarse study's own results: residuals against Fr by mu_s band, before and after.
  await page.selectOption("#dataset", "results:coarse");
  await diagnosed("results:coarse");
  const coarseDiagnosis = await api("GET", "/v1/diagnosis?results=coarse");
  const stagesShown = coarseDiagnosis.effects.length ? 2 : 1;
  check(coarseDiagnosis.effects.some((e) => e.variables.includes("froude")), "the coarse study's diagnosis accepts a speed effect");
  check(await count("#residuals-by-friction .friction-points circle") === 58 * stagesShown,
    "diagnosis view, coarse: the residuals against Fr of every run, before and after");
  const bands = await texts("#residuals-by-friction [class$='-swatch']");
  check(bands.length >= 2 && bands.every((b) => b.startsWith("mu_s")), `diagnosis view, coarse: grouped by mu_s band (${bands})`);
  check(await count("#residuals-by-friction .friction-trends path") === bands.length * stagesShown,
    "diagnosis view, coarse: each band's trend line before and after");
  checkLabels(await axisText("#residuals-by-friction"), ["Fr [-]", "residual [deg]"], "diagnosis view, coarse");
  await shot("diagnosis-coarse");

  // Load: 50 running jobs and 2000 results.
  base = await serve("load", ["--executor", "slurm", "--slurm-workdir", path.join(state, "slurm"),
    "--slurm-max-jobs", "60", "--slurm-poll-s", "1"], { ...process.env, PATH: `${fakeSlurm}:${process.env.PATH}` });
  await api("POST", "/v1/results/import?preset=paper&source=synthetic", csv, "text/csv");
  const quick = [];
  for (let k = 0; k < 50; ++k) quick.push((await api("POST", "/v1/jobs", { preset: "quick", rpm: 10 + 0.5 * k })).id);
  await until("50 jobs running", async () => (await api("GET", "/v1/jobs?status=running&limit=1")).total >= 50, 60000);
  await until("a fitted paper model", async () =>
    (await api("GET", "/v1/model/versions?preset=paper")).versions.some((v) => v.version > 0), 60000);
  timings.jobs = await open("#jobs", "jobs");
  // The jobs change while they run: a progress file in each run directory, as `repose run` writes.
  // The executor's run directories: slurm/job-ID/attempt-N.
  const subdirs = (dir) => fs.readdirSync(dir, { withFileTypes: true })
    .filter((e) => e.isDirectory()).map((e) => path.join(dir, e.name));
  const runDirs = () => subdirs(path.join(state, "slurm")).flatMap(subdirs);
  // The server's ETA rises while the progress grows (an auto-mode run whose expected end moves):
  // the page's ETA must not.
  const etaShown = [], etaServed = [];
  const firstQuick = quick[0];
  for (let step = 1; step <= 8; ++step) {
    const progress = { phase: "rotate", fraction: step / 10, eta_s: 40 + 10 * step, current_aor_deg: 30 + step, steady: false };
    for (const dir of runDirs()) fs.writeFileSync(path.join(dir, "progress.json"), JSON.stringify(progress));
    await sleep(1250);
    const served = await api("GET", `/v1/jobs/${firstQuick}`);
    const shown = /ETA ([\d.e+]+) s/.exec(await page.textContent(`#jobs-table tr[data-job="${firstQuick}"]`).catch(() => ""));
    if (shown) {
      etaShown.push({ progress: served.progress, eta: Number(shown[1]) });
      etaServed.push(served.eta_s);
    }
  }
  const grew = etaShown.filter((e, i) => i > 0 && e.progress > etaShown[i - 1].progress);
  check(etaServed.length >= 3 && etaServed[etaServed.length - 1] > etaServed[0], `the stand-in's ETA rose (${etaServed})`);
  check(grew.length >= 2 && etaShown.every((e, i) => i === 0 || e.progress <= etaShown[i - 1].progress || e.eta <= etaShown[i - 1].eta),
    `jobs view: the ETA shown does not rise while progress grows (${etaShown.map((e) => `${e.progress}:${e.eta}`).join(", ")})`);
  const updates = await page.evaluate(() => window.reposeTimings.updates);
  const traffic = await page.evaluate(() => window.reposeTimings.traffic);
  check(await count("#jobs-table tr.running") >= 50, "jobs view under load: 50 running jobs listed");
  check(updates.length >= 2, `jobs view under load: redrawn as the jobs change (${updates.length} updates in 10 s)`);
  await shot("jobs-load");
  timings.modelLoaded = await open("#model", "model");
  const sorted = (a) => [...a].sort((x, y) => x - y);
  const cycles = sorted(updates.map((u) => u.cycle_ms)), draws = sorted(updates.map((u) => u.draw_ms));
  const median = (a) => a[Math.floor(a.length / 2)] ?? NaN;
  const ms = (v) => (v === undefined || Number.isNaN(v) ? "n/a" : v.toFixed(0));
  console.log(`TIMING with 2000 results and 50 running jobs (chromium ${browser.version()}):`);
  console.log(`  jobs view: first paint ${timings.jobs.toFixed(0)} ms; update (poll + redraw of the table) ` +
    `median ${ms(median(cycles))} ms, max ${ms(cycles[cycles.length - 1])} ms (redraw alone median ${ms(median(draws))} ms) over ${updates.length} updates`);
  console.log(`  model view: first paint ${timings.modelLoaded.toFixed(0)} ms (${timings.model.toFixed(0)} ms with 3 tiny jobs running)`);
  console.log(`  conditional GETs on the jobs view: ${traffic.notModified} of ${traffic.requests} answered 304 (unchanged)`);
  // The page's own work stays small; the rest of a cycle is the server answering while 50 DEM
  // jobs share this machine's cores with it.
  check(timings.jobs < 3000 && median(cycles) < 1000 && median(draws) < 250,
    "the jobs view stays responsive under load (first paint < 3 s, update < 1 s, redraw < 250 ms)");
  for (const id of quick) await api("DELETE", `/v1/jobs/${id}`);
  check(consoleErrors.length === 0, `no console error (got: ${consoleErrors.join("; ")})`);
} catch (e) {
  failures.push(String(e.stack || e));
  console.error("FAIL " + (e.stack || e));
  await shot("failure").catch(() => {});
} finally {
  await browser.close();
  for (const server of servers) {
    server.kill("SIGTERM");
    await new Promise((r) => (server.exitCode !== null ? r() : server.on("exit", r)));
  }
  fs.rmSync(state, { recursive: true, force: true });
}
console.log(`browser test took ${elapsed()}`);
if (failures.length) {
  console.log(`${failures.length} failed`);
  process.exit(1);
}
console.log("every view holds its data");
