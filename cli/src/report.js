// kingpin's study report: draws the embedded JSON (#data) as SVG, with no library and no request.
// Panels: the front (pairwise scatter, the baseline marked), the design variables against their
// bounds (parallel coordinates), convergence (normalised hypervolume against generations and FMU
// runs), optimisation against validation, the selected design and the baseline (values, nominal
// time histories and term values), sensitivity when present, and the run's own record.
"use strict";
const started = performance.now();
window.addEventListener("error", (e) => {
  document.getElementById("errors").textContent += `script error: ${e.message}\n`;
  document.body.dataset.status = "error";
});
const D = JSON.parse(document.getElementById("data").textContent);
const NS = "http://www.w3.org/2000/svg"; // the SVG namespace: a name, never fetched
const M = D.objectives;
let selected = 0;

function el(tag, attrs, parent, text) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}
function html(tag, attrs, parent, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}
function fmt(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return "–";
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(3);
  return Number(v.toPrecision(4)).toString();
}
function extent(values) {
  const f = values.filter((v) => Number.isFinite(v));
  if (!f.length) return [0, 1];
  let lo = Math.min(...f), hi = Math.max(...f);
  if (lo === hi) { lo -= Math.abs(lo) * 0.1 || 1; hi += Math.abs(hi) * 0.1 || 1; }
  const pad = 0.05 * (hi - lo);
  return [lo - pad, hi + pad];
}
function ticks(lo, hi, n) {
  const step = Math.pow(10, Math.floor(Math.log10((hi - lo) / n)));
  const k = [1, 2, 5, 10].find((m) => (hi - lo) / (m * step) <= n) * step;
  // Each tick a whole multiple of the step, rounded to the step's decimals: a tick at zero is 0,
  // not the residue of summing steps.
  const decimals = Math.max(0, -Math.floor(Math.log10(k)));
  const out = [];
  for (let i = Math.ceil(lo / k); i * k <= hi + 1e-12 * k; i++) out.push(Number((i * k).toFixed(decimals)) + 0);
  return out;
}
function shortLabel(label) {
  return label.replace(/^(min|max) /, "");
}
// A chart frame: axes with ticks and labels; returns the scales.
function frame(svg, box, xr, yr, xlabel, ylabel, title) {
  const [x0, y0, w, h] = box;
  const sx = (v) => x0 + ((v - xr[0]) / (xr[1] - xr[0])) * w;
  const sy = (v) => y0 + h - ((v - yr[0]) / (yr[1] - yr[0])) * h;
  for (const t of ticks(xr[0], xr[1], 5)) {
    el("line", { x1: sx(t), x2: sx(t), y1: y0, y2: y0 + h, class: "grid" }, svg);
    el("text", { x: sx(t), y: y0 + h + 14, "text-anchor": "middle" }, svg, fmt(t));
  }
  for (const t of ticks(yr[0], yr[1], 5)) {
    el("line", { x1: x0, x2: x0 + w, y1: sy(t), y2: sy(t), class: "grid" }, svg);
    el("text", { x: x0 - 5, y: sy(t) + 4, "text-anchor": "end" }, svg, fmt(t));
  }
  el("rect", { x: x0, y: y0, width: w, height: h, fill: "none", class: "axis" }, svg);
  // A label longer than its side is squeezed to fit (about 6 px a character at 11 px).
  const fit = (label, room) => (label.length * 6 > room ? { textLength: room, lengthAdjust: "spacingAndGlyphs" } : {});
  el("text", { x: x0 + w / 2, y: y0 + h + 32, "text-anchor": "middle", ...fit(xlabel, w) }, svg, xlabel);
  el("text", { x: 14, y: y0 + h / 2, "text-anchor": "middle", transform: `rotate(-90 14 ${y0 + h / 2})`, ...fit(ylabel, h) }, svg, ylabel);
  if (title) el("text", { x: x0, y: y0 - 8, class: "title", ...fit(title + "  ", w) }, svg, title);
  return [sx, sy];
}
function section(id, title, note) {
  const s = html("section", { id }, document.getElementById("report"));
  html("h2", {}, s, title);
  if (note) html("p", { class: "note" }, s, note);
  return s;
}
const tooltip = html("div", { id: "tooltip" }, document.body);
function tip(e, text) {
  tooltip.style.display = "block";
  tooltip.style.left = e.clientX + 12 + "px";
  tooltip.style.top = e.clientY + 12 + "px";
  tooltip.textContent = text;
}
function untip() { tooltip.style.display = "none"; }
const listeners = [];
function select(i) {
  selected = i;
  for (const f of listeners) f();
}

