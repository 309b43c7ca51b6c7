// The model: coefficients with standard errors and the version history; predicted AoR over
// (mu_s, mu_r) at a chosen speed as a heat map with contours and the simulated results at that
// speed as markers (the paper's Fig. 6); a cross-section at fixed mu_r with the results near it
// and the 95 % bands (Fig. 7); the predict form with both intervals and the extrapolation flag.
// The presets to choose from are the service's (GET /v1/presets).
import { get, getData, post } from "./api.js";
import { Plot, show, el, fmt, showFormError, kCentredAxis as kAxis, kAxisMargins as kMargins } from "./plots.js";
import { loadPresets, presetOptions, routeDefault } from "./presets.js";
import { predictRanges, showRanges } from "./ranges.js";

const kGrid = 36;

async function allResults(preset) {
  const out = [];
  for (let offset = 0; ; offset += 1000) {
    const page = await getData(`/v1/results?preset=${preset}&limit=1000&offset=${offset}`);
    out.push(...page.results);
    if (page.results.length < 1000) return out;
  }
}

const span = ([lo, hi]) => (hi > lo ? [lo, hi] : [Math.max(0, lo - 0.1), hi + 0.1]);
const near = (a, b, tol) => Math.abs(a - b) <= tol;

function coefficientTable(model) {
  const rows = Object.entries(model.coefficients).map(([k, v]) =>
    el("tr", {}, el("th", {}, k), el("td", {}, fmt(v, 5)), el("td", {}, model.stderr && model.stderr[k] !== null && model.stderr[k] !== undefined ? "± " + fmt(model.stderr[k], 2) : "fixed")));
  document.getElementById("coefficients").replaceChildren(
    el("tr", {}, el("th", {}, "coefficient"), el("th", {}, "value"), el("th", {}, "standard error")), ...rows);
  document.getElementById("model-title").textContent =
    `Model version ${model.version} (${model.preset}, ${model.form.name}): n = ${model.n}, ` +
    `chi2/dof = ${fmt(model.chi2_dof)}; AoR = ${model.form.expression}`;
}

function versionTable(versions) {
  document.getElementById("versions").replaceChildren(
    el("tr", {}, ...["version", "preset", "form", "n", "chi2/dof", "fitted at"].map((h) => el("th", {}, h))),
    ...versions.map((v) => el("tr", { class: "version" }, el("td", {}, String(v.version)), el("td", {}, v.preset || "(built in)"),
      el("td", {}, v.form), el("td", {}, v.n === null ? "" : String(v.n)), el("td", {}, fmt(v.chi2_dof)), el("td", {}, v.fitted_at || ""))));
}

// Where to write each contour's value: one label per level, on its line inside the grid (the
// contours as d3-contour computes them for Plot's contour mark, in grid units, mapped to the data
// as the mark maps them), at the point of the line farthest from the labels placed before it
// (the first at its line's middle), so that the labels of close lines do not overprint.
function contourLabels(values, thresholds, xs, ys) {
  const placed = [];
  for (const level of d3.contours().size([kGrid, kGrid]).thresholds(thresholds)(values)) {
    const line = level.coordinates.flat().flat()
      .filter(([gx, gy]) => Math.min(gx, gy, kGrid - gx, kGrid - gy) >= 1.5);
    if (line.length < 3) continue;
    const room = ([gx, gy]) => d3.min(placed, (p) => Math.hypot(p.gx - gx, p.gy - gy)) ?? Infinity;
    const [gx, gy] = placed.length ? d3.greatest(line, room) : line[Math.floor(line.length / 2)];
    placed.push({ gx, gy, value: level.value });
  }
  return placed.map((p) => ({ mu_s: xs[0] + (p.gx / kGrid) * (xs[1] - xs[0]),
                              mu_r: ys[0] + (p.gy / kGrid) * (ys[1] - ys[0]), value: p.value }));
}

// The results at one speed, one marker per (mu_s, mu_r): replicates (the same inputs) share a
// marker coloured by their mean and labelled with their count.
function positions(atSpeed) {
  const groups = d3.groups(atSpeed, (r) => `${r.mu_s}|${r.mu_r}`).map(([, rs]) => ({
    mu_s: rs[0].mu_s, mu_r: rs[0].mu_r, n: rs.length, aor_mean_deg: d3.mean(rs, (r) => r.aor_mean_deg),
    title: rs.map((r) => `result ${r.id}: ${fmt(r.aor_mean_deg, 4)} deg`).join("\n"),
  }));
  return groups;
}

