// One job: the AoR series with the steady window shaded, its 1 s moving mean, the steady mean and
// the moving standard deviation (the paper's Fig. 5) with a legend of what each mark is, the
// result numbers, and the bed's cross-section from the latest particle snapshot (circles to
// scale, coloured by speed). Polls while the job runs; a job the server does not have is said so.
import { get, ApiError } from "./api.js";
import { Plot, show, moving, el, fmt, kCentredAxis, kAxisMargins } from "./plots.js";
import { EtaTracker } from "./eta.js";

// What the AoR chart draws, each with its colour: the marks and the legend read this one table.
const kColour = {
  "AoR samples": "#999",
  "1 s moving mean": "#c03",
  "steady window": "#8fd18f",
  "steady mean": "#222",
};

// [lo, hi] widened on both sides by 8 % of its span, at least minPad, so that no line runs along
// the frame.
function padded([lo, hi], minPad) {
  const pad = Math.max(minPad, 0.08 * (hi - lo));
  return [lo - pad, hi + pad];
}

// The rotation time the x axis spans [s]: while the job is queued or runs, the rotation it is
// planned for (duration_s; in auto mode max_duration_s, the longest it may run), so the axis does
// not end at the present; once it has finished, its last sample.
function timeSpan(job, t) {
  const last = t.length ? t[t.length - 1] : 0;
  const spec = job.spec || {};
  const planned = spec.mode === "fixed" ? spec.duration_s : spec.max_duration_s;
  const live = job.status === "queued" || job.status === "running";
  return Math.max(1, live && planned ? Math.max(planned, last) : last);
}

function legend(names) {
  const box = document.getElementById("series-legend");
  box.replaceChildren(Plot.legend({
    color: { type: "categorical", domain: names, range: names.map((n) => kColour[n]) },
    className: "series-legend",
  }));
}

function seriesCharts(series, job) {
  const result = job.result;
  const t = series.t_s, y = series.aor_deg;
  const points = t.map((t_s, i) => ({ t_s, aor_deg: y[i] }));
  const dt = t.length > 1 ? t[1] - t[0] : 0.1;
  const stats = moving(t, y, Math.max(2, Math.round(1 / dt)));
  const steady = result && result.steady_from_s !== null && result.steady_to_s !== null
    ? [{ from: result.steady_from_s, to: result.steady_to_s, mean: result.aor_mean_deg }] : [];
  const x = { label: "t [s]", domain: [0, timeSpan(job, t)], ...kCentredAxis };
  const yRange = y.length ? padded(d3.extent(y), 0.5) : [0, 60];
  show("series-chart", {
    width: 760, height: 300, ...kAxisMargins, x, y: { label: "AoR [deg]", grid: true, domain: yRange, ...kCentredAxis },
    marks: [
      Plot.rectX(steady, { x1: "from", x2: "to", fill: kColour["steady window"], fillOpacity: 0.35, className: "steady-window" }),
      Plot.line(points, { x: "t_s", y: "aor_deg", stroke: kColour["AoR samples"], className: "aor-line" }),
      Plot.line(stats, { x: "t_s", y: "mean", stroke: kColour["1 s moving mean"], strokeWidth: 2, className: "moving-mean" }),
      Plot.ruleY(steady, { y: "mean", x1: "from", x2: "to", stroke: kColour["steady mean"], strokeWidth: 1.5,
                           strokeDasharray: "6,3", className: "steady-mean" }),
      Plot.text(steady, { x: "to", y: "mean", text: (s) => `steady mean ${fmt(s.mean, 4)} deg`, dy: -8,
                          textAnchor: "end", fill: kColour["steady mean"], stroke: "white", strokeWidth: 3,
                          paintOrder: "stroke", className: "steady-mean-label" }),
      Plot.frame({ className: "frame" }),
    ],
  });
  legend(["AoR samples", "1 s moving mean", ...(steady.length ? ["steady window", "steady mean"] : [])]);
  const top = stats.length ? d3.max(stats, (s) => s.std) : 0;
  show("std-chart", {
    width: 760, height: 170, ...kAxisMargins, x,
    y: { label: "moving std [deg]", grid: true, domain: [0, Math.max(0.1, 1.15 * top)], ...kCentredAxis },
    marks: [
      Plot.rectX(steady, { x1: "from", x2: "to", fill: kColour["steady window"], fillOpacity: 0.35 }),
      Plot.line(stats, { x: "t_s", y: "std", stroke: "#06c", strokeWidth: 2, className: "moving-std" }),
      Plot.frame({ className: "frame" }),
    ],
  });
}

