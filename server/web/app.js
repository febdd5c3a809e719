// The aeroel web page: no framework, no build step. Talks to the daemon's /v1 API; the plot
// follows a case's /events stream (Server-Sent Events), one point per `sample` event.
"use strict";

const $ = (id) => document.getElementById(id);
let selected = null;      // id of the case being watched
let source = null;        // its EventSource
let series = null;        // {x: column, ys: [columns], points: [{x, y: {...}}]}
let redraw = false;

async function api(path, options = {}) {
  const response = await fetch(path, options);
  const text = await response.text();
  let body = null;
  try { body = text ? JSON.parse(text) : null; } catch (e) { body = text; }
  return { status: response.status, body, headers: response.headers };
}

function problemText(body) {
  if (!body || typeof body !== "object") return String(body);
  const lines = [body.detail || body.title || "error"];
  for (const e of body.errors || []) {
    lines.push(`${e.path}${e.value === null || e.value === undefined ? "" : " = " + JSON.stringify(e.value)}: ${e.rule}`);
  }
  return lines.join("\n");
}

// ------------------------------------------------------------------ submission

async function loadPresets() {
  const r = await api("/v1/presets");
  const select = $("preset");
  for (const p of r.body.presets) {
    const option = document.createElement("option");
    option.value = p.name;
    option.textContent = `${p.name} — ${p.description}`;
    select.appendChild(option);
  }
}

// "path=value" lines: the value is JSON when it parses, a string otherwise (as `aeroel --set`).
function parseOverrides(text) {
  const overrides = {};
  for (const raw of text.split("\n")) {
    const line = raw.trim();
    if (!line) continue;
    const eq = line.indexOf("=");
    if (eq < 1) throw new Error(`override "${line}" is not path=value`);
    const value = line.slice(eq + 1).trim();
    try { overrides[line.slice(0, eq).trim()] = JSON.parse(value); }
    catch (e) { overrides[line.slice(0, eq).trim()] = value; }
  }
  return overrides;
}

async function submit(bodyText) {
  const out = $("submit-result");
  out.className = "";
  out.textContent = "submitting…";
  const r = await api("/v1/cases", { method: "POST", headers: { "Content-Type": "application/json" }, body: bodyText });
  if (r.status === 202) {
    watch(r.body.id);
    out.textContent = `queued as case ${r.body.id}`;
    await refreshCases();
  } else {
    out.className = "error";
    out.textContent = `${r.status}: ${problemText(r.body)}`;
  }
}

$("preset-form").addEventListener("submit", (event) => {
  event.preventDefault();
  let overrides;
  try { overrides = parseOverrides($("overrides").value); }
  catch (e) { $("submit-result").className = "error"; $("submit-result").textContent = e.message; return; }
  submit(JSON.stringify({ preset: $("preset").value, overrides }));
});
$("json-form").addEventListener("submit", (event) => {
  event.preventDefault();
  submit($("case-json").value);
});

// ------------------------------------------------------------------ case list

function cell(row, content) {
  const td = document.createElement("td");
  if (content instanceof Node) td.appendChild(content); else td.textContent = content;
  row.appendChild(td);
  return td;
}

async function refreshCases() {
  const r = await api("/v1/cases?limit=50");
  if (r.status !== 200) return;
  const rows = $("case-rows");
  rows.replaceChildren();
  for (const c of r.body.cases) {
    const tr = document.createElement("tr");
    tr.dataset.id = c.id;
    if (c.id === selected) tr.className = "selected";
    cell(tr, String(c.id));
    cell(tr, c.name);
    cell(tr, c.kind);
    const status = cell(tr, c.status);
    status.className = `status ${c.status}`;
    const bar = document.createElement("progress");
    bar.max = 1;
    bar.value = c.progress;
    cell(tr, bar);
    cell(tr, c.created.replace("T", " ").slice(0, 19));
    const actions = document.createElement("span");
    if (c.status === "queued" || c.status === "running") {
      const cancel = document.createElement("button");
      cancel.textContent = "cancel";
      cancel.addEventListener("click", async (event) => {
        event.stopPropagation();
        await api(`/v1/cases/${c.id}`, { method: "DELETE" });
        refreshCases();
      });
      actions.appendChild(cancel);
    }
    cell(tr, actions);
    tr.addEventListener("click", () => watch(c.id));
    rows.appendChild(tr);
  }
}

async function refreshHealth() {
  const r = await api("/readyz").catch(() => null);
  let text = "not ready";
  if (r && r.body && r.body.executor === "slurm") {
    text = r.body.scheduler_reachable
      ? `${r.status === 200 ? "ready" : "not ready"} · Slurm, ${r.body.jobs_in_flight}/${r.body.max_jobs} jobs`
      : "not ready · Slurm unreachable";
  } else if (r && r.status === 200) {
    text = `ready · ${r.body.workers} workers`;
  }
  $("health").textContent = text;
}

