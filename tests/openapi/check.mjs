// The OpenAPI contract test: starts the real `repose serve` on a free port with a temporary
// store, validates GET /openapi.json with an OpenAPI 3.1 validator, then calls every route with
// valid requests and at least one error each, and validates every answer against the schema the
// document gives for its status and media type (and every valid request against the documented
// request schemas). Exits non-zero on the first mismatch, listing what failed.
//
// Usage (from a folder holding node_modules, see CMakeLists.txt): node check.mjs PATH/TO/repose
import { Validator } from "@seriousme/openapi-schema-validator";
import Ajv2020 from "ajv/dist/2020.js";
import addFormats from "ajv-formats";
import { spawn } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import os from "node:os";
import path from "node:path";

const binary = process.argv[2];
if (!binary) {
  console.error("usage: node check.mjs PATH/TO/repose");
  process.exit(2);
}
const started = Date.now();
const failures = [];
const seen = new Map(); // "METHOD /pattern" -> Set of statuses

function fail(what) {
  failures.push(what);
  console.error("FAIL " + what);
}

// --- the server ----------------------------------------------------------------------------

const state = fs.mkdtempSync(path.join(os.tmpdir(), "repose-openapi-"));
const server = spawn(binary, ["serve", "--db", path.join(state, "repose.db"), "--port", "0",
                              "--workers", "1"], { stdio: ["ignore", "pipe", "pipe"] });