async function surface(preset, model, rpm, results) {
  const xs = span(model.domain.mu_s), ys = span(model.domain.mu_r);
  const points = [];
  for (let j = 0; j < kGrid; ++j)
    for (let i = 0; i < kGrid; ++i)
      points.push({ mu_s: xs[0] + ((i + 0.5) * (xs[1] - xs[0])) / kGrid,
                    mu_r: ys[0] + ((j + 0.5) * (ys[1] - ys[0])) / kGrid, rpm });
  const answer = await post("/v1/predict", { preset, model_version: model.version, points });
  const values = answer.predictions.map((p) => p.aor_deg);
  const atSpeed = results.filter((r) => near(r.rpm, rpm, 0.5));
  const markers = positions(atSpeed);
  const stacked = markers.filter((m) => m.n > 1);
  const [lo, hi] = d3.extent(values);
  const thresholds = d3.ticks(lo, hi, 10).filter((v) => v > lo && v < hi);
  const levelText = d3.format(`.${d3.precisionFixed(d3.tickStep(lo, hi, 10))}f`);
  show("surface-chart", {
    width: 560, height: 460, ...kMargins,
    x: { label: "mu_s [-]", domain: xs, ...kAxis }, y: { label: "mu_r [-]", domain: ys, ...kAxis },
    color: { type: "linear", scheme: "viridis", label: "predicted AoR [deg]", legend: true },
    marks: [
      Plot.raster(values, { width: kGrid, height: kGrid, x1: xs[0], x2: xs[1], y1: ys[0], y2: ys[1], className: "surface" }),
      Plot.contour(values, { width: kGrid, height: kGrid, x1: xs[0], x2: xs[1], y1: ys[0], y2: ys[1], stroke: "white", strokeOpacity: 0.6, thresholds, className: "contours" }),
      Plot.dot(markers, { x: "mu_s", y: "mu_r", fill: "aor_mean_deg", stroke: "black", r: 3.5, className: "result-markers", title: "title" }),
      // The contour values over the markers, so that dense markers do not hide them.
      Plot.text(contourLabels(values, thresholds, xs, ys), { x: "mu_s", y: "mu_r", text: (l) => levelText(l.value), fill: "white",
                stroke: "#222", strokeWidth: 2.5, paintOrder: "stroke", fontSize: 10, className: "contour-labels" }),
      Plot.text(stacked, { x: "mu_s", y: "mu_r", text: (m) => `×${m.n}`, dx: 6, dy: -8, textAnchor: "start", fill: "white",
                stroke: "black", strokeWidth: 2.5, paintOrder: "stroke", fontWeight: "bold", className: "replicate-labels" }),
    ],
  });
  const replicates = stacked.length
    ? `; ${d3.sum(stacked, (m) => m.n)} of them are replicates at ${stacked.length} position${stacked.length > 1 ? "s" : ""} (same inputs: one marker, their mean, labelled ×count)`
    : "";
  document.getElementById("surface-caption").textContent =
    `${values.length} predictions of model version ${answer.model_version} at ${rpm} rpm; ${atSpeed.length} simulated results ` +
    `at that speed as ${markers.length} markers (same colour scale)${replicates}; contours every ${fmt(thresholds[1] - thresholds[0], 2)} deg`;
  return atSpeed;
}

async function crossSection(preset, model, rpm, muR, atSpeed) {
  const xs = span(model.domain.mu_s);
  const points = d3.range(41).map((k) => ({ mu_s: xs[0] + (k * (xs[1] - xs[0])) / 40, mu_r: muR, rpm }));
  const answer = await post("/v1/predict", { preset, model_version: model.version, points });
  const line = answer.predictions.map((p, k) => ({ mu_s: points[k].mu_s, aor: p.aor_deg,
    ci_lo: p.ci95_deg[0], ci_hi: p.ci95_deg[1], pi_lo: p.pi95_deg[0], pi_hi: p.pi95_deg[1] }));
  const tol = Math.max(0.01, 0.02 * (span(model.domain.mu_r)[1] - span(model.domain.mu_r)[0]));
  const dots = atSpeed.filter((r) => near(r.mu_r, muR, tol));
  show("section-chart", {
    width: 560, height: 340, ...kMargins, x: { label: "mu_s [-]", domain: xs, ...kAxis },
    y: { label: "AoR [deg]", grid: true, ...kAxis },
    marks: [
      Plot.areaY(line, { x: "mu_s", y1: "pi_lo", y2: "pi_hi", fill: "#9ecae1", fillOpacity: 0.5, className: "band-pi95" }),
      Plot.areaY(line, { x: "mu_s", y1: "ci_lo", y2: "ci_hi", fill: "#3182bd", fillOpacity: 0.5, className: "band-ci95" }),
      Plot.line(line, { x: "mu_s", y: "aor", stroke: "#08306b", strokeWidth: 2, className: "prediction-line" }),
      Plot.dot(dots, { x: "mu_s", y: "aor_mean_deg", fill: "#d62728", r: 3.5, className: "section-points" }),
      Plot.frame(),
    ],
  });
  document.getElementById("section-caption").textContent =
    `mu_r = ${fmt(muR)}, ${rpm} rpm: prediction, 95 % interval of the mean (dark) and of a new run (light); ${dots.length} results with |mu_r - ${fmt(muR)}| <= ${fmt(tol, 2)}`;
}