// ------------------------------------------------------------------ live plot

// Which columns to draw, from what the series has: a moving airfoil's history (alpha, the
// lift and moment coefficients, the plunge) when present; the convergence of a steady flow case
// (residual, on a log scale, and cl against the iteration); the energy balance of a
// structure case else; a flutter search's or boundary's runs (sigma and frequency against U*,
// and the runs map of V_f against M); a boundary of several Mach numbers (a parent case, whose
// series has a row per finished Mach point): V_f against M as the points arrive.
function chooseColumns(columns) {
  const x = ["t_s", "t", "iteration", "step", "u_star"].find((c) => columns.includes(c));
  const has = (c) => columns.includes(c);
  let ys;
  if (has("alpha_deg") || has("alpha")) {
    ys = [has("alpha_deg") ? "alpha_deg" : "alpha", "cl", "cm", "h_over_c", "h"].filter(has);
  } else if (has("residual")) {
    ys = ["residual", "cl", "cm"].filter(has);
  } else if (has("growth_rate")) {
    ys = ["growth_rate", "frequency"];
    // A flutter search's or boundary's runs: also where each ran, V_f against M.
    if (has("mach")) ys.push(runsMap);
  } else if (has("flutter_speed_index")) {
    ys = [runsMap];
  } else if (has("total_J")) {
    ys = ["total_J", "energy_error_J"].filter(has);
  } else {
    ys = columns.filter((c) => c !== x && c !== "step").slice(0, 2);
  }
  return { x, ys };
}

// The runs of a flutter search or boundary as points in the (M, V_f) plane, V_f = U*/sqrt(mu)
// with mu from the case: red where sigma > 0 (growing), blue where it decays. The boundary
// lies between them and fills in as the runs arrive.
const runsMap = "runs-map";
let runsMu = null;
// A parent boundary's points: V_f of each Mach number's lowest flutter crossing.
const isBoundaryPoints = () => series.points.length > 0 && "flutter_speed_index" in series.points[0].y;

function drawRunsMap(canvas) {
  const { g, width, height } = prepareCanvas(canvas);
  g.clearRect(0, 0, width, height);
  const left = 70, right = 10, top = 10, bottom = 28;
  g.strokeStyle = "#d6dbe1";
  g.strokeRect(left, top, width - left - right, height - top - bottom);
  const root = runsMu ? Math.sqrt(runsMu) : 1;
  const boundary = isBoundaryPoints();
  const pts = series.points
    .map((p) => boundary
      ? { m: p.y.mach, v: p.y.flutter_speed_index, growing: true }
      : { m: p.y.mach, v: p.y.u_star / root, growing: p.y.growth_rate > 0 })
    .filter((p) => Number.isFinite(p.m) && Number.isFinite(p.v))
    .sort((a, b) => (boundary ? a.m - b.m : 0));
  if (pts.length === 0) return;
  let m0 = Math.min(...pts.map((p) => p.m)), m1 = Math.max(...pts.map((p) => p.m));
  const v1 = Math.max(...pts.map((p) => p.v)) * 1.05;
  const pad = Math.max(0.01, 0.05 * (m1 - m0));
  m0 -= pad;
  m1 += pad;
  const sx = (m) => left + (m - m0) / (m1 - m0) * (width - left - right);
  const sy = (v) => top + (1 - v / v1) * (height - top - bottom);
  g.fillStyle = "#6b7480";
  g.font = "11px system-ui, sans-serif";
  g.fillText(niceNumber(v1), 4, top + 10);
  g.fillText("0", 4, height - bottom);
  g.fillText(`M ${niceNumber(m0)}`, left, height - 10);
  const label = `M ${niceNumber(m1)}`;
  g.fillText(label, width - right - g.measureText(label).width, height - 10);
  if (boundary) {
    g.strokeStyle = "#d62728";
    g.beginPath();
    pts.forEach((p, i) => (i === 0 ? g.moveTo(sx(p.m), sy(p.v)) : g.lineTo(sx(p.m), sy(p.v))));
    g.stroke();
  }
  for (const p of pts) {
    g.beginPath();
    g.arc(sx(p.m), sy(p.v), 3, 0, 2 * Math.PI);
    if (p.growing) {
      g.fillStyle = "#d62728";
      g.fill();
    } else {
      g.strokeStyle = "#1f6feb";
      g.stroke();
    }
  }
}

// Residuals span orders of magnitude: they are drawn as log10.
const logColumns = new Set(["residual"]);

