// The presets (fidelities) as the service lists them (GET /v1/presets): every preset the engine
// knows, with its purpose and stored results, and the preset each route takes when a request
// names none. No view writes a preset name of its own; the list is read once per view.
import { getData } from "./api.js";

export async function loadPresets() {
  return getData("/v1/presets");
}

// The preset `METHOD path` takes when a request names none (route_defaults), or null.
export function routeDefault(list, method, path) {
  const d = list.route_defaults.find((r) => r.method === method && r.path === path);
  return d ? d.preset : null;
}

// One <option> per preset: "coarse (58 results)", its purpose as the tooltip.
export function presetOptions(list, el, { prefix = "", label = (p) => p.name } = {}) {
  return list.presets.map((p) =>
    el("option", { value: prefix + p.name, title: p.purpose, "data-preset": p.name },
      `${label(p)} (${p.n_results} result${p.n_results === 1 ? "" : "s"})`));
}
