// The dashboard: polls GET /v1/dashboard/summary and renders it. Plain DOM, no framework, no build step.
// ?poll_s=N sets the polling period (default 2 s).
"use strict";

const POLL_MS = Math.max(250, 1000 * (Number(new URLSearchParams(location.search).get("poll_s")) || 2));
const SPARK_POINTS = 60;
const spark = [];
const cards = new Map(); // gallery key → card element, kept so that a thumbnail is fetched once

// API keys (orchestrator/auth.py): this page and its files load without one, a browser having no way to send it
// with a page load; every data request sends it. On a 401 the page asks for it and keeps it in this tab's
// sessionStorage (gone when the tab closes). With no keys configured nothing answers 401 and nothing is asked.
const KEY_ITEM = "ovalgrasp-api-key";
const keyWaiters = []; // requests refused for want of a key, sent again once one is entered
// Storage can be disabled: the key then lasts as long as the page.
const loadKey = () => { try { return sessionStorage.getItem(KEY_ITEM) || ""; } catch { return ""; } };
const saveKey = (key) => { try { sessionStorage.setItem(KEY_ITEM, key); } catch { /* kept in memory only */ } };
const dropKey = () => { try { sessionStorage.removeItem(KEY_ITEM); } catch { /* nothing stored */ } };
let apiKey = loadKey();

const auth = () => (apiKey ? { Authorization: `Bearer ${apiKey}` } : {});

function needKey(sent, retry) {
  if (sent !== apiKey) return retry(); // a key was entered while this request was out: try that one
  keyWaiters.push(retry);
  const form = document.getElementById("key-form");
  if (!sent && !form.hidden) return; // already asking (and maybe saying why)
  if (sent) { // refused: an unknown key, or one since removed
    apiKey = "";
    dropKey();
  }
  document.getElementById("key-note").textContent = sent ? "key refused" : "";
  form.hidden = false;
  document.body.dataset.state = "key";
  const overall = document.getElementById("overall");
  overall.className = "pill unknown";
  overall.textContent = sent ? "API key refused" : "API key required";
  document.getElementById("api-key").focus();
}

document.getElementById("key-form").addEventListener("submit", (event) => {
  event.preventDefault();
  const input = document.getElementById("api-key");
  apiKey = input.value.trim();
  input.value = "";
  saveKey(apiKey);
  event.target.hidden = true;
  for (const retry of keyWaiters.splice(0)) retry();
});

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c != null) e.append(c); // strings become text nodes: no HTML from the API
  return e;
}

const fixed = (x, d = 2) => (x == null ? "–" : x.toFixed(d));
const seconds = (x) => (x == null ? "–" : x < 1 ? `${Math.round(x * 1000)} ms` : `${x.toFixed(2)} s`);

function show(name, text, value) {
  for (const e of document.querySelectorAll(`[data-metric="${name}"]`)) {
    e.textContent = text;
    e.dataset.value = value == null ? "" : String(value);
  }
}

function bar(id, value, limit) {
  document.getElementById(id).style.width = `${limit ? Math.min(100, (100 * (value || 0)) / limit) : 0}%`;
}

function uptime(s) {
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60);
  return h ? `${h} h ${m} min` : m ? `${m} min` : `${Math.floor(s)} s`;
}