function setupPlots(columns) {
  const { x, ys } = chooseColumns(columns);
  series = { x, ys, points: [] };
  const plots = $("plots");
  plots.replaceChildren();
  for (const y of ys) {
    const figure = document.createElement("figure");
    const canvas = document.createElement("canvas");
    canvas.dataset.column = y;
    const caption = document.createElement("figcaption");
    caption.textContent = y === runsMap && columns.includes("flutter_speed_index")
      ? "flutter boundary: V_f = U*/sqrt(mu) of the lowest flutter crossing against M, a point per finished Mach number"
      : y === runsMap
      ? "runs: V_f = U*/sqrt(mu) against M; red growing (sigma > 0), blue decaying"
      : `${logColumns.has(y) ? "log10 " : ""}${y} against ${x}`;
    figure.append(canvas, caption);
    plots.appendChild(figure);
  }
}

function niceNumber(v) {
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e4 || a < 1e-3 ? v.toExponential(2) : String(Number(v.toPrecision(4)));
}

// A 2-D context scaled to the device's pixels, and the canvas's size in CSS pixels.
function prepareCanvas(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth || 420, height = canvas.clientHeight || 240;
  canvas.width = width * ratio;
  canvas.height = height * ratio;
  const g = canvas.getContext("2d");
  g.scale(ratio, ratio);
  return { g, width, height };
}

function drawPlot(canvas, column) {
  if (column === runsMap) return drawRunsMap(canvas);
  const { g, width, height } = prepareCanvas(canvas);
  g.clearRect(0, 0, width, height);
  const value = logColumns.has(column) ? (p) => Math.log10(p.y[column]) : (p) => p.y[column];
  const pts = series.points.filter((p) => Number.isFinite(value(p)));
  const left = 70, right = 10, top = 10, bottom = 28;
  g.strokeStyle = "#d6dbe1";
  g.strokeRect(left, top, width - left - right, height - top - bottom);
  if (pts.length === 0) return;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const p of pts) {
    x0 = Math.min(x0, p.x); x1 = Math.max(x1, p.x);
    y0 = Math.min(y0, value(p)); y1 = Math.max(y1, value(p));
  }
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) { const pad = Math.abs(y0) * 1e-6 || 1e-12; y0 -= pad; y1 += pad; }
  const sx = (v) => left + (v - x0) / (x1 - x0) * (width - left - right);
  const sy = (v) => top + (1 - (v - y0) / (y1 - y0)) * (height - top - bottom);
  g.fillStyle = "#6b7480";
  g.font = "11px system-ui, sans-serif";
  g.fillText(niceNumber(y1), 4, top + 10);
  g.fillText(niceNumber(y0), 4, height - bottom);
  g.fillText(niceNumber(x0), left, height - 10);
  const label = niceNumber(x1);
  g.fillText(label, width - right - g.measureText(label).width, height - 10);
  g.strokeStyle = "#1f6feb";
  g.lineWidth = 1.5;
  if (series.x === "u_star") {
    // The runs of a search or boundary come in the order they were made, not along U*: dots.
    for (const p of pts) {
      g.beginPath();
      g.arc(sx(p.x), sy(value(p)), 2.5, 0, 2 * Math.PI);
      g.stroke();
    }
    return;
  }
  g.beginPath();
  pts.forEach((p, i) => (i === 0 ? g.moveTo(sx(p.x), sy(value(p))) : g.lineTo(sx(p.x), sy(value(p)))));
  g.stroke();
}

function drawAll() {
  if (redraw && series) {
    for (const canvas of $("plots").querySelectorAll("canvas[data-column]")) drawPlot(canvas, canvas.dataset.column);
    $("plots").dataset.points = String(series.points.length);
    redraw = false;
  }
  requestAnimationFrame(drawAll);
}

function showLinks(c) {
  const links = $("watch-links");
  links.replaceChildren();
  const add = (href, text) => {
    const a = document.createElement("a");
    a.href = href;
    a.textContent = text;
    a.target = "_blank";
    links.append(a, " · ");
  };
  add(c.links.self, "case");
  add(c.links.results, "results");
  add(`${c.links.series}?format=csv`, "series.csv");
  add(c.links.files, "files");
  add(`${c.links.files}/case.json`, "case.json");
  if (c.error) {
    const e = document.createElement("div");
    e.className = "error";
    e.textContent = c.error;
    links.appendChild(e);
  }
}

// A finished case's output files, each a link; for a flexible run, its skin at the end.
async function showFiles(id) {
  const r = await api(`/v1/cases/${id}/files`);
  if (r.status !== 200 || selected !== id || !r.body || !Array.isArray(r.body.files)) return;
  const links = $("watch-links");
  for (const f of r.body.files) {
    if (f.name === "case.json" || f.name === "series.csv") continue;  // linked already
    const a = document.createElement("a");
    a.href = f.href;
    a.textContent = f.name;
    a.target = "_blank";
    links.append(a, " · ");
  }
  if (r.body.files.some((f) => f.name === "skin.csv")) {
    const csv = await (await fetch(`/v1/cases/${id}/files/skin.csv`)).text();
    if (selected === id) drawSkin(csv);
  }
}