function header() {
  const root = document.getElementById("report");
  html("h1", {}, root, "kingpin study report");
  const s = D.summary || {};
  html("p", { class: "note" }, root,
    `${D.title} · seed ${D.seed} · ${D.front.length} designs on the front · ${D.evaluations} designs evaluated · ` +
    `click a point or a line to select a design; the black ring is the baseline (the FMU's own design values).`);
}

function frontPanels() {
  const s = section("front", "Pareto front",
    "Robust objective values as the optimisation estimated them, each pair of objectives in a panel. Hover for the values, click to select.");
  const panels = html("div", { class: "panels" }, s);
  for (let a = 0; a < M; a++) for (let b = a + 1; b < M; b++) {
    const svg = el("svg", { width: 400, height: 320, class: "pair" }, panels);
    const xs = D.front.map((f) => f.terms[a]).concat([D.baseline.terms[a]]);
    const ys = D.front.map((f) => f.terms[b]).concat([D.baseline.terms[b]]);
    const [sx, sy] = frame(svg, [64, 24, 320, 240], extent(xs), extent(ys),
      shortLabel(D.terms[a].label), shortLabel(D.terms[b].label));
    D.front.forEach((f, i) => {
      const c = el("circle", { cx: sx(f.terms[a]), cy: sy(f.terms[b]), r: 5, class: "member", "data-index": i }, svg);
      c.addEventListener("mouseenter", (e) => tip(e, describe(i)));
      c.addEventListener("mouseleave", untip);
      c.addEventListener("click", () => select(i));
      listeners.push(() => c.classList.toggle("selected", i === selected));
    });
    if (D.baseline.terms.every((v) => Number.isFinite(v))) {
      const c = el("circle", { cx: sx(D.baseline.terms[a]), cy: sy(D.baseline.terms[b]), r: 8, class: "baseline" }, svg);
      c.addEventListener("mouseenter", (e) => tip(e, "baseline: " + D.design.map((d, j) => `${d.name} ${fmt(D.baseline.x[j] / d.factor)} ${d.unit}`).join(", ")));
      c.addEventListener("mouseleave", untip);
    }
  }
}
function describe(i) {
  const f = D.front[i];
  const x = D.design.map((d, j) => `${d.name} = ${fmt(f.x[j] / d.factor)} ${d.unit}`).join("; ");
  const t = D.terms.map((t, k) => {
    const m = margin(t, f.terms[k]);
    return `${shortLabel(t.label)}: ${fmt(f.terms[k])} (mean ${fmt(f.mean[k])}, sd ${fmt(f.sd[k])}` +
      `${m === null ? "" : `, margin ${fmt(m)}`}; validation ${fmt(f.validation[k])})`;
  }).join("; ");
  return `design ${i}: ${x}. ${t}`;
}
// How far a constraint's value is inside its limits (negative: violated); null for an objective.
function margin(t, v) {
  if (t.objective) return null;
  return Math.min(t.max === null ? Infinity : t.max - v, t.min === null ? Infinity : v - t.min);
}