let log = "";
const port = await new Promise((resolve, reject) => {
  const timer = setTimeout(() => reject(new Error("no listening line in 30 s:\n" + log)), 30000);
  const scan = (chunk) => {
    log += chunk;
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

function request(method, target, { body, type, accept, ifNoneMatch } = {}) {
  return new Promise((resolve, reject) => {
    const headers = {};
    if (body !== undefined) {
      headers["Content-Type"] = type ?? "application/json";
      headers["Content-Length"] = Buffer.byteLength(body);
    }
    if (accept) headers.Accept = accept;
    if (ifNoneMatch) headers["If-None-Match"] = ifNoneMatch;
    const req = http.request({ host: "127.0.0.1", port, method, path: target, headers }, (res) => {
      let data = "";
      res.setEncoding("utf8");
      res.on("data", (c) => (data += c));
      res.on("end", () =>
        resolve({ status: res.statusCode, type: res.headers["content-type"] ?? "", body: data,
                  etag: res.headers.etag, cacheControl: res.headers["cache-control"] }));
    });
    // The server may answer (413) and close before the whole body is sent.
    req.on("error", (e) => (req.answered ? undefined : reject(e)));
    req.on("response", () => (req.answered = true));
    if (body !== undefined) req.write(body);
    req.end();
  });
}

// --- the document --------------------------------------------------------------------------

const docAnswer = await request("GET", "/openapi.json");
const doc = JSON.parse(docAnswer.body);
const verdict = await new Validator().validate(doc);
if (!verdict.valid) fail("openapi.json is no valid OpenAPI 3.1: " + JSON.stringify(verdict.errors));
console.log(`openapi.json: valid OpenAPI ${doc.openapi} (${Object.keys(doc.paths).length} paths)`);

const ajv = new Ajv2020({
  strict: true, strictRequired: false, allowUnionTypes: true, allErrors: true,
});
addFormats(ajv);
// The document's schemas under one $id, its component references pointing there.
const toLocal = (s) =>
  JSON.parse(JSON.stringify(s).replaceAll('"#/components/schemas/', '"repose#/$defs/'));
ajv.addSchema({ $id: "repose", $defs: toLocal(doc.components.schemas) });
const compiled = new Map();
function validator(schema) {
  const key = JSON.stringify(schema);
  if (!compiled.has(key)) compiled.set(key, ajv.compile(toLocal(schema)));
  return compiled.get(key);
}

function operation(method, target) {
  const pathname = target.split("?")[0];
  for (const [pattern, ops] of Object.entries(doc.paths)) {
    const re = new RegExp("^" + pattern.replace(/\{[^}]+\}/g, "[^/]+") + "$");
    if (re.test(pathname)) return { pattern, op: ops[method.toLowerCase()], ops };
  }
  return {};
}

function conforms(schema, value, what) {
  const check = validator(schema);
  if (!check(value)) fail(`${what}: ${ajv.errorsText(check.errors)}`);
}

// The query of a valid request against its documented parameters (typed as the schema says).
function checkQuery(op, target, what) {
  const query = new URL(target, "http://x").searchParams;
  for (const p of op.parameters ?? []) {
    if (p.in !== "query") continue;
    // An exploded object (the covariates) takes every name no other parameter has.
    const map = p.explode && p.schema.type === "object";
    const undeclared = (k) => !op.parameters.some((q) => q.name === k);
    const names = map ? [...query.keys()].filter(undeclared) : [p.name];
    const schema = map ? p.schema.additionalProperties : p.schema;
    for (const name of names) {
      if (!query.has(name)) {
        if (p.required) fail(`${what}: required parameter ${name} not sent`);
        continue;
      }
      const raw = query.get(name);
      const value = ["number", "integer"].includes(schema.type) ? Number(raw)
        : schema.type === "boolean" ? (raw === "true" ? true : raw === "false" ? false : raw) : raw;
      conforms(schema, value, `${what}: parameter ${name}=${raw}`);
    }
  }
}

// One call: the answer must have the expected status, be documented for it (the operation's own
// status, or `default` for 405/5xx) and conform to that status's schema for its media type.
async function call(method, target, expected, options = {}) {
  const answer = await request(method, target, options);
  const what = `${method} ${target} -> ${answer.status}`;
  const expectedList = [].concat(expected);
  if (!expectedList.includes(answer.status)) {
    fail(`${what}, expected ${expectedList.join(" or ")}: ${answer.body.slice(0, 300)}`);
    return answer;
  }
  const { pattern, op, ops } = operation(method, target);
  if (!pattern) {
    fail(`${what}: no documented path`);
    return answer;
  }
  const key = `${method} ${pattern}`;
  if (!seen.has(key)) seen.set(key, new Set());
  seen.get(key).add(answer.status);
  let responses = op?.responses;
  if (!op) {
    if (answer.status !== 405) fail(`${what}: ${method} is not documented on ${pattern}`);
    responses = Object.values(ops)[0].responses; // 405: the path's shared error format
  }
  const documented = responses[String(answer.status)] ??
    ([405, 500, 503, 507].includes(answer.status) ? responses.default : undefined);
  if (!documented) {
    fail(`${what}: status not documented (has ${Object.keys(responses).join(", ")})`);
    return answer;
  }
  if (answer.status === 304) {
    if (answer.body !== "") fail(`${what}: a 304 with a body`);
    return answer;
  }
  const media = answer.type.split(";")[0].trim();
  const content = documented.content?.[media];
  if (!content) {
    const has = Object.keys(documented.content ?? {});
    fail(`${what}: media type ${media} not documented (has ${has})`);
    return answer;
  }
  let value = answer.body;
  if (media === "application/json") {
    try {
      value = JSON.parse(answer.body);
    } catch {
      fail(`${what}: not JSON`);
      return answer;
    }
  }
  conforms(content.schema, value, `${what} (${media} body)`);
  if (answer.status < 300 && op) {
    checkQuery(op, target, `${method} ${target}`);
    // A batch prediction answers a point it refuses with that point's error (n_failed counts
    // them), so its body may break the point schema although the answer is a 200.
    const refusedPoints = media === "application/json" && value?.n_failed > 0;
    if (options.body !== undefined && !refusedPoints) {
      const bodySchema = op.requestBody?.content?.[options.type ?? "application/json"]?.schema;
      if (!bodySchema) fail(`${what}: request body type not documented`);
      else {
        const text = options.type && options.type !== "application/json";
        const sent = text ? options.body : JSON.parse(options.body);
        conforms(bodySchema, sent, `${what} (request body)`);
      }
    }
  }
  if (media === "application/json") answer.json = value;
  return answer;
}

// The documented schema also rejects a request the server refuses with 4xx.
function rejects(method, pattern, body) {
  const op = doc.paths[pattern][method.toLowerCase()];
  if (validator(op.requestBody.content["application/json"].schema)(body))
    fail(`${method} ${pattern}: the documented schema accepts ${JSON.stringify(body)}`);
}

const json = (value) => ({ body: JSON.stringify(value) });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// The paper's eq. 3 (version 0), for measured-looking data.
function eq3(mu_s, mu_r, rpm, d = 0.14, a = 19.07) {
  const w = (rpm * 2 * Math.PI) / 60;
  const fr = Math.sqrt((w * w * d) / (2 * 9.81));
  const friction = (1.37 * mu_s * mu_s * (mu_r + 0.11)) / ((mu_s * mu_s + 0.02) * (mu_r + 0.35));
  return a * (1 + 0.82 * fr) * (1 + friction);
}
let seed = 5;
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

// --- every route -----------------------------------------------------------------------------

const tiny = { preset: "tiny", mu_s: 0.5, mu_r: 0.1, rpm: 20 };
const job = (await call("POST", "/v1/jobs", 202, json(tiny))).json;
const jobId = job?.id ?? 1;
await call("POST", "/v1/jobs", 200, json(tiny));
await call("POST", "/v1/jobs", 400, json({ mu_s: 0.5 }));  // no preset: listed with their cost
rejects("POST", "/v1/jobs", { mu_s: 0.5 });
await call("POST", "/v1/jobs", 422, json({ ...tiny, rpm: 0 }));
rejects("POST", "/v1/jobs", { ...tiny, rpm: 0 });
await call("POST", "/v1/jobs", 400, json({ ...tiny, bogus: 1 }));
rejects("POST", "/v1/jobs", { ...tiny, bogus: 1 });
await call("POST", "/v1/jobs", 400, json({ ...tiny, cylinder_mu_s: "infinite" }));
rejects("POST", "/v1/jobs", { ...tiny, cylinder_mu_s: "infinite" });
const forcedSpec = { ...tiny, end_wall_mu_s: "inf", force: true };
const forced = (await call("POST", "/v1/jobs", 202, json(forcedSpec))).json;
const limits = doc.info["x-limits"];
await call("POST", "/v1/predict", 413, { body: " ".repeat(limits.max_body_bytes + 1) });
const deep = "[".repeat(limits.max_json_depth) + "]".repeat(limits.max_json_depth);
await call("POST", "/v1/predict", 400, { body: `{"points":${deep}}` });

const second = (await call("POST", "/v1/jobs", 202, json({ ...tiny, rpm: 25 }))).json;
await call("GET", "/v1/jobs", 200);
await call("GET", "/v1/jobs?status=queued&limit=5&offset=0", 200);
await call("GET", "/v1/jobs?status=nope", 422);
await call("GET", `/v1/jobs?limit=${limits.max_page_size + 1}`, 422);
await call("GET", "/v1/jobs?colour=red", 400);
await call("GET", `/v1/jobs/${jobId}`, 200);
await call("GET", "/v1/jobs/999999", 404);
await call("GET", `/v1/jobs/${jobId}/series`, 200);
await call("GET", `/v1/jobs/${jobId}/series`, 200, { accept: "text/csv" });
await call("GET", "/v1/jobs/999999/series", 404);
for (const queued of [second, forced]) {
  if (queued) await call("DELETE", `/v1/jobs/${queued.id}`, [200, 202]);
}
await call("DELETE", "/v1/jobs/999999", 404);

const sweep = (await call("POST", "/v1/sweeps", 202,
  json({ preset: "tiny", grid: { mu_s: [0.5], mu_r: [0.1], rpm: [20] } }))).json;
const emptyGrid = { preset: "tiny", grid: { mu_s: [], mu_r: [0.1], rpm: [20] } };
await call("POST", "/v1/sweeps", 400, json(emptyGrid));
rejects("POST", "/v1/sweeps", emptyGrid);
await call("POST", "/v1/sweeps", 422, json({ preset: "tiny", design: "nope", n: 3 }));
rejects("POST", "/v1/sweeps", { preset: "tiny", design: "nope", n: 3 });
await call("GET", `/v1/sweeps/${sweep?.id ?? 1}`, 200);
await call("GET", "/v1/sweeps/999999", 404);
const sweeps = (await call("GET", "/v1/sweeps?limit=5", 200)).json;
if (sweeps?.sweeps?.[0]?.id !== sweep?.id) fail(`GET /v1/sweeps: the newest is not sweep ${sweep?.id}`);
await call("GET", "/v1/sweeps?limit=0", 422);

// Results: ten imported rows of the quick preset, enough for its first refit.
let csv = "source,rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n";
for (let i = 0; i < 10; ++i) {
  const [rpm, mu_s, mu_r] = [5 + 2.5 * i, 0.2 + 0.07 * i, 0.05 + 0.03 * (i % 5)];
  const aor = eq3(mu_s, mu_r, rpm) + 0.2 * (random() - 0.5);
  csv += `lab,${rpm},${mu_s},${mu_r},${aor.toFixed(4)},0.3\n`;
}
const asCsv = (body) => ({ body, type: "text/csv" });
await call("POST", "/v1/results/import?preset=quick&source=lab-1", 200, asCsv(csv));
await call("POST", "/v1/results/import?source=lab", 400, asCsv(csv));
await call("POST", "/v1/results/import?preset=quick", 400, asCsv("rpm,mu_s\n1,x\n"));
await call("POST", "/v1/results/import?preset=quick&source=bad%20tag", 422, asCsv(csv));
await call("GET", "/v1/results", 200);
await call("GET", "/v1/results?preset=quick&format=csv", 200);
await call("GET", "/v1/results?format=xml", 422);
const presets = (await call("GET", "/v1/presets", 200)).json;
const quickPreset = presets?.presets?.find((p) => p.name === "quick");
if (!(quickPreset?.n_results >= 10) || !presets.presets.some((p) => p.name === "coarse"))
  fail(`GET /v1/presets: coarse listed and quick's 10 results counted: ${JSON.stringify(presets).slice(0, 300)}`);
await call("DELETE", "/v1/presets", 405);
await call("GET", "/v1/diagnosis?results=quick", 200);

let fitted = null;
for (let i = 0; i < 150 && !fitted; ++i) {
  const v = (await request("GET", "/v1/model/versions?preset=quick")).body;
  fitted = JSON.parse(v).versions.find((x) => x.version > 0);
  if (!fitted) await sleep(200);
}
if (!fitted) fail("the import did not lead to a fitted version of quick within 30 s");
await call("GET", "/v1/model/versions", 200);
await call("GET", "/v1/model/versions?preset=quick", 200);
await call("GET", "/v1/model/versions?preset=nope", 422);
await call("GET", "/v1/model", 200);
await call("GET", "/v1/model?preset=quick", 200);
await call("GET", "/v1/model?model_version=0", 200);
await call("GET", "/v1/model?model_version=999999", 404);
await call("GET", "/v1/model?preset=nope", 422);

await call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20", 200);
const tinyPinned = "mu_s=0.8&mu_r=0.35&rpm=20&preset=tiny&drum_diameter_m=0.1&model_version=0";
await call("GET", `/v1/predict?${tinyPinned}`, 200);
if (fitted) {
  await call("GET", `/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&model_version=${fitted.version}`, 200);
}
await call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=1000", 422);
await call("GET", "/v1/predict?mu_r=0.35&rpm=20", 400);
await call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&model_version=999999", 404);
const points = [
  { mu_s: 0.5, mu_r: 0.1, rpm: 20 },
  { mu_s: 0.8, mu_r: 0.35, rpm: 10, drum_diameter_m: 0.2 },
];
await call("POST", "/v1/predict", 200, json({ points }));
await call("POST", "/v1/predict", 200, json({ preset: "quick", model_version: 0, points }));
// The NDJSON batch (issue 35): one point a line in, one answer a line out, the query naming the model.
const ndjson = { body: points.map((p) => JSON.stringify(p)).join("\n") + "\n", type: "application/x-ndjson" };
await call("POST", "/v1/predict?preset=quick&model_version=0", 200, ndjson);
await call("POST", "/v1/predict", 400, { body: "[1]\n", type: "application/x-ndjson" });
if (!(limits.max_ndjson_batch_points >= 100000)) fail("x-limits: max_ndjson_batch_points below 100 000");
const tooMany = { points: Array(limits.max_batch_points + 1).fill(points[0]) };
await call("POST", "/v1/predict", 422, json(tooMany));
rejects("POST", "/v1/predict", tooMany);
// A point it cannot predict carries its error, the others their predictions (a 200).
const partial = (await call("POST", "/v1/predict", 200,
  json({ points: [{ mu_s: 0.5 }, points[0], { mu_s: 0, mu_r: 0, rpm: 200, drum_diameter_m: 10 }] }))).json;
if (partial && (partial.n_failed !== 2 || partial.predictions[0].error?.field !== "points[0].rpm" ||
                partial.predictions[2].error?.code !== "not_physical" ||
                typeof partial.predictions[1].aor_deg !== "number"))
  fail(`POST /v1/predict: per-point errors expected, got ${JSON.stringify(partial)}`);
await call("POST", "/v1/predict", 400, json({ points: [5] }));
await call("POST", "/v1/predict", 400, json({ points: [{ ...points[0], diameter_m: 0.2 }] }));
await call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=40", 200);
await call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=60&extrapolate=true", 200);
await call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=85", 200);
await call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=40&extrapolate=yes", 400);
await call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=91", 422);
const measured = [5, 10, 20, 30].map((rpm) =>
  ({ rpm, aor_deg: eq3(0.8, 0.35, rpm), aor_sd_deg: 0.4 }));
await call("POST", "/v1/calibrate", 200, json({ measurements: measured, prior_mu_s: 0.8 }));
await call("POST", "/v1/calibrate", 400, json({ measurements: [] }));
rejects("POST", "/v1/calibrate", { measurements: [] });
await call("POST", "/v1/calibrate", 422, json({ measurements: measured, prior_mu_s: 3 }));
await call("POST", "/v1/calibrate", 200, json({ measurements: measured.slice(0, 1) }));  // warns

// The closed loop: a dataset whose AoR rises 4 % over the humidity range, and one without any
// effect to find.
const rows = [];
for (let i = 0; i < 30; ++i) {
  const rpm = 2 + 43 * random(), h = 20 + 60 * random(), t = 15 + 20 * random();
  const noise = 0.3 * Math.sqrt(-2 * Math.log(random() + 1e-12)) * Math.cos(2 * Math.PI * random());
  const fr = Math.sqrt(((rpm * Math.PI) / 30) ** 2 * 0.14 / 19.62);
  const aor = 35.88 * (1 + 0.616 * fr) * (1 + (0.04 * (h - 50)) / 30) + noise;
  rows.push({ rpm, aor_deg: aor, aor_sd_deg: 0.3, humidity_pct: h, temperature_c: t,
              lot: `lot${i % 3}` });
}
await call("POST", "/v1/measurements", 201, json({ name: "plant", mu_s: 0.8, mu_r: 0.35, rows }));
await call("POST", "/v1/measurements", 409, json({ name: "plant", mu_s: 0.8, mu_r: 0.35, rows }));
await call("POST", "/v1/measurements", 400, json({ name: "empty", rows: [] }));
const flat = "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.8,0.35,37.25,0.33\n10,0.8,0.35,37.94,1.4\n" +
  "20,0.8,0.35,40.28,0.67\n30,0.8,0.35,42.71,0.91\n";
await call("POST", "/v1/measurements?name=flat", 201, { body: flat, type: "text/csv" });
await call("POST", "/v1/measurements", 400, { body: flat, type: "text/csv" });
await call("GET", "/v1/measurements", 200);
await call("POST", "/v1/measurements?name=flat&replace=true", 200, { body: flat, type: "text/csv" });
await call("POST", "/v1/measurements?name=scratch", 201, { body: flat, type: "text/csv" });
await call("DELETE", "/v1/measurements/scratch", 200);
await call("DELETE", "/v1/measurements/scratch", 404);
await call("DELETE", "/v1/measurements", 405);
await call("GET", "/v1/diagnosis?dataset=plant", 200);
await call("GET", "/v1/diagnosis?dataset=flat&baseline=paper&preset=paper&alpha=0.05", 200);
await call("GET", "/v1/diagnosis?dataset=nope", 404);
await call("GET", "/v1/diagnosis?dataset=plant&baseline=magic", 422);
// Two effects at once and two gross outliers: effects, remaining, outliers and excluded_rows.
const rows2 = rows.map((r, i) => ({
  ...r,
  aor_deg: r.aor_deg * (1 + (0.04 * (r.temperature_c - 25)) / 10) + (i === 7 ? 8 : i === 19 ? -8 : 0),
}));
await call("POST", "/v1/measurements", 201, json({ name: "plant2", mu_s: 0.8, mu_r: 0.35, rows: rows2 }));
await call("GET", "/v1/diagnosis?dataset=plant2", 200);
await call("GET", "/v1/diagnosis?dataset=plant2&exclude_outliers=true", 200);
await call("GET", "/v1/diagnosis?dataset=plant2&exclude_outliers=maybe", 400);
await call("POST", "/v1/calibrate", 200, json({ dataset: "flat" }));
await call("POST", "/v1/calibrate", 404, json({ dataset: "nope" }));
await call("POST", "/v1/calibrate", 400, json({ dataset: "flat", measurements: measured }));
const extend = json({ dataset: "plant", preset: "tiny", baseline: "refit" });
const extension = (await call("POST", "/v1/model/extend", 201, extend)).json;
await call("POST", "/v1/model/extend", 422, json({ dataset: "flat", allow_refit: false }));
// No effect in Table 4, but a refit of a and b predicts better: adopted as a version of coarse.
await call("POST", "/v1/model/extend", 201, json({ dataset: "flat", preset: "coarse" }));
// flat's extension names it: it can be neither deleted nor replaced now.
await call("DELETE", "/v1/measurements/flat", 409);
await call("POST", "/v1/model/extend", 404, json({ dataset: "nope" }));
if (extension) {
  // The extended model reads humidity_pct: the covariate parameter of the predict routes.
  const term = extension.model.form.terms[0]?.x ?? "humidity_pct";
  await call("GET", `/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&preset=tiny&${term}=55`, 200);
  await call("GET", `/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=40&preset=tiny&${term}=55`, 200);
  await call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&preset=tiny", 400);
  const humid = { preset: "tiny", points: [{ ...points[0], [term]: 55 }] };
  await call("POST", "/v1/predict", 200, json(humid));
}

await call("GET", "/v1/health", 200);
await call("POST", "/v1/health", 405);
await call("GET", "/v1/executor", 200);
await call("PATCH", "/v1/executor", 405);
await call("GET", "/metrics", 200);
await call("PUT", "/metrics", 405);
await call("GET", "/openapi.json", 200);
await call("DELETE", "/openapi.json", 405);
await call("GET", "/", 200);
await call("POST", "/", 405);
await call("GET", "/assets/app.js", 200);
await call("GET", "/assets/style.css", 200);
await call("GET", "/assets/nope.js", 404);
await call("GET", "/v1/measurements/plant", 200);
await call("GET", "/v1/measurements/nope", 404);
await call("GET", `/v1/jobs/${jobId}/snapshot`, 200);
await call("GET", "/v1/jobs/999999/snapshot", 404);
// Conditional GETs: a 200 carries an ETag, and sending it back is a 304 with no body.
for (const target of ["/", "/assets/plot.umd.min.js", "/v1/jobs", `/v1/jobs/${jobId}/series`, "/v1/results"]) {
  const first = await call("GET", target, 200);
  if (!first.etag || first.cacheControl !== "no-cache")
    fail(`GET ${target}: ETag ${first.etag}, Cache-Control ${first.cacheControl}`);
  else await call("GET", target, 304, { ifNoneMatch: first.etag });
}

// The first job, once it has finished: its result, its series, and a cancel that is too late.
const elapsed = () => `${((Date.now() - started) / 1000).toFixed(1)} s`;
console.log(`every route called (${elapsed()}); waiting for job ${jobId}`);
let done = null;
for (let i = 0; i < 1080 && !done; ++i) {
  const j = JSON.parse((await request("GET", `/v1/jobs/${jobId}`)).body);
  if (["done", "failed", "cancelled"].includes(j.status)) done = j;
  else await sleep(500);
}
if (done?.status !== "done") fail(`job ${jobId} did not finish in 540 s: ${JSON.stringify(done)}`);
else console.log(`job ${jobId} done after ${elapsed()}`);
await call("GET", `/v1/jobs/${jobId}`, 200);
await call("GET", `/v1/jobs/${jobId}/series`, 200);
await call("GET", `/v1/jobs/${jobId}/series`, 200, { accept: "text/csv" });
const snapshot = (await call("GET", `/v1/jobs/${jobId}/snapshot`, 200)).json;
if (!(snapshot?.t_s > 0 && snapshot.n_particles === done?.result?.n_particles))
  fail(`the finished job's snapshot holds no particles: ${JSON.stringify(snapshot).slice(0, 200)}`);
await call("GET", "/v1/jobs?status=done", 200);
await call("GET", "/v1/results?preset=tiny", 200);
await call("GET", `/v1/sweeps/${sweep?.id ?? 1}`, 200);
await call("DELETE", `/v1/jobs/${jobId}`, 409);
await call("DELETE", `/v1/sweeps/${sweep?.id ?? 1}`, [200, 202]);
await call("DELETE", "/v1/sweeps/999999", 404);

// --- coverage: every documented operation answered with a 2xx and with an error -------------

for (const [pattern, ops] of Object.entries(doc.paths)) {
  for (const method of Object.keys(ops)) {
    const got = seen.get(`${method.toUpperCase()} ${pattern}`) ?? new Set();
    if (![...got].some((s) => s < 300))
      fail(`${method.toUpperCase()} ${pattern}: no 2xx answer checked`);
    if (![...got].some((s) => s >= 400) && !hasUnroutedError(pattern))
      fail(`${method.toUpperCase()} ${pattern}: no error answer checked`);
  }
}
function hasUnroutedError(pattern) {
  // Routes that take no input can only fail by method (405), checked on the path.
  return [...seen.entries()].some(([k, s]) => k.endsWith(" " + pattern) && s.has(405));
}

server.kill("SIGTERM");
await new Promise((r) => server.on("exit", r));
fs.rmSync(state, { recursive: true, force: true });
const calls = [...seen.values()].reduce((n, s) => n + s.size, 0);
console.log(`${seen.size} operations, ${calls} (operation, status) pairs checked in ${elapsed()}`);
if (failures.length) {
  console.log(`${failures.length} failed`);
  process.exit(1);
}
console.log("every answer conforms to the document");
