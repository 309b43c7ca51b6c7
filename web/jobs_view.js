// Jobs and sweeps: every job's status, a progress bar with its ETA and the current AoR, a cancel
// button; a form that posts a job or a sweep (the API's validation error shows beside the field
// it names; its presets are the service's, GET /v1/presets); the newest sweeps the service holds
// (GET /v1/sweeps, wherever they were posted from) with their overall progress.
import { get, post, del } from "./api.js";
import { el, fmt, showFormError } from "./plots.js";
import { loadPresets, presetOptions, routeDefault } from "./presets.js";
import { showRanges, specRanges } from "./ranges.js";
import { EtaTracker } from "./eta.js";

const kPage = 100;
const kSweeps = 10;

function progressCell(job, etas) {
  const pct = Math.round(100 * (job.progress || 0));
  const eta_s = etas.eta(job);
  const eta = eta_s !== null ? ` · ETA ${fmt(eta_s, 2)} s` : "";
  return el("td", {},
    el("div", { class: "bar", title: `${pct} %` }, el("div", { class: "fill", style: `width:${pct}%` })),
    el("span", { class: "bar-text" }, `${pct} %${eta}`));
}

// A result's steady mean with the error of that mean (aor_sd_deg: the standard error from the
// steady window's autocorrelation); the series' own scatter (aor_std_deg, the standard deviation
// of the samples) is no uncertainty of the mean, so it is named as what it is.
function aorCell(job) {
  const r = job.result;
  if (r) {
    const scatter = `the samples' standard deviation over the steady window: ${fmt(r.aor_std_deg, 2)} deg`;
    const text = r.aor_sd_deg !== null && r.aor_sd_deg !== undefined
      ? `${fmt(r.aor_mean_deg, 4)} ± ${fmt(r.aor_sd_deg, 2)}`
      : `${fmt(r.aor_mean_deg, 4)} (sd ${fmt(r.aor_std_deg, 2)})`;
    return el("td", { class: "aor", title: `steady mean ± its standard error; ${scatter}` }, text);
  }
  // The current AoR means something once the drum turns (the API reports 0 while filling).
  if (job.status === "running" && job.phase === "rotate" && job.current_aor_deg !== null)
    return el("td", {}, `${fmt(job.current_aor_deg, 4)} (now)`);
  return el("td", {}, "");
}

function row(job, refresh, etas) {
  const inputs = job.inputs || {};
  const live = job.status === "queued" || job.status === "running";
  const cancel = live
    ? el("button", { class: "cancel", "data-job": job.id, onclick: async (ev) => {
        ev.target.disabled = true;
        try { await del(`/v1/jobs/${job.id}`); } catch (e) { ev.target.title = e.message; }
        refresh();
      } }, "cancel")
    : null;
  return el("tr", { class: `job ${job.status}`, "data-job": job.id },
    el("td", {}, el("a", { href: `#job/${job.id}` }, String(job.id))),
    el("td", {}, job.preset), el("td", {}, fmt(inputs.mu_s)), el("td", {}, fmt(inputs.mu_r)),
    el("td", {}, fmt(inputs.rpm)), el("td", { class: "status" }, job.status + (job.phase && job.status === "running" ? ` (${job.phase})` : "")),
    progressCell(job, etas), aorCell(job), el("td", {}, cancel));
}

const list = (text) => text.split(/[\s,;]+/).filter((s) => s !== "").map(Number);

async function submit(form, refresh) {
  const f = new FormData(form);
  const kind = f.get("kind");
  showFormError(form, null);
  try {
    if (kind === "job") {
      const body = { preset: f.get("preset"), mu_s: Number(f.get("mu_s")), mu_r: Number(f.get("mu_r")),
                     rpm: Number(f.get("rpm")) };
      if (f.get("force")) body.force = true;
      const job = await post("/v1/jobs", body);
      form.querySelector(".form-note").textContent = `job ${job.id} ${job.created ? "queued" : "exists already"}`;
    } else {
      const body = { preset: f.get("preset"),
                     grid: { mu_s: list(f.get("mu_s")), mu_r: list(f.get("mu_r")), rpm: list(f.get("rpm")) } };
      const sweep = await post("/v1/sweeps", body);
      form.querySelector(".form-note").textContent = `sweep ${sweep.id}: ${sweep.job_ids.length} jobs`;
    }
    refresh();
  } catch (e) {
    form.querySelector(".form-note").textContent = "";
    showFormError(form, e);
  }
}

function field(name, label, value) {
  return el("label", {}, label, " ", el("input", { name, value, size: 14 }),
    el("span", { class: "field-error", "data-field": name }));
}