function parallel() {
  const s = section("parallel", "Design variables against their bounds",
    "Each line is a front design, each axis one design variable from its lower (bottom) to its upper bound (top); the dashed line is the baseline.");
  const n = D.design.length;
  const w = Math.max(560, 230 * n), h = 320;
  const svg = el("svg", { width: w, height: h }, s);
  const x = (j) => 130 + (j * (w - 260)) / Math.max(1, n - 1);
  const y = (j, v) => 30 + (1 - (v - D.design[j].min) / (D.design[j].max - D.design[j].min)) * (h - 80);
  D.design.forEach((d, j) => {
    el("line", { x1: x(j), x2: x(j), y1: 30, y2: h - 50, class: "axis" }, svg);
    // Names alternate between two rows so that neighbours do not overlap.
    el("text", { x: x(j), y: h - 34 + (j % 2) * 30, "text-anchor": "middle" }, svg, `${d.name} (${d.unit})`);
    el("text", { x: x(j), y: 22, "text-anchor": "middle" }, svg, fmt(d.max / d.factor));
    el("text", { x: x(j) + 4, y: h - 44, "text-anchor": "start" }, svg, fmt(d.min / d.factor));
  });
  const path = (xs) => xs.map((v, j) => `${j ? "L" : "M"}${x(j)},${y(j, v)}`).join(" ");
  D.front.forEach((f, i) => {
    const p = el("path", { d: path(f.x), class: "poly" }, svg);
    p.addEventListener("click", () => select(i));
    p.addEventListener("mouseenter", (e) => tip(e, describe(i)));
    p.addEventListener("mouseleave", untip);
    listeners.push(() => p.classList.toggle("selected", i === selected));
  });
  el("path", { d: path(D.baseline.x), class: "poly base" }, svg);
}

function convergence() {
  const c = D.convergence;
  const s = section("convergence", "Convergence",
    `Hypervolume of every feasible design evaluated up to each generation, with each objective scaled to [0, 1] between the final front's ideal and nadir values (ideal ${c.ideal.map(fmt).join(", ")}; nadir ${c.nadir.map(fmt).join(", ")}; maximised objectives negated) and the reference point at 1.1 in each: ${fmt(Math.pow(1.1, M))} would be a single point at the ideal.`);
  const svg = el("svg", { width: 640, height: 320 }, s);
  const g = c.hv.map((_, k) => k + 1);
  const [sx, sy] = frame(svg, [70, 40, 520, 220], extent(g), [0, Math.max(...c.hv, 1e-9) * 1.08],
    "generation", "normalised hypervolume");
  el("path", { d: c.hv.map((v, k) => `${k ? "L" : "M"}${sx(g[k])},${sy(v)}`).join(" "), class: "line", id: "hv-line" }, svg);
  // The second axis: FMU runs so far.
  const runs = c.runs;
  for (const t of ticks(1, g.length, 5)) {
    const k = Math.round(t) - 1;
    if (k < 0 || k >= runs.length) continue;
    el("text", { x: sx(t), y: 32, "text-anchor": "middle" }, svg, fmt(runs[k]));
  }
  el("text", { x: 330, y: 14, "text-anchor": "middle" }, svg, "FMU runs");
}

function validation() {
  const s = section("validation", "Optimisation against validation",
    "Each front design's robust objectives as the optimisation estimated them (its samples) and as the validation measured them (a fresh, larger sample); on the line they agree.");
  // How much to trust each axis: the median relative error and the rank correlation, and how sure
  // the validation itself is (its bootstrap standard error, and the disagreement in those errors).
  const table = html("table", { id: "agreement" }, s);
  const head = html("tr", {}, table);
  for (const h of ["robust term", "median |opt − val| / val", "Spearman rank correlation",
    "validation's standard error / val (median)", "median |opt − val| in validation standard errors"]) html("th", {}, head, h);
  const percent = (x) => x === null || x === undefined ? "–" : `${(100 * x).toFixed(2)} %`;
  D.terms.forEach((t, k) => {
    const a = D.agreement[k], tr = html("tr", {}, table);
    html("td", {}, tr, t.label);
    html("td", {}, tr, percent(a.median_relative_error));
    html("td", {}, tr, a.spearman === null ? "–" : a.spearman.toFixed(3));
    html("td", {}, tr, percent(a.median_relative_standard_error));
    html("td", {}, tr, a.median_error_in_standard_errors == null ? "–" : a.median_error_in_standard_errors.toFixed(2));
  });
  const panels = html("div", { class: "panels" }, s);
  for (let k = 0; k < D.terms.length; k++) {
    const svg = el("svg", { width: 400, height: 320, class: "identity" }, panels);
    const xs = D.front.map((f) => f.terms[k]), ys = D.front.map((f) => f.validation[k]);
    const r = extent(xs.concat(ys));
    const [sx, sy] = frame(svg, [64, 24, 320, 240], r, r, "optimisation", "validation", shortLabel(D.terms[k].label));
    el("line", { x1: sx(r[0]), y1: sy(r[0]), x2: sx(r[1]), y2: sy(r[1]), class: "axis", "stroke-dasharray": "4 3" }, svg);
    D.front.forEach((f, i) => {
      const c = el("circle", { cx: sx(xs[i]), cy: sy(ys[i]), r: 4, class: "member" }, svg);
      c.addEventListener("click", () => select(i));
      listeners.push(() => c.classList.toggle("selected", i === selected));
    });
  }
}

