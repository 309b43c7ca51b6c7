// The dashboard's entry: picks the view from the URL's hash (#jobs, #job/ID, #model,
// #diagnosis), polls it once a second (conditional GETs: unchanged answers are 304s and redraw
// nothing) and records how long it takes to show: window.reposeTimings.firstPaint_ms (page start
// to the view's first complete drawing) and .updates (per poll that changed something: the whole
// cycle and the drawing alone, ms), which the browser test reads.
import { get, traffic } from "./api.js";
import { jobsView } from "./jobs_view.js";
import { jobView } from "./job_view.js";
import { modelView } from "./model_view.js";
import { diagnosisView } from "./diagnosis_view.js";

const kPollMs = 1000;
const timings = (window.reposeTimings = { view: null, firstPaint_ms: null, updates: [], traffic });
let generation = 0;

function pick(hash) {
  const [name, arg] = hash.replace(/^#/, "").split("/");
  if (name === "job" && arg) return { name: "job", make: (root, t) => jobView(root, Number(arg), t) };
  if (name === "model") return { name, make: modelView };
  if (name === "diagnosis") return { name, make: diagnosisView };
  return { name: "jobs", make: jobsView };
}

async function health() {
  try {
    const h = (await get("/v1/health")).data;
    document.getElementById("health").textContent = `${h.status} · version ${h.version} · executor ${h.executor}`;
  } catch (e) {
    document.getElementById("health").textContent = `service unreachable: ${e.message}`;
  }
}

async function start() {
  const mine = ++generation;
  const view = pick(location.hash);
  const begun = generation === 1 ? 0 : performance.now();
  timings.view = view.name;
  timings.firstPaint_ms = null;
  timings.updates = [];
  for (const a of document.querySelectorAll("nav a")) a.classList.toggle("active", a.dataset.view === view.name);
  let drawn = null;
  const timing = { rendered: (ms) => { drawn = ms; } };
  const refresh = view.make(document.getElementById("view"), timing);
  const error = document.getElementById("view-error");
  while (mine === generation) {
    const cycle = performance.now();
    drawn = null;
    try {
      await refresh();
      error.textContent = "";
    } catch (e) {
      error.textContent = `${e.message}`;
    }
    if (mine !== generation) return;
    if (drawn !== null) {
      if (timings.firstPaint_ms === null) {
        timings.firstPaint_ms = performance.now() - begun;
        document.body.dataset.painted = view.name;
      } else {
        timings.updates.push({ cycle_ms: performance.now() - cycle, draw_ms: drawn });
      }
    }
    await new Promise((r) => setTimeout(r, kPollMs));
  }
}

window.addEventListener("hashchange", start);
health();
setInterval(health, 10000);
start();
