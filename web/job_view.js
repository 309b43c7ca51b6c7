// One job: the AoR series with the steady window shaded and its 1 s moving mean and moving
// standard deviation (the paper's Fig. 5), the result numbers, and the bed's cross-section from
// the latest particle snapshot (circles to scale, coloured by speed). Polls while the job runs.
import { get } from "./api.js";
import { Plot, show, moving, el, fmt } from "./plots.js";

function seriesCharts(series, result) {
  const t = series.t_s, y = series.aor_deg;
  const points = t.map((t_s, i) => ({ t_s, aor_deg: y[i] }));
  const dt = t.length > 1 ? t[1] - t[0] : 0.1;
  const stats = moving(t, y, Math.max(2, Math.round(1 / dt)));
  const window = result && result.steady_from_s !== null && result.steady_to_s !== null
    ? [{ from: result.steady_from_s, to: result.steady_to_s }] : [];
  const x = { label: "t [s]", domain: [0, Math.max(1, t[t.length - 1] || 1)] };
  show("series-chart", {
    width: 760, height: 300, x, y: { label: "AoR [deg]", grid: true },
    marks: [
      Plot.rectX(window, { x1: "from", x2: "to", fill: "#8fd18f", fillOpacity: 0.35, className: "steady-window" }),
      Plot.line(points, { x: "t_s", y: "aor_deg", stroke: "#999", className: "aor-line" }),
      Plot.line(stats, { x: "t_s", y: "mean", stroke: "#c03", strokeWidth: 2, className: "moving-mean" }),
      Plot.frame(),
    ],
  });
  show("std-chart", {
    width: 760, height: 160, x, y: { label: "moving std [deg]", grid: true },
    marks: [
      Plot.rectX(window, { x1: "from", x2: "to", fill: "#8fd18f", fillOpacity: 0.35 }),
      Plot.line(stats, { x: "t_s", y: "std", stroke: "#06c", strokeWidth: 2, className: "moving-std" }),
      Plot.frame(),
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
    width: size, height: size, margin, x: { domain: [-radius, radius], label: "x [m]" },
    y: { domain: [-radius, radius], label: "z [m]" }, r: { type: "identity" },
    color: { type: "linear", scheme: "turbo", label: "speed [m/s]", legend: true },
    marks: [
      Plot.line(wall, { x: "x", y: "z", stroke: "#444", className: "drum-wall" }),
      Plot.dot(dots, { x: "x", y: "z", r: "r", fill: "speed", className: "particles" }),
    ],
  });
  document.getElementById("bed-caption").textContent =
    `${snap.n_particles} particles at t = ${fmt(snap.t_s, 3)} s of rotation (job ${snap.status})`;
}

function resultTable(job) {
  const r = job.result;
  const rows = r ? [
    ["mean AoR", fmt(r.aor_mean_deg, 5), "deg"], ["std of AoR", fmt(r.aor_std_deg, 3), "deg"],
    ["error of the mean", fmt(r.aor_sd_deg, 3), "deg"], ["steady", r.steady ? "yes" : "no", ""],
    ["steady window", `${fmt(r.steady_from_s, 3)} – ${fmt(r.steady_to_s, 3)}`, "s"],
    ["particles", String(r.n_particles), ""], ["wall time", fmt(r.wall_time_s, 3), "s"],
    ["throughput", fmt(r.particle_steps_per_s, 3), "particle-steps/s"],
  ] : [
    ["status", job.status + (job.phase ? ` (${job.phase})` : ""), ""],
    ["progress", `${Math.round(100 * job.progress)}`, "%"], ["ETA", fmt(job.eta_s, 3), "s"],
    ["current AoR", fmt(job.current_aor_deg, 4), "deg"], ["error", job.error || "", ""],
  ];
  const inputs = job.inputs || {};
  document.getElementById("job-title").textContent =
    `Job ${job.id} (${job.preset}): mu_s ${fmt(inputs.mu_s)}, mu_r ${fmt(inputs.mu_r)}, ${fmt(inputs.rpm)} rpm — ${job.status}`;
  document.getElementById("result-table").replaceChildren(
    ...rows.map(([k, v, u]) => el("tr", {}, el("th", {}, k), el("td", {}, v), el("td", {}, u))));
}

export function jobView(root, id, timing) {
  root.replaceChildren(
    el("h2", { id: "job-title" }, `Job ${id}`),
    el("div", { class: "row" },
      el("div", {}, el("h3", {}, "AoR series (Fig. 5): samples, 1 s moving mean, steady window"),
        el("div", { id: "series-chart" }), el("div", { id: "std-chart" })),
      el("div", {}, el("h3", {}, "Result"), el("table", { id: "result-table" }),
        el("h3", {}, "Bed cross-section"), el("div", { id: "bed-chart" }), el("p", { id: "bed-caption" }))));
  let finished = false;
  return async () => {
    if (finished) return;
    const job = await get(`/v1/jobs/${id}`);
    const series = await get(`/v1/jobs/${id}/series`);
    const snap = await get(`/v1/jobs/${id}/snapshot`);
    const started = performance.now();
    if (job.changed) resultTable(job.data);
    if (job.changed || series.changed) seriesCharts(series.data, job.data.result);
    if (snap.changed) {
      if (snap.data.t_s !== null) bedChart(snap.data);
      else document.getElementById("bed-caption").textContent = "no snapshot yet (the bed is still being filled or settled)";
    }
    if (job.changed || series.changed || snap.changed) timing.rendered(performance.now() - started);
    finished = ["done", "failed", "cancelled"].includes(job.data.status) && snap.data.status === job.data.status;
  };
}