function bedChart(snap) {
  const p = snap.particles;
  const radius = (snap.drum_diameter_m || 0.1) / 2;
  const size = 420, margin = 40;
  const pxPerM = (size - 2 * margin) / (2 * radius);
  const dots = p.x_m.map((x, i) => ({ x, z: p.z_m[i], r: p.radius_m[i] * pxPerM, speed: p.speed_m_s[i] }));
  const wall = d3.range(0, 361, 3).map((a) => ({ x: radius * Math.cos((a * Math.PI) / 180), z: radius * Math.sin((a * Math.PI) / 180) }));
  show("bed-chart", {
    // Room left of the axis for its label beside the tick labels; the plot keeps its 2 x margin.
    width: size, height: size, margin, marginLeft: margin + 20, marginRight: margin - 20, x: { domain: [-radius, radius], label: "x [m]", ...kCentredAxis },
    y: { domain: [-radius, radius], label: "z [m]", ...kCentredAxis }, r: { type: "identity" },
    color: { type: "linear", scheme: "turbo", label: "speed [m/s]", legend: true },
    marks: [
      Plot.line(wall, { x: "x", y: "z", stroke: "#444", className: "drum-wall" }),
      Plot.dot(dots, { x: "x", y: "z", r: "r", fill: "speed", className: "particles" }),
    ],
  });
  document.getElementById("bed-caption").textContent =
    `${snap.n_particles} particles at t = ${fmt(snap.t_s, 3)} s of rotation (job ${snap.status})`;
}

function resultTable(job, etas) {
  const r = job.result;
  const rows = r ? [
    ["mean AoR", fmt(r.aor_mean_deg, 5), "deg"], ["std of AoR", fmt(r.aor_std_deg, 3), "deg"],
    ["error of the mean", fmt(r.aor_sd_deg, 3), "deg"], ["steady", r.steady ? "yes" : "no", ""],
    ["steady window", `${fmt(r.steady_from_s, 3)} – ${fmt(r.steady_to_s, 3)}`, "s"],
    ["particles", String(r.n_particles), ""], ["wall time", fmt(r.wall_time_s, 3), "s"],
    ["throughput", fmt(r.particle_steps_per_s, 3), "particle-steps/s"],
  ] : [
    ["status", job.status + (job.phase ? ` (${job.phase})` : ""), ""],
    ["progress", `${Math.round(100 * job.progress)}`, "%"],
    ...(job.status === "running" ? [["ETA", fmt(etas.eta(job), 3), "s"]] : []),
    ["current AoR", fmt(job.current_aor_deg, 4), "deg"],
    ...(job.error ? [["error", job.error, ""]] : []),
  ];
  const inputs = job.inputs || {};
  document.getElementById("job-title").textContent =
    `Job ${job.id} (${job.preset}): mu_s ${fmt(inputs.mu_s)}, mu_r ${fmt(inputs.mu_r)}, ${fmt(inputs.rpm)} rpm — ${job.status}`;
  document.getElementById("result-table").replaceChildren(
    ...rows.map(([k, v, u]) => el("tr", {}, el("th", {}, k), el("td", {}, v), el("td", {}, u))));
}

function missing(root, id, error) {
  root.replaceChildren(
    el("h2", {}, `No job ${id}`),
    el("p", { id: "job-missing", class: "missing" },
      `This server has no job ${id} (GET /v1/jobs/${id} answered 404: ${error.message}). `,
      el("a", { href: "#jobs" }, "The jobs list"), " shows the jobs it has."));
}

export function jobView(root, id, timing) {
  root.replaceChildren(
    el("h2", { id: "job-title" }, `Job ${id}`),
    el("div", { class: "row" },
      el("div", {}, el("h3", {}, "AoR series (Fig. 5): samples, 1 s moving mean, steady window and mean"),
        el("div", { id: "series-legend", class: "legend" }),
        el("div", { id: "series-chart" }), el("div", { id: "std-chart" })),
      el("div", {}, el("h3", {}, "Result"), el("table", { id: "result-table" }),
        el("h3", {}, "Bed cross-section"), el("div", { id: "bed-chart" }), el("p", { id: "bed-caption" }))));
  let finished = false;
  const etas = new EtaTracker();
  return async () => {
    if (finished) return;
    let job;
    try {
      job = await get(`/v1/jobs/${id}`);
    } catch (e) {
      if (!(e instanceof ApiError) || e.status !== 404) throw e;
      missing(root, id, e);
      finished = true;
      timing.rendered(0);
      return;
    }
    const series = await get(`/v1/jobs/${id}/series`);
    const snap = await get(`/v1/jobs/${id}/snapshot`);
    const started = performance.now();
    if (job.changed) resultTable(job.data, etas);
    if (job.changed || series.changed) seriesCharts(series.data, job.data);
    if (snap.changed) {
      if (snap.data.t_s !== null) bedChart(snap.data);
      else document.getElementById("bed-caption").textContent = "no snapshot yet (the bed is still being filled or settled)";
    }
    if (job.changed || series.changed || snap.changed) timing.rendered(performance.now() - started);
    finished = ["done", "failed", "cancelled"].includes(job.data.status) && snap.data.status === job.data.status;
  };
}