function predictForm() {
  const field = (name, label, value) => el("label", {}, label, " ", el("input", { name, value, size: 6 }),
    el("span", { class: "field-error", "data-field": name }));
  const form = el("form", { id: "predict-form" }, field("mu_s", "mu_s [-]", "0.8"), field("mu_r", "mu_r [-]", "0.35"),
    field("rpm", "speed [rpm]", "20"), field("drum_diameter_m", "drum [m]", ""), field("particle_d50_m", "d50 [m]", ""),
    el("button", { type: "submit" }, "predict"),
    el("span", { class: "field-error", "data-field": "_form" }), el("div", { id: "prediction" }));
  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    showFormError(form, null);
    // Empty optional fields are left out: the drum is then the preset's, and no D/d50 is compared.
    const q = new URLSearchParams([...new FormData(form)].filter(([, v]) => v !== ""));
    q.set("preset", document.getElementById("model-preset").value);
    const out = document.getElementById("prediction");
    try {
      const p = await getData(`/v1/predict?${q}`);
      out.textContent = `AoR ${fmt(p.aor_deg, 4)} deg; 95 % interval of the mean [${p.ci95_deg.map((v) => fmt(v, 4)).join(", ")}] deg, ` +
        `of a new run [${p.pi95_deg.map((v) => fmt(v, 4)).join(", ")}] deg; Fr ${fmt(p.froude)}; model version ${p.model_version}` +
        (p.extrapolation ? ` — EXTRAPOLATION: outside the fitted domain in ${p.outside_domain.join(", ")}` : " — inside the fitted domain") +
        (p.scale_up ? `; scale-up by Froude similarity: as ${fmt(p.scale_up.model_drum_rpm, 3)} rpm in the model's ${p.scale_up.model_drum_diameter_m} m drum, ` +
          `D/d50 ${fmt(p.scale_up.model_d_over_d50, 3)} in its runs${p.scale_up.d_over_d50 !== null ? `, ${fmt(p.scale_up.d_over_d50, 3)} here` : ""}` +
          (p.scale_up.warning ? ` (${p.scale_up.warning})` : "") : "");
      out.className = p.extrapolation ? "extrapolation" : "";
    } catch (e) {
      out.textContent = "";
      showFormError(form, e);
    }
  });
  predictRanges().then((ranges) => showRanges(form, ranges)).catch((e) => console.warn(`ranges: ${e.message}`));
  return form;
}

export function modelView(root, timing) {
  const preset = el("select", { id: "model-preset" });
  let presets = null;
  const rpm = el("input", { id: "model-rpm", value: "20", size: 5 });
  const muR = el("input", { id: "model-mu-r", value: "", size: 5, placeholder: "auto" });
  const controls = el("form", { id: "model-controls" }, el("label", {}, "preset ", preset),
    el("label", {}, " speed [rpm] ", rpm), el("label", {}, " cross-section at mu_r [-] ", muR),
    el("button", { type: "submit" }, "draw"));
  root.replaceChildren(el("h2", { id: "model-title" }, "Model"), controls,
    el("div", { class: "row" },
      el("div", {}, el("h3", {}, "Predicted AoR over (mu_s, mu_r) with the simulated results (Fig. 6)"),
        el("div", { id: "surface-chart" }), el("p", { id: "surface-caption" })),
      el("div", {}, el("h3", {}, "Cross-section at fixed mu_r with the 95 % bands (Fig. 7)"),
        el("div", { id: "section-chart" }), el("p", { id: "section-caption" }))),
    el("div", { class: "row" },
      el("div", {}, el("h3", {}, "Coefficients"), el("table", { id: "coefficients" })),
      el("div", {}, el("h3", {}, "Versions"), el("table", { id: "versions" })),
      el("div", {}, el("h3", {}, "Predict"), predictForm())));
  let force = true;
  controls.addEventListener("submit", (ev) => { ev.preventDefault(); force = true; refresh(); });
  preset.addEventListener("change", () => { sessionStorage.setItem("repose.preset", preset.value); force = true; refresh(); });
  const refresh = async () => {
    if (!presets) {
      // Every preset the service knows; the one a model read without a preset answers for first.
      presets = await loadPresets();
      preset.replaceChildren(...presetOptions(presets, el));
      const names = presets.presets.map((x) => x.name);
      const kept = sessionStorage.getItem("repose.preset");
      preset.value = names.includes(kept) ? kept : routeDefault(presets, "GET", "/v1/model") || names[0];
    }
    const p = preset.value;
    const model = await get(`/v1/model?preset=${p}`);
    const versions = await get(`/v1/model/versions?preset=${p}`);
    const results = await get(`/v1/results?preset=${p}&limit=1`);
    if (!force && !model.changed && !versions.changed && !results.changed) return;
    force = false;
    const started = performance.now();
    coefficientTable(model.data);
    versionTable(versions.data.versions);
    const all = await allResults(p);
    const speed = Number(rpm.value);
    const atSpeed = await surface(p, model.data, speed, all);
    let fixed = Number(muR.value);
    if (muR.value === "") {
      // The mu_r of the results at this speed that most results share, else mid-domain.
      const count = d3.rollup(atSpeed, (v) => v.length, (r) => r.mu_r);
      fixed = count.size ? d3.greatest(count, ([, n]) => n)[0] : d3.mean(span(model.data.domain.mu_r));
    }
    await crossSection(p, model.data, speed, fixed, atSpeed);
    timing.rendered(performance.now() - started);
  };
  return refresh;
}