function buildForm(refresh) {
  const form = el("form", { id: "post-form", class: "post-form" },
    el("label", {}, "post ", el("select", { name: "kind" },
      el("option", { value: "job" }, "one job"), el("option", { value: "sweep" }, "a sweep (grid)"))),
    el("label", {}, "preset ", el("select", { name: "preset" }),
      el("span", { class: "field-error", "data-field": "preset" })),
    field("mu_s", "mu_s [-]", "0.5"), field("mu_r", "mu_r [-]", "0.1"), field("rpm", "speed [rpm]", "20"),
    el("label", {}, el("input", { type: "checkbox", name: "force" }), " again if identical"),
    el("button", { type: "submit" }, "post"),
    el("span", { class: "field-error", "data-field": "_form" }), el("span", { class: "form-note" }));
  form.querySelector('select[name="kind"]').addEventListener("change", (ev) => {
    const sweep = ev.target.value === "sweep";
    for (const [name, one, many] of [["mu_s", "0.5", "0.2, 0.5, 0.8"], ["mu_r", "0.1", "0.05, 0.3"], ["rpm", "20", "10, 30"]])
      form.querySelector(`input[name="${name}"]`).value = sweep ? many : one;
  });
  form.addEventListener("submit", (ev) => { ev.preventDefault(); submit(form, refresh); });
  return form;
}

// The preset list of the form: every preset the service knows. A job must name its preset (POST
// /v1/jobs has no default: a run costs seconds to hours by preset), so none is chosen for the
// user unless the route documents a default.
function fillPresets(form, presets) {
  const select = form.querySelector('select[name="preset"]');
  const fallback = routeDefault(presets, "POST", "/v1/jobs");
  const unchosen = el("option", { value: "", disabled: true }, "choose a preset");
  select.replaceChildren(...(fallback ? [] : [unchosen]), ...presetOptions(presets, el));
  select.value = fallback || "";
}

// A sweep's line; its ETA shown by the same rule as a job's (it runs until its progress is 1).
function sweepItem(s, etas) {
  const c = s.counts || {};
  const eta = etas.eta({ id: s.id, status: s.progress < 1 ? "running" : "done", phase: null, progress: s.progress, eta_s: s.eta_s });
  return el("li", { "data-sweep": s.id }, `sweep ${s.id} (${s.kind}, ${s.created_at}): ${s.total} jobs, ` +
    `${Math.round(100 * s.progress)} % done` + (eta !== null ? `, ETA ${fmt(eta, 2)} s` : "") +
    ` — ${Object.entries(c).filter(([, n]) => n).map(([k, n]) => `${n} ${k}`).join(", ")}`);
}

export function jobsView(root, timing) {
  const table = el("table", { id: "jobs-table" }, el("thead", {}, el("tr", {},
    ...["id", "preset", "mu_s [-]", "mu_r [-]", "speed [rpm]", "status", "progress, ETA",
        "AoR [deg]: steady mean ± standard error", ""]
      .map((h) => el("th", {}, h)))), el("tbody", {}));
  const summary = el("p", { id: "jobs-summary" });
  const sweeps = el("ul", { id: "sweeps" });
  const sweepsTitle = el("h2", { id: "sweeps-title" }, "Sweeps");
  let refresh, presets = null;
  const etas = new EtaTracker(), sweepEtas = new EtaTracker();
  const form = buildForm(() => refresh());
  root.replaceChildren(el("h2", {}, "Post"), form, el("h2", {}, "Jobs"), summary, table, sweepsTitle, sweeps);

  refresh = async () => {
    if (!presets) {
      presets = await loadPresets();
      fillPresets(form, presets);
      showRanges(form, await specRanges());
    }
    const { data, changed } = await get(`/v1/jobs?limit=${kPage}`);
    if (changed) {
      const started = performance.now();
      const counts = {};
      for (const j of data.jobs) counts[j.status] = (counts[j.status] || 0) + 1;
      summary.textContent = `${data.total} jobs; the newest ${data.jobs.length}: ` +
        Object.entries(counts).map(([s, n]) => `${n} ${s}`).join(", ");
      table.tBodies[0].replaceChildren(...data.jobs.map((j) => row(j, refresh, etas)));
      timing.rendered(performance.now() - started);
    }
    const list = await get(`/v1/sweeps?limit=${kSweeps}`);
    if (list.changed) {
      const { sweeps: items, total } = list.data;
      sweepsTitle.textContent = total > items.length ? `Sweeps: the newest ${items.length} of ${total}` : `Sweeps (${total})`;
      sweeps.replaceChildren(...(items.length ? items.map((s) => sweepItem(s, sweepEtas)) : [el("li", { class: "none" }, "no sweep posted yet")]));
    }
  };
  return refresh;
}
