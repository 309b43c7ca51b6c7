// Measurements and diagnosis: for a stored dataset or for a preset's stored simulation results,
// measured against predicted and the residuals against each varying variable, before and after
// the effects the diagnosis accepts (GET /v1/diagnosis; predicted = measured - residual), side by
// side so neither hides the other, with the rows' stated errors as bars; and the residuals
// against Fr grouped by friction (mu_s bands), where a speed factor that depends on friction
// (issue 32) shows as bands with different slopes before and flat ones after. Computed once per
// choice: a diagnosis refits every candidate and takes seconds, so this view does not poll it.
import { get, getData } from "./api.js";
import { Plot, show, el, fmt, kCentredAxis as axis } from "./plots.js";
import { presetOptions } from "./presets.js";

const kColours = { before: "#e6550d", after: "#3182bd" };
const kMaxTickValues = 12; // at most this many distinct values: a tick at each of them
const kBands = 3; // mu_s bands of the friction view (tertiles), unless fewer distinct values

// Fr of a speed in a drum, as the model defines it (model/observation.cpp froude_from_rpm):
// sqrt(omega^2 D / (2 g)), g = 9.81 m/s^2.
const froude = (rpm, d) => Math.sqrt(((rpm * Math.PI) / 30) ** 2 * d / (2 * 9.81));

// A preset's stored results as the columns GET /v1/measurements/{name} gives a dataset, in the
// diagnosis's row order (its result_ids).
async function resultsDataset(preset, ids) {
  const byId = new Map();
  for (let offset = 0; ; offset += 1000) {
    const page = await getData(`/v1/results?preset=${preset}&limit=1000&offset=${offset}`);
    for (const r of page.results) byId.set(r.id, r);
    if (page.results.length < 1000) break;
  }
  const rows = ids.map((id) => byId.get(id));
  const sd = rows.every((r) => r.aor_sd_deg !== null);
  const columns = {
    aor_deg: rows.map((r) => r.aor_mean_deg), froude: rows.map((r) => froude(r.rpm, r.drum_diameter_m)),
    rpm: rows.map((r) => r.rpm), mu_s: rows.map((r) => r.mu_s), mu_r: rows.map((r) => r.mu_r),
    drum_diameter_m: rows.map((r) => r.drum_diameter_m),
  };
  if (sd) columns.aor_sd_deg = rows.map((r) => r.aor_sd_deg);
  return { n: rows.length, columns, covariates: [] };
}

// Each row once per stage shown: both when an effect was accepted, else one ("before = after").
function rowsOf(dataset, diagnosis, stages) {
  const excluded = new Set(diagnosis.excluded_rows || []);
  const out = [];
  for (const stage of stages) {
    const residuals = diagnosis[stage].residuals_deg;
    let k = 0;
    for (let i = 0; i < dataset.n; ++i) {
      if (excluded.has(i + 1)) continue;
      const row = { stage, row: i + 1, measured: dataset.columns.aor_deg[i], residual: residuals[k++] };
      row.predicted = row.measured - row.residual;
      for (const [name, values] of Object.entries(dataset.columns)) row[name] = values[i];
      row.sd = dataset.columns.aor_sd_deg ? dataset.columns.aor_sd_deg[i] : null;
      out.push(row);
    }
  }
  return out;
}

function summary(diagnosis) {
  const effects = diagnosis.effects.map((e) => `${e.expression} (${Object.entries(e.coefficients).map(([k, v]) => `${k} = ${fmt(v, 3)} ± ${fmt(e.stderr[k], 2)}`).join(", ")})`);
  return `${diagnosis.n} rows of ${diagnosis.dataset}, baseline ${diagnosis.baseline}: RMSE ${fmt(diagnosis.before.rmse_deg)} deg before, ` +
    `${fmt(diagnosis.after.rmse_deg)} deg after ${effects.length ? "accepting " + effects.join("; ") : "(no effect accepted)"}. ${diagnosis.verdict}`;
}

// The facet per stage, headed with its error; one facet, said to be both, when nothing changed.
function facets(diagnosis, stages) {
  const head = (s) => stages.length === 1 ? "no effect accepted: before = after" : `${s}: RMSE ${fmt(diagnosis[s].rmse_deg)} deg`;
  return { fx: { domain: stages, label: null, tickFormat: head }, color: { domain: stages, range: stages.map((s) => kColours[s]) } };
}