function renderKpis(sum) {
  const r = sum.requests, q = sum.queue, w = r.window_by_status;
  const count = (pred) => Object.entries(w).filter(([s]) => pred(Number(s))).reduce((a, [, n]) => a + n, 0);
  show("window", fixed(sum.window_s, 0), sum.window_s);
  show("uptime", uptime(sum.uptime_s), sum.uptime_s);
  show("mode", sum.stages_in_process ? "in-process" : "over gRPC", null);
  show("throughput", fixed(r.grasps_per_s), r.grasps_per_s);
  show("grasps-total", String(r.grasps_total), r.grasps_total);
  show("http-rate", fixed(r.per_s), r.per_s);
  show("requests-total", String(r.total), r.total);
  const failures = sum.stages.reduce((a, s) => a + s.errors, 0);
  show("errors", String(failures), failures);
  show("http-5xx", String(count((s) => s >= 500)), null);
  show("rejected", String(count((s) => s >= 400 && s < 500 && s !== 429)), null);
  show("busy", String(w["429"] || 0), w["429"] || 0);
  show("latency-p50", seconds(r.p50_s), r.p50_s);
  show("latency-p95", seconds(r.p95_s), r.p95_s);
  show("running", String(q.running), q.running);
  show("max-running", String(q.max_running), q.max_running);
  show("waiting", String(q.waiting), q.waiting);
  show("max-waiting", String(q.max_waiting), q.max_waiting);
  bar("running-bar", q.running, q.max_running);
  bar("waiting-bar", q.waiting, q.max_waiting);
  const backlog = !q.jobs_enabled ? "off" : q.jobs_backlog == null ? "Redis unreachable" : String(q.jobs_backlog);
  show("jobs-backlog", backlog, q.jobs_backlog);
  document.getElementById("jobs-limit").textContent = q.jobs_enabled ? `/ ${q.jobs_max_backlog}` : "";
  bar("jobs-bar", q.jobs_backlog, q.jobs_max_backlog);

  const statuses = document.getElementById("statuses");
  statuses.replaceChildren(...Object.entries(r.by_status).sort().map(
    ([s, n]) => el("span", { class: `chip s${s[0]}`, "data-status": s }, `${s} × ${n}`)));

  spark.push(r.grasps_per_s);
  if (spark.length > SPARK_POINTS) spark.shift();
  const top = Math.max(...spark, 0.01);
  const points = spark.map((v, i) => `${(120 * i) / (SPARK_POINTS - 1)},${28 - (26 * v) / top - 1}`);
  document.querySelector("#spark polyline").setAttribute("points", points.join(" "));
}

function health(ok) {
  return ok == null ? el("span", { class: "dot unknown" }, "unknown") : ok ? el("span", { class: "dot up" }, "serving")
    : el("span", { class: "dot down" }, "down");
}

function renderStages(sum) {
  const body = document.querySelector("#stages tbody");
  body.replaceChildren(...sum.stages.map((s) => el("tr", { "data-stage": s.stage, "data-healthy": String(s.healthy) },
    el("th", {}, s.stage),
    el("td", { "data-field": "health" }, health(s.healthy)),
    el("td", { "data-field": "replicas" }, ...(s.replicas.length
      ? s.replicas.map((r) => el("span", { class: `replica ${r.healthy ? "up" : "down"}`, title: r.address }, r.address))
      : ["in-process"])),
    el("td", { "data-field": "calls" }, String(s.calls)),
    el("td", { "data-field": "calls_per_s" }, fixed(s.calls_per_s)),
    el("td", { "data-field": "p50" }, seconds(s.p50_s)),
    el("td", { "data-field": "p95" }, seconds(s.p95_s)),
    el("td", { "data-field": "mean" }, seconds(s.mean_s)),
    el("td", { "data-field": "errors", class: s.errors ? "bad" : "" }, String(s.errors)),
    el("td", { "data-field": "calls_total" }, String(s.calls_total)),
    el("td", { "data-field": "errors_total" }, String(s.errors_total)))));

  const overall = document.getElementById("overall");
  const down = sum.stages.filter((s) => s.healthy === false).map((s) => s.stage);
  const known = sum.stages.every((s) => s.healthy != null);
  overall.className = `pill ${down.length ? "down" : known ? "up" : "unknown"}`;
  overall.textContent = down.length ? `degraded: ${down.join(", ")} down` : known ? "all stages serving" : "probing…";
}

