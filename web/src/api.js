// The workbench's client for the server's JSON endpoints (docs/serve.md). Every request
// carries the per-run token that the server wrote into the page; nothing else is sent.

const token = document.querySelector('meta[name="asmplan-token"]')?.content ?? '';

async function call(method, url, body, signal) {
  const headers = { 'X-Asmplan-Token': token };
  let payload;
  if (body !== undefined) {
    if (typeof body === 'string') {
      headers['Content-Type'] = 'text/plain; charset=utf-8';
      payload = body;
    } else {
      headers['Content-Type'] = 'application/json';
      payload = JSON.stringify(body);
    }
  }
  const res = await fetch(url, { method, headers, body: payload, signal });
  const text = await res.text();
  let json = null;
  try { json = JSON.parse(text); } catch { json = { error: text }; }
  return { status: res.status, ok: res.ok, exit: Number(res.headers.get('X-Asmplan-Exit') ?? '0'), json };
}

const q = (p) => encodeURIComponent(p);

export const api = {
  files: () => call('GET', '/api/files'),
  read: (path) => call('GET', `/api/file?path=${q(path)}`),
  save: (path, text) => call('PUT', `/api/file?path=${q(path)}`, text),
  prelude: () => call('GET', '/api/prelude'),
  check: (path, text, signal) => call('POST', '/api/check', { path, text }, signal),
  plan: (path, text, optimal, signal) => call('POST', '/api/plan', { path, text, optimal }, signal),
  lower: (path, text, optimal, signal) => call('POST', '/api/lower', { path, text, optimal }, signal),
  run: (path, text, optimal, faults, replan, signal) => call('POST', '/api/run', { path, text, optimal, faults, ...(replan ? { replan: true } : {}) }, signal),
};