// Ticks at every value a variable takes when it takes few (the speeds of a measured series),
// else about five.
function ticksOf(rows, v) {
  const values = [...new Set(rows.map((r) => r[v]))].sort((a, b) => a - b);
  return values.length <= kMaxTickValues ? values : 5;
}

// mu_s bands, low to high: each value its own when there are few, else tertiles of the values;
// {names, of(mu_s)}, each name saying its range.
function bandsOf(rows) {
  const values = [...new Set(rows.map((r) => r.mu_s))].sort((a, b) => a - b);
  if (values.length <= kBands) {
    const names = values.map((v) => `mu_s ${fmt(v, 3)}`);
    return { names, of: (mu) => names[values.indexOf(mu)] };
  }
  const cuts = d3.range(1, kBands).map((k) => d3.quantileSorted(values, k / kBands));
  const edges = [values[0], ...cuts, values[values.length - 1]];
  const names = d3.range(kBands).map((b) => `mu_s ${fmt(edges[b], 2)}–${fmt(edges[b + 1], 2)}`);
  return { names, of: (mu) => names[Math.min(kBands - 1, d3.bisectRight(cuts, mu))] };
}

function frictionChart(rows, diagnosis, stages) {
  const box = document.getElementById("friction-view");
  const varies = new Set(rows.map((r) => r.mu_s)).size > 1;
  box.hidden = !varies;
  if (!varies) return;
  const { names, of } = bandsOf(rows);
  const banded = rows.map((r) => ({ ...r, band: of(r.mu_s) }));
  const { fx } = facets(diagnosis, stages);
  show("residuals-by-friction", {
    width: 380 * stages.length, height: 290, fx, grid: true, marginLeft: 52, marginBottom: 40, inset: 6,
    x: { label: "Fr [-]", ...axis }, y: { label: "residual [deg]", ...axis },
    color: { type: "categorical", domain: names, scheme: "dark2", label: "friction band", legend: true },
    marks: [
      Plot.ruleY([0], { stroke: "#888" }),
      Plot.dot(banded, { x: "froude", y: "residual", fx: "stage", stroke: "band", r: 3, className: "friction-points" }),
      Plot.linearRegressionY(banded, { x: "froude", y: "residual", fx: "stage", stroke: "band", ci: 0, strokeWidth: 2,
                                       className: "friction-trends" }),
      Plot.frame({ stroke: "#ccc" }),
    ],
  });
  document.getElementById("friction-caption").textContent =
    `${rows.length / stages.length} rows in ${names.length} mu_s bands (${names.join(", ")}); ` +
    "each band's least-squares line: lines that tilt apart mean the speed factor depends on friction";
}

function draw(dataset, diagnosis) {
  const stages = diagnosis.effects.length ? ["before", "after"] : ["before"];
  const rows = rowsOf(dataset, diagnosis, stages);
  const { fx, color } = facets(diagnosis, stages);
  const withSd = rows.filter((r) => r.sd !== null);
  const lo = d3.min(rows, (r) => Math.min(r.measured - (r.sd || 0), r.predicted)),
        hi = d3.max(rows, (r) => Math.max(r.measured + (r.sd || 0), r.predicted));
  const pad = 0.05 * (hi - lo || 1);
  show("parity-chart", {
    width: 330 * stages.length, height: 360, fx, color, grid: true, marginLeft: 52, marginBottom: 40, inset: 6,
    x: { label: "predicted AoR [deg]", domain: [lo - pad, hi + pad], ...axis },
    y: { label: "measured AoR [deg]", domain: [lo - pad, hi + pad], ...axis },
    marks: [
      Plot.line([[lo - pad, lo - pad], [hi + pad, hi + pad]], { stroke: "#888", strokeDasharray: "4,3", className: "identity-line" }),
      Plot.ruleX(withSd, { x: "predicted", y1: (r) => r.measured - r.sd, y2: (r) => r.measured + r.sd, fx: "stage",
                           stroke: "stage", strokeOpacity: 0.5, className: "error-bars" }),
      Plot.dot(rows, { x: "predicted", y: "measured", fx: "stage", stroke: "stage", r: 3.5, className: "parity-points" }),
      Plot.frame({ stroke: "#ccc" }),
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
      width: 300 * stages.length, height: 240, fx, color, grid: true, marginLeft: 52, marginBottom: 40, inset: 8,
      x: { label, ticks: ticksOf(rows, v), ...axis }, y: { label: "residual [deg]", ...axis },
      marks: [Plot.ruleY([0], { stroke: "#888" }),
              Plot.ruleX(withSd, { x: v, y1: (r) => r.residual - r.sd, y2: (r) => r.residual + r.sd, fx: "stage",
                                   stroke: "stage", strokeOpacity: 0.5, className: "error-bars" }),
              Plot.dot(rows, { x: v, y: "residual", fx: "stage", stroke: "stage", r: 3, className: "residual-points" }),
              Plot.frame({ stroke: "#ccc" })],
    });
  }
  frictionChart(rows, diagnosis, stages);
  const text = summary(diagnosis);
  document.getElementById("diagnosis-summary").textContent = text + (/[.!]$/.test(text) ? " " : ". ") +
    (withSd.length ? "Bars: ± the stated sd of each row." : "The rows state no sd: no error bars.");
}