function thumbnail(url) {
  // Fetched, not an <img src>: an image load cannot carry the key. Its object URL is revoked with its card.
  const img = el("img", { alt: "overlay" });
  let tries = 0;
  async function load() {
    const sent = apiKey;
    const res = await fetch(url, { headers: auth(), cache: "no-store" }).catch(() => null);
    if (res?.status === 401) return needKey(sent, load);
    const blob = res?.ok ? await res.blob().catch(() => null) : null;
    if (blob) {
      if (img.isConnected) img.src = URL.createObjectURL(blob); // a card dropped meanwhile needs none
      return;
    }
    // A job's artifacts are written just after its answer is recorded: retry a missing one a few times.
    if (++tries <= 3) setTimeout(load, 1500);
    else img.replaceWith(el("div", { class: "noimg" }, "overlay expired"));
  }
  load();
  return img;
}

function forget(c) {
  const src = c.querySelector("img")?.src;
  if (src?.startsWith("blob:")) URL.revokeObjectURL(src);
}

function card(r) {
  const d = r.decomposition;
  const lines = [];
  if (d) {
    lines.push(el("div", { class: "object" }, d.object, d.analogy_of ? ` (like ${d.analogy_of})` : null));
    if (d.desirable.length) lines.push(el("div", { class: "parts good" }, `+ ${d.desirable.join(", ")}`));
    if (d.undesirable.length) lines.push(el("div", { class: "parts bad" }, `− ${d.undesirable.join(", ")}`));
  }
  if (r.status === 200) {
    lines.push(el("div", { class: "selected", "data-field": "selected_part" },
      r.no_grasp_reason ? `no grasp: ${r.no_grasp_reason.replaceAll("_", " ")}`
        : r.selected_part ? `grasp on ${r.selected_part}` : "grasp off every mask"));
    if (r.scores) {
      lines.push(el("div", { class: "scores", "data-field": "scores" },
        `score ${fixed(r.scores.total_score, 1)} = contact ${fixed(r.scores.contact_score, 1)} + z ${fixed(r.scores.z_axis_score, 1)}`));
    }
    lines.push(el("div", { class: "meta" }, `${seconds(r.total_s)} · ${r.candidates} candidates`));
  } else {
    lines.push(el("div", { class: "why" }, `${r.field || ""}: ${r.detail || ""}`));
  }
  const at = new Date(r.at).toLocaleTimeString();
  return el("article", { class: `card s${String(r.status)[0]}`, "data-request-id": r.request_id || "",
                         "data-status": String(r.status) },
    r.overlay_url ? thumbnail(r.overlay_url) : el("div", { class: "noimg" }, `HTTP ${r.status}`),
    el("div", { class: "body" },
      el("div", { class: "head" }, el("span", { class: `chip s${String(r.status)[0]}` }, String(r.status)), ` ${at}`),
      el("div", { class: "task" }, r.task ? `“${r.task}”` : "(no task)"), ...lines));
}

function renderGallery(sum) {
  const gallery = document.getElementById("gallery");
  if (!sum.recent.length) return;
  const keep = new Map();
  const shown = sum.recent.map((r) => {
    const key = r.request_id || `${r.at}-${r.status}`;
    const c = cards.get(key) || card(r);
    keep.set(key, c);
    return c;
  });
  for (const [k, c] of cards) if (!keep.has(k)) forget(c);
  cards.clear();
  for (const [k, c] of keep) cards.set(k, c);
  gallery.replaceChildren(...shown);
}

async function poll() {
  const sent = apiKey;
  try {
    const res = await fetch("/v1/dashboard/summary", { cache: "no-store", headers: auth() });
    if (res.status === 401) return needKey(sent, poll); // no polling without a key: it resumes with one
    if (!res.ok) throw new Error(`HTTP ${res.status}`);
    const sum = await res.json();
    renderKpis(sum);
    renderStages(sum);
    renderGallery(sum);
    document.getElementById("updated").textContent = new Date(sum.generated_at).toLocaleTimeString();
    document.body.dataset.state = "live";
    document.body.dataset.polls = String(Number(document.body.dataset.polls) + 1);
  } catch (err) {
    document.body.dataset.state = "stale";
    const overall = document.getElementById("overall");
    overall.className = "pill down";
    overall.textContent = `orchestrator unreachable (${err.message})`;
  }
  setTimeout(poll, POLL_MS);
}

poll();