function details() {
  const s = section("selected", "Selected design and baseline",
    "Design values in the study's units; each robust term with its sample mean and sd, its constraint margin, and its validation figure; then each load case's key signals on the nominal car (no uncertainty), the selected design (red) against the baseline (dashed).");
  const table = html("table", {}, s);
  const draw = () => {
    table.textContent = "";
    const f = D.front[selected];
    const head = html("tr", {}, table);
    for (const h of ["", `design ${selected}`, "baseline"]) html("th", {}, head, h);
    D.design.forEach((d, j) => {
      const tr = html("tr", {}, table);
      html("td", {}, tr, `${d.name} (${d.unit})`);
      html("td", {}, tr, fmt(f.x[j] / d.factor));
      html("td", {}, tr, fmt(D.baseline.x[j] / d.factor));
    });
    const head2 = html("tr", {}, table);
    // With noise factors, the variance components: the product's sd and one noise draw's.
    const noise = f.product_sd !== null;
    const components = noise ? ["product sd", "noise sd"] : [];
    for (const h of ["robust term", "value", "sample mean", "sample sd", ...components, "margin", "validation", "baseline", "nominal run", "baseline nominal"]) html("th", {}, head2, h);
    D.terms.forEach((t, k) => {
      const tr = html("tr", {}, table);
      const m = margin(t, f.terms[k]);
      const split = noise ? [fmt(f.product_sd[k]), fmt(f.noise_sd[k])] : [];
      for (const v of [t.label, fmt(f.terms[k]), fmt(f.mean[k]), fmt(f.sd[k]), ...split, m === null ? "" : fmt(m),
        fmt(f.validation[k]), fmt(D.baseline.terms[k]), fmt(D.nominal[selected][k]), fmt(D.nominal[D.front.length][k])]) html("td", {}, tr, v);
    });
  };
  listeners.push(draw);
  // The test metrics of each load case's nominal run (ISO 7401, ISO 4138, returnability, …).
  const metrics = html("table", { id: "metrics" }, s);
  const drawMetrics = () => {
    metrics.textContent = "";
    const base = D.metrics[D.front.length] || [];
    D.cases.forEach((c, ci) => {
      const mine = (D.metrics[selected] || [])[ci] || [];
      if (!mine.length) return;
      const head = html("tr", {}, metrics);
      for (const h of [`${c.name}: test metrics (nominal run)`, "unit", `design ${selected}`, "baseline"]) html("th", {}, head, h);
      const theirs = Object.fromEntries((base[ci] || []).map(([key, value]) => [key, value]));
      for (const [key, value, unit] of mine) {
        const tr = html("tr", {}, metrics);
        for (const v of [key, unit, fmt(value), fmt(theirs[key])]) html("td", {}, tr, v);
      }
    });
  };
  listeners.push(drawMetrics);
  const panels = html("div", { class: "panels", id: "histories" }, s);
  D.cases.forEach((c, ci) => c.signals.forEach((sig, si) => {
    const svg = el("svg", { width: 400, height: 260, class: "history" }, panels);
    const series = (d) => (D.histories[d][ci] || [])[si] || [];
    const base = series(D.front.length);
    const all = D.histories.flatMap((_, d) => series(d));
    const [sx, sy] = frame(svg, [64, 24, 320, 180], extent(c.time), extent(all), "time (s)",
      `${sig.name} (${sig.unit})`, `${c.name}: ${sig.name}`);
    const path = (y) => y.map((v, k) => `${k ? "L" : "M"}${sx(c.time[k])},${sy(v)}`).join(" ");
    el("path", { d: path(base), class: "line base" }, svg);
    const line = el("path", { d: "", class: "line selected" }, svg);
    listeners.push(() => line.setAttribute("d", path(series(selected))));
  }));
  for (const f of D.nominal_failures) html("p", { class: "note" }, s, `no nominal run: ${f}`);
}

