// The dashboard's only way to the server: the public JSON routes. GETs are conditional (the
// server tags every answer with an ETag; we send it back as If-None-Match and a 304 means
// "unchanged", so polling costs a few header bytes), errors become ApiError with the server's
// {code, message, field}.

export class ApiError extends Error {
  constructor(status, body) {
    const e = (body && body.error) || {};
    super(e.message || `HTTP ${status}`);
    this.status = status;
    this.code = e.code || "http_" + status;
    this.field = e.field || null;
  }
}

const held = new Map(); // url -> {etag, data}
export const traffic = { requests: 0, notModified: 0 };

async function bodyOf(response) {
  const text = await response.text();
  try {
    return text ? JSON.parse(text) : null;
  } catch {
    return { error: { message: text.slice(0, 200) } };
  }
}

// GET url; resolves to {data, changed}: changed is false when the server said 304.
export async function get(url) {
  const last = held.get(url);
  const headers = last ? { "If-None-Match": last.etag } : {};
  traffic.requests++;
  const response = await fetch(url, { headers, cache: "no-store" });
  if (response.status === 304 && last) {
    traffic.notModified++;
    return { data: last.data, changed: false };
  }
  const data = await bodyOf(response);
  if (!response.ok) throw new ApiError(response.status, data);
  const etag = response.headers.get("ETag");
  if (etag) held.set(url, { etag, data });
  return { data, changed: true };
}

export async function getData(url) {
  return (await get(url)).data;
}

async function send(method, url, body) {
  traffic.requests++;
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  const response = await fetch(url, init);
  const data = await bodyOf(response);
  if (!response.ok) throw new ApiError(response.status, data);
  return data;
}

export const post = (url, body) => send("POST", url, body);
export const del = (url) => send("DELETE", url);