// The choices: every stored dataset, then every preset's stored results.
function options(datasets, presets) {
  return [
    ...datasets.map((d) => el("option", { value: `dataset:${d.name}` }, `dataset ${d.name} (${d.n} rows)`)),
    ...presetOptions(presets, el, { prefix: "results:", label: (p) => `simulated results of ${p.name}` }),
  ];
}

export function diagnosisView(root, timing) {
  const select = el("select", { id: "dataset" });
  const status = el("p", { id: "diagnosis-summary" }, "");
  root.replaceChildren(el("h2", {}, "Measurements and diagnosis"),
    el("label", {}, "data ", select), status,
    el("div", { class: "row" },
      el("div", {}, el("h3", {}, "Measured against predicted"), el("div", { id: "parity-chart" })),
      el("div", { id: "friction-view", hidden: "" }, el("h3", {}, "Residuals against Fr by friction band"),
        el("div", { id: "residuals-by-friction" }), el("p", { id: "friction-caption" }))),
    el("h3", {}, "Residuals against each varying variable"), el("div", { id: "residual-charts", class: "wrap" }));
  let shown = null;
  const render = async (choice) => {
    status.textContent = `diagnosing ${choice}...`;
    const started = performance.now();
    const [kind, name] = [choice.slice(0, choice.indexOf(":")), choice.slice(choice.indexOf(":") + 1)];
    let dataset, diagnosis;
    try {
      if (kind === "dataset") {
        [dataset, diagnosis] = await Promise.all([getData(`/v1/measurements/${name}`), getData(`/v1/diagnosis?dataset=${name}`)]);
      } else {
        diagnosis = await getData(`/v1/diagnosis?results=${name}`);
        dataset = await resultsDataset(name, diagnosis.result_ids);
      }
    } catch (e) {
      for (const id of ["parity-chart", "residual-charts", "residuals-by-friction"]) document.getElementById(id).replaceChildren();
      status.textContent = `${choice}: ${e.message}`;
      shown = choice;
      timing.rendered(performance.now() - started);
      return;
    }
    draw(dataset, diagnosis);
    shown = choice;
    timing.rendered(performance.now() - started);
  };
  select.addEventListener("change", () => render(select.value));
  return async () => {
    const [datasets, presets] = await Promise.all([get("/v1/measurements"), get("/v1/presets")]);
    if (datasets.changed || presets.changed) {
      const kept = select.value;
      select.replaceChildren(...options(datasets.data.datasets, presets.data));
      const values = [...select.options].map((o) => o.value);
      const firstWithData = presets.data.presets.find((p) => p.n_results > 0);
      select.value = values.includes(kept) ? kept
        : datasets.data.datasets.length ? values[0] : firstWithData ? `results:${firstWithData.name}` : values[0];
    }
    if (!datasets.data.datasets.length && !presets.data.presets.some((p) => p.n_results > 0)) {
      status.textContent = "no measured dataset (POST /v1/measurements) and no stored results to diagnose yet";
      return;
    }
    if (shown === null) await render(select.value);
  };
}
