// The allowed range of every input the forms take, as the service documents it: GET
// /openapi.json, whose ranges are generated from the one table every route validates with
// (quantities/input_ranges.hpp, which the CLI's flags read too). No view writes a range of its
// own: each input shows its range beside it and in its tooltip. The form still posts what is
// typed, so a value out of range gets the service's own error beside the field.
import { getData } from "./api.js";

let documentOnce = null;
function openapi() {
  documentOnce ??= getData("/openapi.json");
  return documentOnce;
}

// A bound as the service writes it (C's %g): 10, 0.1, 1e-06.
function bound(v) {
  if (v === 0 || (Math.abs(v) >= 1e-4 && Math.abs(v) < 1e6)) return String(Number(v.toPrecision(6)));
  const [m, e] = v.toExponential().split("e");
  return `${Number(Number(m).toPrecision(6))}e${e.startsWith("-") ? "-" : "+"}${e.replace(/^[-+]/, "").padStart(2, "0")}`;
}

// "[0, 10]", "(0, 90)", "[1e-06, 0.1]": an interval as the service's range errors write it.
export function rangeText(s) {
  const loOpen = s.exclusiveMinimum !== undefined, hiOpen = s.exclusiveMaximum !== undefined;
  const lo = loOpen ? s.exclusiveMinimum : s.minimum, hi = hiOpen ? s.exclusiveMaximum : s.maximum;
  return `${loOpen ? "(" : "["}${bound(lo)}, ${bound(hi)}${hiOpen ? ")" : "]"}`;
}

const bounded = (s) => s && (s.minimum ?? s.exclusiveMinimum) !== undefined && (s.maximum ?? s.exclusiveMaximum) !== undefined;

// {name: schema} of GET /v1/predict's number parameters.
export async function predictRanges() {
  const d = await openapi();
  return Object.fromEntries(d.paths["/v1/predict"].get.parameters.filter((p) => bounded(p.schema)).map((p) => [p.name, p.schema]));
}

// {name: schema} of the job spec's number fields (POST /v1/jobs, a sweep's base).
export async function specRanges() {
  const d = await openapi();
  return Object.fromEntries(Object.entries(d.components.schemas.Spec.properties).filter(([, s]) => bounded(s)));
}

// Shows the range of each input of `form` that `ranges` names: a hint after the input
// (.range-hint), the tooltip and data-range.
export function showRanges(form, ranges) {
  for (const input of form.querySelectorAll("input[name]")) {
    const s = ranges[input.name];
    if (!bounded(s)) continue;
    const text = rangeText(s);
    input.title = `allowed: ${text}`;
    input.dataset.range = text;
    let hint = input.parentElement.querySelector(".range-hint");
    if (!hint) {
      hint = document.createElement("span");
      hint.className = "range-hint";
      input.after(hint);
    }
    hint.textContent = text;
  }
}