// skin.csv's last instant: the skin where the panel's rigid-body motion alone would carry it
// (grey) and with its elastic displacement ten times enlarged (blue), as the paper draws
// Fig. 19-21; equal scales in x and y, in chords.
const skinAmplification = 10;
function drawSkin(csv) {
  const lines = csv.trim().split("\n");
  const head = lines[0].split(",");
  const col = (name) => head.indexOf(name);
  const [ct, cx, cy, crx, cry] = ["t", "x", "y", "x_rigid", "y_rigid"].map(col);
  if ([ct, cx, cy, crx, cry].some((c) => c < 0) || lines.length < 3) return;
  const rows = lines.slice(1).map((l) => l.split(",").map(Number));
  const tEnd = Math.max(...rows.map((r) => r[ct]));
  const last = rows.filter((r) => r[ct] === tEnd);
  const rigid = last.map((r) => [r[crx], r[cry]]);
  const shown = last.map((r) => [r[crx] + skinAmplification * (r[cx] - r[crx]),
                                 r[cry] + skinAmplification * (r[cy] - r[cry])]);
  const figure = document.createElement("figure");
  const canvas = document.createElement("canvas");
  canvas.id = "skin-plot";
  const caption = document.createElement("figcaption");
  caption.textContent = `skin at t = ${niceNumber(tEnd)} c/a_inf, elastic displacement x${skinAmplification} ` +
    "(grey: rigid-body position), chords";
  figure.append(canvas, caption);
  $("plots").appendChild(figure);
  const { g, width, height } = prepareCanvas(canvas);
  const all = rigid.concat(shown);
  const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]);
  const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  const pad = 12, scale = Math.min((width - 2 * pad) / (x1 - x0 || 1), (height - 2 * pad) / (y1 - y0 || 1));
  const sx = (v) => pad + (v - x0) * scale + ((width - 2 * pad) - (x1 - x0) * scale) / 2;
  const sy = (v) => height / 2 - (v - (y0 + y1) / 2) * scale;
  const outline = (pts, style, dash) => {
    g.strokeStyle = style;
    g.setLineDash(dash);
    g.lineWidth = 1.5;
    g.beginPath();
    pts.forEach((p, i) => (i === 0 ? g.moveTo(sx(p[0]), sy(p[1])) : g.lineTo(sx(p[0]), sy(p[1]))));
    g.closePath();
    g.stroke();
  };
  outline(rigid, "#9aa3ad", [5, 3]);
  outline(shown, "#1f6feb", []);
  $("plots").dataset.skin = String(last.length);
}

function watch(id) {
  if (source) source.close();
  selected = id;
  series = null;
  runsMu = null;
  $("plots").replaceChildren();
  $("plots").dataset.points = "0";
  $("watch-id").textContent = String(id);
  $("watch-note").textContent = "waiting for samples…";
  for (const tr of $("case-rows").children) tr.className = Number(tr.dataset.id) === id ? "selected" : "";
  // EventSource reconnects by itself and sends Last-Event-ID, so no sample is lost.
  source = new EventSource(`/v1/cases/${id}/events`);
  source.addEventListener("status", (event) => {
    const c = JSON.parse(event.data);
    $("watch-status").textContent = c.status;
    $("watch-status").className = `status ${c.status}`;
    showLinks(c);
  });
  source.addEventListener("sample", (event) => {
    const row = JSON.parse(event.data);
    if (!series) {
      setupPlots(Object.keys(row));
      if (series.ys.includes(runsMap)) {
        // mu, for V_f, from the filled case.
        fetch(`/v1/cases/${id}/files/case.json`).then((r) => (r.ok ? r.json() : null)).then((c) => {
          if (c && c.structure && c.structure.mu > 0 && selected === id) {
            runsMu = c.structure.mu;
            redraw = true;
          }
        }).catch(() => {});
      }
    }
    series.points.push({ x: row[series.x], y: row });
    $("watch-note").textContent = `${series.points.length} samples`;
    redraw = true;
  });
  source.addEventListener("done", (event) => {
    const d = JSON.parse(event.data);
    $("watch-status").textContent = d.status;
    $("watch-status").className = `status ${d.status}`;
    $("watch-note").textContent = `${series ? series.points.length : 0} samples; ${d.status}`;
    source.close();
    refreshCases();
    api(`/v1/cases/${id}`).then((r) => {
      if (r.status !== 200) return;
      showLinks(r.body);
      showFiles(id);
    });
  });
}

loadPresets();
refreshCases();
refreshHealth();
setInterval(refreshCases, 1000);
setInterval(refreshHealth, 5000);
requestAnimationFrame(drawAll);
