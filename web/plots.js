// Small helpers over Observable Plot (the vendored global `Plot`): every chart gets a class the
// browser test counts marks by, axis labels carry their unit, and a chart replaces the previous
// one in its container.

export const Plot = window.Plot;

// Axis options that centre an axis's label along it, outside its tick labels (no arrow), so the
// label never sits on a tick as Plot's default corner placement can; give the chart room for it
// with kAxisMargins.
export const kCentredAxis = { labelAnchor: "center", labelArrow: "none" };
export const kAxisMargins = { marginLeft: 58, marginBottom: 42, marginTop: 14, marginRight: 18 };

// Renders `options` (a Plot.plot spec) into the element with this id, replacing what was there.
export function show(id, options) {
  const figure = Plot.plot({ style: { fontSize: "12px" }, ...options });
  figure.classList.add("chart");
  const box = document.getElementById(id);
  box.replaceChildren(figure);
  return figure;
}

// Moving mean and standard deviation over `window` samples, centred, as the paper's Fig. 5 draws.
export function moving(t, y, window) {
  const half = Math.floor(window / 2);
  const out = [];
  for (let i = 0; i < y.length; ++i) {
    const lo = Math.max(0, i - half), hi = Math.min(y.length, i + half + 1);
    let s = 0, s2 = 0;
    for (let k = lo; k < hi; ++k) { s += y[k]; s2 += y[k] * y[k]; }
    const n = hi - lo, mean = s / n;
    out.push({ t_s: t[i], mean, std: Math.sqrt(Math.max(0, s2 / n - mean * mean)) });
  }
  return out;
}

export const fmt = (v, digits = 3) =>
  v === null || v === undefined || Number.isNaN(v) ? "–" : Number(v).toPrecision(digits);

export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") node.className = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  node.append(...children.filter((c) => c !== null && c !== undefined));
  return node;
}

// Shows the API's error next to the form field it names (`data-field` spans), or at the form's
// foot when it names none; clears every earlier message first.
export function showFormError(form, error) {
  for (const span of form.querySelectorAll(".field-error")) span.textContent = "";
  if (!error) return;
  const field = error.field ? String(error.field).split(".").pop().replace(/\[\d+\]$/, "") : null;
  const span = (field && form.querySelector(`.field-error[data-field="${field}"]`)) ||
    form.querySelector('.field-error[data-field="_form"]');
  span.textContent = error.message;
}
