// Measurements and diagnosis: for a stored dataset, measured against predicted and the residuals
// against each of its variables, before and after the effects the diagnosis accepts
// (GET /v1/diagnosis; predicted = measured - residual). Computed once per dataset: a diagnosis
// refits every candidate and takes seconds, so this view does not poll it.
import { getData } from "./api.js";
import { Plot, show, el, fmt } from "./plots.js";

const kStages = ["before", "after"];
const kColours = { before: "#e6550d", after: "#3182bd" };

function rowsOf(dataset, diagnosis) {
  const n = dataset.n;
  const excluded = new Set(diagnosis.excluded_rows || []);
  const out = [];
  for (const stage of kStages) {
    const residuals = diagnosis[stage].residuals_deg;
    let k = 0;
    for (let i = 0; i < n; ++i) {
      if (excluded.has(i + 1)) continue;
      const row = { stage, row: i + 1, measured: dataset.columns.aor_deg[i], residual: residuals[k++] };
      row.predicted = row.measured - row.residual;
      for (const [name, values] of Object.entries(dataset.columns)) row[name] = values[i];
      out.push(row);
    }
  }
  return out;
}

function summary(diagnosis) {
  const effects = diagnosis.effects.map((e) => `${e.expression} (${Object.entries(e.coefficients).map(([k, v]) => `${k} = ${fmt(v, 3)} ± ${fmt(e.stderr[k], 2)}`).join(", ")})`);
  return `${diagnosis.n} rows, baseline ${diagnosis.baseline}: RMSE ${fmt(diagnosis.before.rmse_deg)} deg before, ` +
    `${fmt(diagnosis.after.rmse_deg)} deg after ${effects.length ? "accepting " + effects.join("; ") : "(no effect accepted)"}. ${diagnosis.verdict}`;
}

function draw(dataset, diagnosis) {
  const rows = rowsOf(dataset, diagnosis);
  const lo = d3.min(rows, (r) => Math.min(r.measured, r.predicted)), hi = d3.max(rows, (r) => Math.max(r.measured, r.predicted));
  const pad = 0.05 * (hi - lo || 1);
  const color = { domain: kStages, range: kStages.map((s) => kColours[s]), legend: true, label: "model" };
  show("parity-chart", {
    width: 420, height: 400, color, grid: true,
    x: { label: "predicted AoR [deg]", domain: [lo - pad, hi + pad] }, y: { label: "measured AoR [deg]", domain: [lo - pad, hi + pad] },
    marks: [
      Plot.line([[lo - pad, lo - pad], [hi + pad, hi + pad]], { stroke: "#888", strokeDasharray: "4,3", className: "identity-line" }),
      Plot.dot(rows, { x: "predicted", y: "measured", stroke: "stage", r: 3.5, className: "parity-points" }),
    ],
  });
  const units = { froude: "Fr [-]", rpm: "speed [rpm]", mu_s: "mu_s [-]", mu_r: "mu_r [-]", drum_diameter_m: "D [m]" };
  const variables = ["rpm", "mu_s", "mu_r", "drum_diameter_m", ...dataset.covariates]
    .filter((v) => new Set(dataset.columns[v]).size > 1);
  const box = document.getElementById("residual-charts");
  box.replaceChildren(...variables.map((v) => el("div", { id: `residuals-${v}`, class: "residual-chart", "data-variable": v })));
  for (const v of variables) {
    // A covariate's unit is the suffix of its name (humidity_pct, drum_length_m), as the API names them.
    const label = units[v] || `${v} [${(v.match(/_([a-z]+)$/) || [, "-"])[1]}]`;
    show(`residuals-${v}`, {
      width: 340, height: 240, color, grid: true, x: { label }, y: { label: "residual [deg]" },
      marks: [Plot.ruleY([0], { stroke: "#888" }),
              Plot.dot(rows, { x: v, y: "residual", stroke: "stage", r: 3, className: "residual-points" })],
    });
  }
  document.getElementById("diagnosis-summary").textContent = summary(diagnosis);
}

export function diagnosisView(root, timing) {
  const select = el("select", { id: "dataset" });
  const status = el("p", { id: "diagnosis-summary" }, "");
  root.replaceChildren(el("h2", {}, "Measurements and diagnosis"),
    el("label", {}, "dataset ", select), status,
    el("div", { class: "row" },
      el("div", {}, el("h3", {}, "Measured against predicted"), el("div", { id: "parity-chart" })),
      el("div", {}, el("h3", {}, "Residuals against each varying variable"), el("div", { id: "residual-charts", class: "wrap" }))));
  let shown = null;
  const render = async (name) => {
    status.textContent = `diagnosing ${name}...`;
    const started = performance.now();
    const [dataset, diagnosis] = await Promise.all([getData(`/v1/measurements/${name}`), getData(`/v1/diagnosis?dataset=${name}`)]);
    draw(dataset, diagnosis);
    shown = name;
    timing.rendered(performance.now() - started);
  };
  select.addEventListener("change", () => render(select.value));
  return async () => {
    const list = (await getData("/v1/measurements")).datasets;
    if (select.options.length !== list.length)
      select.replaceChildren(...list.map((d) => el("option", { value: d.name }, `${d.name} (${d.n} rows)`)));
    if (!list.length) { status.textContent = "no measured dataset stored yet (POST /v1/measurements)"; return; }
    if (shown === null) await render(select.value);
  };
}