function kinematics() {
  const K = D.kinematics;
  if (!K) return;
  const s = section("kinematics", "Kinematics and compliance (front axle)",
    "The front axle on a suspension rig, body held (kingpin kinematics): parallel wheel travel, body roll and a steering sweep, from the design variables over the FMU's start values. The selected design (red: the first quantity solid, the second dotted) against the baseline (dashed), as each chart's legend says. Below, the design position's slopes and readings (kingpin kinematics' summary), then the compliance gradients under the static wheel loads, the travel and the steering wheel held.");
  const base = K.designs.length - 1;
  const pts = (d, ci, j) => (Array.isArray(K.designs[d]) ? K.designs[d][ci] : []).map((p) => [p[0], p[j]]);
  const panels = html("div", { class: "panels", id: "kinematics-panels" }, s);
  K.charts.forEach((c, ci) => {
    const svg = el("svg", { width: 400, height: 280, class: "history" }, panels);
    const ys = K.designs.flatMap((_, d) => [...pts(d, ci, 1), ...pts(d, ci, 2)].map((p) => p[1]))
      .filter((v) => Number.isFinite(v));
    const [sx, sy] = frame(svg, [64, 44, 320, 180], extent(pts(base, ci, 1).map((p) => p[0])), extent(ys),
      c.x, c.b ? `${c.a}, ${c.b}` : c.a, c.title);
    // The legend in the strip between the title and the data, never over a curve.
    const entries = c.b
      ? [[`selected ${c.legend[0]}`, "line selected"], [`selected ${c.legend[1]}`, "line selected second"], ["baseline", "line base"]]
      : [["selected", "line selected"], ["baseline", "line base"]];
    let lx = 64;
    for (const [label, cls] of entries) {
      const g = el("g", { class: "legend" }, svg);
      el("path", { d: `M${lx},30 h16`, class: cls }, g);
      el("text", { x: lx + 20, y: 34 }, g, label);
      lx += 20 + 6 * label.length + 14;
    }
    const path = (p) => p.filter((q) => Number.isFinite(q[1])).map((q, k) => `${k ? "L" : "M"}${sx(q[0])},${sy(q[1])}`).join(" ");
    el("path", { d: path(pts(base, ci, 1)), class: "line base" }, svg);
    el("path", { d: path(pts(base, ci, 2)), class: "line base" }, svg);
    const a = el("path", { d: "", class: "line selected" }, svg);
    const b = el("path", { d: "", class: "line selected second" }, svg);
    listeners.push(() => {
      a.setAttribute("d", path(pts(selected, ci, 1)));
      b.setAttribute("d", path(pts(selected, ci, 2)));
    });
  });
  K.designs.forEach((d, i) => {
    if (!Array.isArray(d)) html("p", { class: "note" }, s, `${i === base ? "baseline" : `design ${i}`}: ${d.error}`);
  });
  figures(s, K.summary, "kinematics-summary-table", "at the design position", base);
  figures(s, K.compliance, "compliance-table", "compliance gradient", base);
}

// A rig report's table of figures (T.rows, each design's [fl, fr] per row in T.designs): the
// selected design against the baseline, the last design.
function figures(s, T, id, heading, base) {
  if (!T || !T.rows.length) return;
  const table = html("table", { id }, s);
  const head = html("tr", {}, table);
  for (const h of [heading, "unit", "selected fl", "selected fr", "baseline fl", "baseline fr"]) html("th", {}, head, h);
  const cells = T.rows.map((r, k) => {
    const tr = html("tr", {}, table);
    html("td", {}, tr, r.gradient);
    html("td", {}, tr, r.unit);
    const mine = [html("td", {}, tr, ""), html("td", {}, tr, "")];
    const b = T.designs[base];
    for (const w of [0, 1]) html("td", {}, tr, Array.isArray(b) ? fmt(b[k][w]) : "–");
    return mine;
  });
  listeners.push(() => {
    const d = T.designs[selected];
    cells.forEach((mine, k) => mine.forEach((td, w) => { td.textContent = Array.isArray(d) ? fmt(d[k][w]) : "–"; }));
  });
  T.designs.forEach((d, i) => {
    if (!Array.isArray(d)) html("p", { class: "note" }, s, `${i === base ? "baseline" : `design ${i}`} ${heading}: ${d.error}`);
  });
}

function sensitivity() {
  if (!D.sensitivity) return;
  const s = section("sensitivity", "Sensitivity", "From kingpin sensitivity in this folder: regression and variance-based indices of each output.");
  const { header, rows } = D.sensitivity;
  const table = html("table", {}, s);
  const tr = html("tr", {}, table);
  for (const h of header) html("th", {}, tr, h);
  for (const r of rows) {
    const row = html("tr", {}, table);
    r.forEach((v, j) => html("td", {}, row, j < 2 ? v : fmt(Number(v))));
  }
  // Bars: the SRC of every input for each output.
  const src = rows.filter((r) => r[1] === "SRC");
  const inputs = header.slice(4);
  const svg = el("svg", { width: 760, height: 40 + 26 * src.length * inputs.length }, s);
  let y = 20;
  for (const r of src) {
    el("text", { x: 4, y: y, class: "title" }, svg, `SRC: ${r[0]}`);
    y += 6;
    inputs.forEach((name, j) => {
      const v = Number(r[4 + j]);
      const w = Math.min(1, Math.abs(v)) * 220;
      el("text", { x: 300, y: y + 14, "text-anchor": "end" }, svg, name);
      el("rect", { x: v < 0 ? 530 - w : 530, y: y + 4, width: w, height: 14, class: v < 0 ? "bar negative" : "bar" }, svg);
      el("text", { x: 760 - 4, y: y + 14, "text-anchor": "end" }, svg, fmt(v));
      y += 20;
    });
    y += 10;
  }
}

function footer() {
  const s = D.summary || {};
  const f = html("footer", { id: "footer" }, document.getElementById("report"));
  html("h2", {}, f, "The run");
  const secs = s.seconds || {};
  html("p", {}, f, `seed ${D.seed}; versions ${JSON.stringify(s.versions || {})}; threads ${s.threads}; ` +
    `optimisation ${fmt(secs.optimisation)} s, total ${fmt(secs.total)} s; ${D.evaluations} designs evaluated, ` +
    `about ${fmt(D.convergence.runs[D.convergence.runs.length - 1])} FMU runs in the optimisation; execution ${JSON.stringify(s.execution || {})}.`);
  html("pre", {}, f, D.study_text);
}

header();
frontPanels();
parallel();
convergence();
validation();
details();
kinematics();
sensitivity();
footer();
// A link may name the design to show: report.html#design=3.
const named = /design=(\d+)/.exec(location.hash);
select(named && Number(named[1]) < D.front.length ? Number(named[1]) : 0);
document.body.dataset.points = String(document.querySelectorAll("#front circle.member").length);
document.body.dataset.renderMs = String(Math.round(performance.now() - started));
// Everything the page fetched besides itself (nothing, if it is self-contained).
document.body.dataset.resources = String(performance.getEntriesByType("resource").length);
// From the start of navigation: reading the file, parsing the page and its data, drawing.
document.body.dataset.openMs = String(Math.round(performance.now()));
if (document.body.dataset.status !== "error") document.body.dataset.status = "ok";
