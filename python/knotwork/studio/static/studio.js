// knotwork studio: the page. It computes no curve itself: it sends the curve it edits
// to the JSON API and draws what comes back (polyline, knots, segments, construction,
// hull, influence, basis, polynomial). What it does do: map world <-> screen, keep the
// last valid curve, show the API's error next to the control that caused it.
"use strict";

(() => {
  const SVGNS = "http://www.w3.org/2000/svg";
  const PALETTE = ["#1f5fbf", "#d9480f", "#2b8a3e", "#9c36b5", "#c2255c", "#0b7285", "#e67700", "#5f3dc4"];
  const LEVEL_COLOURS = ["#868e96", "#e8590c", "#2f9e44", "#7048e8", "#d6336c", "#1098ad", "#f59f00", "#495057"];
  const LAYERS = ["curve", "segments", "polygon", "points", "knotpoints", "construction", "hull", "influence", "basis", "polynomial", "spanpolygons", "split", "frame", "continuity"];
  // off until asked for: the page opens as the notes' figures do
  const OFF_AT_START = ["spanpolygons", "split", "frame"];
  const $ = (id) => document.getElementById(id);

  const S = {
    model: null,       // the last valid spec (what the server accepted)
    resp: null,        // the last /api/curve response drawn
    draft: null,       // the spec being dragged (drawn points follow the pointer)
    inflight: false,
    queued: null,      // {spec, field} waiting for the in-flight request
    errors: {},        // field -> message shown
    layers: Object.fromEntries(LAYERS.map((k) => [k, !OFF_AT_START.includes(k)])),
    undo: [],          // specs before each accepted edit (Ctrl+Z), newest last
    redo: [],
    presets: null,     // /api/presets, once asked for
    changed: null,     // {before, indices}: the polygon before an edit, its new points
    view: null,        // {scale, ox, oy}
    drag: null,
    timings: [],       // per /api/curve call: {rtt, draw, server, bytes}
    symbolicKey: null,
    pending: {},       // fields whose typed value the curve does not have (its error shown)
    notation: "degree",
    boxes: {},         // svg id -> the boxes its labels and points take (placeLabel)
    source: null,
    version: 0,
  };

  // ---------------------------------------------------------------- helpers
  function el(name, attrs, parent) {
    const node = document.createElementNS(SVGNS, name);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (parent) parent.appendChild(node);
    return node;
  }
  const fmt = (x) => (Math.abs(x) < 1e-12 ? "0" : Number(x.toPrecision(6)).toString());
  const clone = (o) => JSON.parse(JSON.stringify(o));
  const sameJSON = (a, b) => JSON.stringify(a) === JSON.stringify(b);

  function numberOrRaw(text) {
    const t = text.trim();
    const x = Number(t);
    return t !== "" && Number.isFinite(x) ? x : t;   // the server rejects what is not a number
  }

  async function post(path, body) {
    const res = await fetch(path, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body),
    });
    const text = await res.text();
    let data;
    try { data = JSON.parse(text); } catch (e) { data = { error: text || res.statusText, type: "HTTP" }; }
    return { ok: res.ok, status: res.status, data, bytes: text.length };
  }

  // ---------------------------------------------------------------- errors
  function errorSlot(field) {
    return document.querySelector(`.error[data-for="${field}"]`) || $("general-error");
  }
  const CONTROL_OF = { degree: "degree", knots: "knots", t: "u", weights: "pw", knot_type: "knot-type", kind: "kind" };
  function showError(field, message) {
    const f = document.querySelector(`.error[data-for="${field}"]`) ? field : "general";
    S.errors[f] = message;
    errorSlot(f).textContent = message;
    const c = CONTROL_OF[f] && $(CONTROL_OF[f]);
    if (c) c.classList.add("invalid");
  }
  function clearError(field) {
    delete S.errors[field];
    const slot = document.querySelector(`.error[data-for="${field}"]`);
    if (slot) slot.textContent = "";
    const c = CONTROL_OF[field] && $(CONTROL_OF[field]);
    if (c) c.classList.remove("invalid");
  }
  function clearErrors(fields) { for (const f of fields) clearError(f); }

  // ---------------------------------------------------------------- requests
  function basisKey(spec) {
    return JSON.stringify([spec.kind, spec.knot_type, spec.degree, spec.knots, spec.periodic,
      spec.weights, spec.control_points.length]);
  }

  // Sends a candidate spec; on success it becomes the model and is drawn, on failure
  // the API's message is shown next to `field` (or the field the API names) and the
  // last valid curve stays. Drags coalesce: one request in flight, the newest waits.
  function propose(spec, field, opts) {
    opts = opts || {};
    if (S.inflight) { S.queued = { spec, field, opts }; return Promise.resolve(null); }
    return send(spec, field, opts);
  }

  // the spec without what is not an edit (the selection, the parameter's slider)
  const edited = (m) => m && JSON.stringify(Object.assign({}, m, { selected: null, t: null, basis: null }));
  async function send(spec, field, opts) {
    S.inflight = true;
    const previous = opts.before || S.model;
    const needBasis = !S.resp || !S.resp.basis || basisKey(spec) !== basisKey(S.model);
    const body = Object.assign({}, spec, { basis: needBasis });
    const t0 = performance.now();
    let result;
    try {
      result = await post("/api/curve", body);
    } catch (e) {
      result = { ok: false, data: { error: `the studio server does not answer (${e.message})`, type: "Network" } };
    }
    const t1 = performance.now();
    let accepted = false;
    if (result.ok) {
      const resp = result.data;
      if (!needBasis) resp.basis = S.resp.basis;
      if (!opts.transient && !opts.replay && previous && edited(previous) !== edited(spec)) {
        S.undo.push(clone(previous));
        if (S.undo.length > 200) S.undo.shift();
        S.redo = [];
      }
      if (!opts.transient && !opts.keepChanged) S.changed = null;
      S.model = Object.assign({}, spec, { degree: resp.degree });
      S.resp = resp;
      S.version += 1;
      // The curve drawn is valid: every error about the curve is gone, except what the
      // user typed and the curve does not have yet (tried again below, on the new curve).
      const typed = field === "degree" || field === "knots" ? {} : S.pending;
      if (field === "degree" || field === "knots") S.pending = {};
      clearErrors(Object.keys(S.errors).filter((f) => f !== "text" && !(f in typed)));
      for (const f of opts.clears || []) clearError(f);
      draw();
      accepted = true;
      S.timings.push({ rtt: t1 - t0, draw: performance.now() - t1, server: resp.server_ms, bytes: result.bytes, points: spec.control_points.length });
      if (S.timings.length > 2000) S.timings.shift();
      $("status").textContent = `${spec.control_points.length} points · ${(t1 - t0).toFixed(1)} ms round trip (server ${resp.server_ms.toFixed(1)} ms)`;
      updateSymbolic();
      if (opts.transient) scheduleHash(); else writeHash();
      if (!opts.transient && Object.keys(typed).length && !S.queued) retryTyped();
    } else {
      const d = result.data || {};
      const target = (field === "control_points" || field === "text" || field === "knotline") ? field : (d.field && document.querySelector(`.error[data-for="${d.field}"]`) ? d.field : field);
      showError(target || "general", d.error || `error ${result.status}`);
      if (field === "degree" || field === "knots") S.pending[field] = true;
      if (S.drag && S.drag.kind === "point") S.draft = null;
      drawPoints();
    }
    S.inflight = false;
    if (S.queued) {
      const q = S.queued;
      S.queued = null;
      await send(q.spec, q.field, q.opts);
    }
    return accepted;
  }

  function undo() {
    if (!S.undo.length || S.inflight) return;
    const back = S.undo.pop();
    S.redo.push(clone(S.model));
    propose(back, "general", { replay: true });
  }
  function redo() {
    if (!S.redo.length || S.inflight) return;
    const again = S.redo.pop();
    S.undo.push(clone(S.model));
    propose(again, "general", { replay: true });
  }

  // What the user typed into the degree or knot field and was refused, tried again on
  // the curve as it is now: a point added may be what the degree needed.
  function retryTyped() {
    const field = S.pending.degree ? "degree" : "knots";
    return propose(controlsCandidate(S.model, true), field, { clears: ["degree", "knots"] });
  }

  async function updateSymbolic(force) {
    if (!S.model || !S.resp) return;
    const r = S.resp;
    const key = JSON.stringify([r.kind, r.knot_type, r.degree, r.knots.values, r.construction.span, !!r.weights, S.notation]);
    if (!force && key === S.symbolicKey) return;
    S.symbolicKey = key;
    if (!S.layers.polynomial) return;
    const res = await post("/api/symbolic", Object.assign({}, S.model, { basis: false, notation: S.notation }));
    if (key !== S.symbolicKey) return;  // a newer one is on its way
    if (res.ok) {
      const d = res.data;
      $("poly").textContent = d.available ? d.text : "";
      // the server's MathML (numbers and fixed tags only), rendered by the browser
      for (const part of ["global", "local", "matrix"]) $(`poly-${part}`).innerHTML = d.mathml ? d.mathml[part] : "";
      $("poly-latex").textContent = d.latex;
      $("poly-note").textContent = d.note || (d.exact ? "exact (knotwork.symbolic)" : "");
    } else {
      $("poly").textContent = "";
      for (const part of ["global", "local", "matrix"]) $(`poly-${part}`).textContent = "";
      $("poly-note").textContent = res.data.error || "";
    }
  }

  // ---------------------------------------------------------------- the URL
  function hashState() {
    const m = S.model;
    const spec = { kind: m.kind, knot_type: m.knot_type, degree: m.degree, control_points: m.control_points, t: m.t };
    if (m.knot_type === "custom" && m.kind === "bspline") { spec.knots = m.knots; if (m.periodic) spec.periodic = true; }
    if (m.weights) spec.weights = m.weights;
    if (m.selected !== null && m.selected !== undefined) spec.selected = m.selected;
    if (m.name) spec.name = m.name;
    // the layers that differ from the page's defaults
    const off = LAYERS.filter((k) => !S.layers[k] && !OFF_AT_START.includes(k));
    const on = OFF_AT_START.filter((k) => S.layers[k]);
    return Object.assign({ curve: spec }, off.length ? { hidden: off } : {}, on.length ? { shown: on } : {});
  }
  let hashTimer = null;
  function scheduleHash() {
    clearTimeout(hashTimer);
    hashTimer = setTimeout(writeHash, 250);
  }
  function writeHash() {
    clearTimeout(hashTimer);
    const text = "#" + encodeURIComponent(JSON.stringify(hashState()));
    if (location.hash !== text) history.replaceState(null, "", text);
  }
  function readHash() {
    if (location.hash.length < 2) return null;
    const named = /^#preset=([A-Za-z0-9._-]+)$/.exec(location.hash);
    if (named) return { preset: named[1] };
    try {
      const data = JSON.parse(decodeURIComponent(location.hash.slice(1)));
      if (!data || typeof data !== "object" || !data.curve) throw new Error("no curve in it");
      return data;
    } catch (e) {
      showError("general", `the link's state is not readable (${e.message}); opening the default curve`);
      return null;
    }
  }

  // ---------------------------------------------------------------- view mapping
  function viewSize(svg) {
    const r = svg.getBoundingClientRect();
    return { w: Math.max(r.width, 10), h: Math.max(r.height, 10) };
  }
  function fit() {
    if (!S.resp) return;
    const pts = S.resp.control_points.concat(S.resp.curve.points);
    let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
    for (const [x, y] of pts) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    const { w, h } = viewSize($("view"));
    const m = 48;
    const sx = (w - 2 * m) / Math.max(x1 - x0, 1e-9), sy = (h - 2 * m) / Math.max(y1 - y0, 1e-9);
    let scale = Math.min(sx, sy);
    if (!Number.isFinite(scale) || scale <= 0) scale = 50;
    S.view = { scale, ox: w / 2 - scale * (x0 + x1) / 2, oy: h / 2 + scale * (y0 + y1) / 2, fitted: true };
  }
  const toScreen = ([x, y]) => [S.view.ox + S.view.scale * x, S.view.oy - S.view.scale * y];
  const toWorld = (sx, sy) => [(sx - S.view.ox) / S.view.scale, (S.view.oy - sy) / S.view.scale];
  function pathOf(points, closed) {
    let d = "";
    for (let k = 0; k < points.length; k++) {
      const [x, y] = toScreen(points[k]);
      d += (k ? " L" : "M") + x.toFixed(2) + "," + y.toFixed(2);
    }
    return closed && points.length > 2 ? d + " Z" : d;
  }
  // The polyline's [a, b) as one subpath per continuous piece it crosses (the curve
  // jumps between pieces: never join them). A piece that is one point is a dot
  // ("M x,y l0,0" drawn with round caps).
  function piecesPath(a, b) {
    const r = S.resp, pts = r.curve.points;
    let d = "";
    for (const piece of r.pieces) {
      const lo = Math.max(a, piece.range[0]), hi = Math.min(b, piece.range[1]);
      if (hi - lo < 1) continue;
      if (piece.isolated) {
        const [x, y] = toScreen(pts[lo]);
        d += `${d ? " " : ""}M${x.toFixed(2)},${y.toFixed(2)} l0,0`;
      } else if (hi - lo > 1) {
        d += (d ? " " : "") + pathOf(pts.slice(lo, hi));
      }
    }
    return d;
  }
  function pointerWorld(evt) {
    const r = $("view").getBoundingClientRect();
    return toWorld(evt.clientX - r.left, evt.clientY - r.top);
  }
  // Rounds a dragged coordinate to what the view can resolve (keeps files readable).
  function tidy(x) {
    const step = Math.pow(10, Math.floor(Math.log10(1 / S.view.scale)));
    return Math.round(x / step) * step;
  }
  const tidyPoint = ([x, y]) => [Number(tidy(x).toPrecision(12)), Number(tidy(y).toPrecision(12))];

  // ---------------------------------------------------------------- drawing: main view
  // the view's layers, bottom to top; only the control points take the pointer
  const VIEW_ORDER = ["influence", "hull", "ghost", "changed", "spanpolygons", "split", "curve", "segments", "polygon", "frame", "construction", "knotpoints", "points"];
  function layerGroup(svg, name) {
    let g = svg.querySelector(`g[data-layer="${name}"]`);
    if (!g && svg.id === "view") {
      for (const layer of VIEW_ORDER) {
        if (!svg.querySelector(`g[data-layer="${layer}"]`)) {
          el("g", { "data-layer": layer, id: `layer-${layer}`, "pointer-events": layer === "points" ? "auto" : "none" }, svg);
        }
      }
      g = svg.querySelector(`g[data-layer="${name}"]`);
    }
    if (!g) g = el("g", { "data-layer": name, id: `layer-${name}` }, svg);
    while (g.firstChild) g.removeChild(g.firstChild);
    g.setAttribute("display", S.layers[name] === false ? "none" : "inline");
    return g;
  }

  function draw() {
    if (!S.resp) return;
    if (!S.view) fit();
    const svg = $("view");
    const { w, h } = viewSize(svg);
    svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
    svg.setAttribute("width", w);
    svg.setAttribute("height", h);
    let bg = svg.querySelector("#view-bg");
    if (!bg) bg = el("rect", { id: "view-bg", fill: "#ffffff" }, svg);
    bg.setAttribute("width", w); bg.setAttribute("height", h);
    const r = S.resp;
    const c = r.construction;
    const pts = r.curve.points;
    S.boxes.view = [];
    drawPoints(true);   // first: the points' labels have the first choice of place

    // influence of the selected point: the part of the curve it moves
    const gi = layerGroup(svg, "influence");
    if (r.influence) {
      for (const [a, b] of r.influence.ranges) {
        el("path", { d: piecesPath(a, b), fill: "none", stroke: "#74c0fc", "stroke-width": 11, "stroke-opacity": 0.55, "stroke-linecap": "round", class: "influence" }, gi);
      }
    }
    // convex hull of the span's control points
    const gh = layerGroup(svg, "hull");
    if (c.hull.length) el("path", { d: pathOf(c.hull, true), fill: "#ffe066", "fill-opacity": 0.28, stroke: "#f08c00", "stroke-width": 1, "stroke-dasharray": "3 3", id: "hull-path" }, gh);
    // the curve
    const gc = layerGroup(svg, "curve");
    el("path", { d: piecesPath(0, pts.length), fill: "none", stroke: "#1d2330", "stroke-width": 2.2, "stroke-linejoin": "round", "stroke-linecap": "round", id: "curve-path" }, gc);
    drawJumps(gc);
    // Bezier segments, coloured
    const gs = layerGroup(svg, "segments");
    r.segments.forEach((s, k) => {
      el("path", { d: piecesPath(s.range[0], s.range[1]), fill: "none", stroke: PALETTE[k % PALETTE.length], "stroke-width": 2.6, "stroke-linejoin": "round", class: "segment", "data-interval": s.interval.join(",") }, gs);
    });
    // knot points P(u_i)
    const gk = layerGroup(svg, "knotpoints");
    r.knots.knot_points.forEach((p, k) => {
      const [x, y] = toScreen(p);
      el("rect", { x: x - 3.5, y: y - 3.5, width: 7, height: 7, fill: "#fff", stroke: "#1d2330", "stroke-width": 1.4, transform: `rotate(45 ${x} ${y})`, class: "knot-point" }, gk);
      if (r.knots.knot_points.length <= 24) {
        label(gk, x, y, `u=${fmt(r.knots.breakpoints[k])}`, "knot-label", "#667085");
      }
    });
    // the de Casteljau / de Boor construction at u, every level
    const gx = layerGroup(svg, "construction");
    c.levels.forEach((level, k) => {
      const colour = LEVEL_COLOURS[k % LEVEL_COLOURS.length];
      const lg = el("g", { class: "level", "data-level": k }, gx);
      if (level.length > 1) el("path", { d: pathOf(level), fill: "none", stroke: colour, "stroke-width": k === 0 ? 1.8 : 1.3 }, lg);
      for (const p of level) {
        const [x, y] = toScreen(p);
        el("circle", { cx: x, cy: y, r: k === c.levels.length - 1 ? 5.5 : 3.2, fill: k === c.levels.length - 1 ? "#e03131" : colour, stroke: "#fff", "stroke-width": 1 }, lg);
      }
    });
    const [px, py] = toScreen(c.point);
    label(gx, px, py, `P(${fmt(c.u)})`, "point-label", "#e03131", 12, 600);

    drawExtras(svg);
    drawBasis();
    syncControls();
  }

  // What a student of Pomax's Primer expects: the curve before a drag (ghost), the
  // polygon before an edit with the new points ringed, each span's Bezier polygon,
  // both halves of the split at u, the tangent and curvature at u. All knotwork's.
  function drawExtras(svg) {
    const r = S.resp;
    const gg = layerGroup(svg, "ghost");
    if (S.ghost && S.drag) el("path", { d: S.ghost, fill: "none", stroke: "#adb5bd", "stroke-width": 2, "stroke-dasharray": "6 4", id: "ghost-path" }, gg);
    const ge = layerGroup(svg, "changed");
    if (S.changed) {
      el("path", { d: pathOf(S.changed.before), fill: "none", stroke: "#adb5bd", "stroke-width": 1.2, "stroke-dasharray": "2 3", id: "before-polygon" }, ge);
      for (const k of S.changed.indices) {
        const [x, y] = toScreen(r.control_points[k]);
        el("circle", { cx: x, cy: y, r: 11, fill: "none", stroke: "#2b8a3e", "stroke-width": 2.2, class: "new-point", "data-index": k }, ge);
      }
    }
    const gs = layerGroup(svg, "spanpolygons");
    r.segments.forEach((seg, k) => {
      const colour = PALETTE[k % PALETTE.length];
      el("path", { d: pathOf(seg.control_points), fill: "none", stroke: colour, "stroke-width": 1.2, "stroke-dasharray": "4 3", class: "span-polygon", "data-span": k }, gs);
      for (const q of seg.control_points) {
        const [x, y] = toScreen(q);
        el("rect", { x: x - 3, y: y - 3, width: 6, height: 6, fill: colour, class: "span-cp", "data-span": k }, gs);
      }
    });
    const gx = layerGroup(svg, "split");
    (r.split || []).forEach((half, k) => {
      const colour = k ? "#0b7285" : "#c2255c";
      el("path", { d: pathOf(half), fill: "none", stroke: colour, "stroke-width": 1.6, class: "split-polygon", "data-half": k }, gx);
      for (const q of half) {
        const [x, y] = toScreen(q);
        el("circle", { cx: x, cy: y, r: 3.4, fill: colour, class: "split-cp", "data-half": k }, gx);
      }
    });
    const gf = layerGroup(svg, "frame");
    const f = r.frame;
    if (f) {
      const [px, py] = toScreen(r.construction.point);
      const arrow = (dir, len, colour, id) => {
        const x = px + len * dir[0], y = py - len * dir[1];
        el("line", { x1: px, y1: py, x2: x, y2: y, stroke: colour, "stroke-width": 2, id }, gf);
        const a = Math.atan2(y - py, x - px);
        const head = [[x, y], [x - 8 * Math.cos(a - 0.4), y - 8 * Math.sin(a - 0.4)], [x - 8 * Math.cos(a + 0.4), y - 8 * Math.sin(a + 0.4)]];
        el("path", { d: "M" + head.map((h) => h.map((v) => v.toFixed(2)).join(",")).join(" L") + " Z", fill: colour }, gf);
      };
      arrow(f.tangent, 70, "#1971c2", "tangent-arrow");
      // the curvature vector kappa N: towards the centre of the osculating circle
      const k = f.curvature, side = k >= 0 ? 1 : -1;
      arrow([side * f.normal[0], side * f.normal[1]], 45, "#e8590c", "normal-arrow");
      const radius = Math.abs(k) > 0 ? S.view.scale / Math.abs(k) : Infinity;
      if (radius < 20000) {
        const c = [r.construction.point[0] + f.normal[0] / k, r.construction.point[1] + f.normal[1] / k];
        const [cx, cy] = toScreen(c);
        el("circle", { cx, cy, r: radius, fill: "none", stroke: "#e8590c", "stroke-width": 1, "stroke-dasharray": "3 3", id: "osculating-circle" }, gf);
      }
    }
  }

  // Where the curve jumps: the value P(u) = P(u+) filled, the left limit P(u-) open
  // (the curve does not take it), each labelled; a piece that is one point, a disc.
  function drawJumps(g) {
    const r = S.resp;
    for (const piece of r.pieces) {
      if (!piece.isolated) continue;
      const [x, y] = toScreen(piece.start);
      // large enough to show around a control point drawn on top of it (degree 0)
      el("circle", { cx: x, cy: y, r: 9.5, fill: "#1d2330", "fill-opacity": 0.8, class: "isolated-point", "data-u": piece.interval.join(",") }, g);
    }
    const legend = r.jumps.length ? "the curve jumps: ● P(u) = P(u⁺), the value it takes · ○ P(u⁻), the limit from the left" : "";
    $("jump-legend").textContent = legend + (r.pieces.some((q) => q.isolated) ? " · a dark disc: a piece that is one point" : "");
    const few = r.jumps.length <= 12;
    for (const j of r.jumps) {
      const [lx, ly] = toScreen(j.left), [rx, ry] = toScreen(j.right);
      el("circle", { cx: lx, cy: ly, r: 4.5, fill: "#ffffff", stroke: "#1d2330", "stroke-width": 1.6, class: "jump-left", "data-u": j.u, "data-x": j.left[0], "data-y": j.left[1] }, g);
      el("circle", { cx: rx, cy: ry, r: 4.5, fill: "#1d2330", class: "jump-right", "data-u": j.u, "data-x": j.right[0], "data-y": j.right[1] }, g);
      if (few) {
        label(g, lx, ly, `P(${fmt(j.u)}⁻)`, "jump-label", "#475467");
        label(g, rx, ry, `P(${fmt(j.u)})`, "jump-label", "#475467");
      }
    }
  }
  // a label beside (x, y), kept clear of the labels placed before it in this drawing
  function label(g, x, y, text, cls, colour, size, weight) {
    const t = el("text", { "font-size": size || 10.5, fill: colour, "font-family": "sans-serif", class: `label ${cls}`, "pointer-events": "none" }, g);
    if (weight) t.setAttribute("font-weight", weight);
    t.textContent = text;
    placeLabel(t, x, y);
    return t;
  }
  // Labels take the first place around their point that no earlier label and no control
  // point covers (then the one covering least): S.boxes[svg id] holds what is taken.
  const overlap = (a, b) => Math.max(0, Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0)) * Math.max(0, Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0));
  function takenBoxes(svg) {
    const out = [];
    for (const t of svg.querySelectorAll("text.label")) {
      const b = t.getBBox();
      out.push({ x0: b.x, y0: b.y, x1: b.x + b.width, y1: b.y + b.height });
    }
    for (const c of svg.querySelectorAll("circle.cp")) {
      const x = Number(c.getAttribute("cx")), y = Number(c.getAttribute("cy")), rr = Number(c.getAttribute("r"));
      out.push({ x0: x - rr, y0: y - rr, x1: x + rr, y1: y + rr });
    }
    return out;
  }
  function startLabels(svg) { S.boxes[svg.id] = takenBoxes(svg); }
  function placeLabel(t, x, y) {
    const svg = t.ownerSVGElement;
    const boxes = S.boxes[svg.id] || (S.boxes[svg.id] = []);
    t.setAttribute("x", 0); t.setAttribute("y", 0);
    const b = t.getBBox();
    const w = b.width, h = b.height, base = -b.y;   // base: the baseline below the box's top
    const size = viewSize(svg);
    let best = null;
    for (const ring of [1, 1.9, 2.9, 4]) {
      const d = 8 * ring;
      const spots = [[d, -d], [d, d + h * 0.6], [-d - w, -d], [-d - w, d + h * 0.6], [d + 2, h / 3], [-d - 2 - w, h / 3], [-w / 2, -d - 2], [-w / 2, d + h]];
      for (const [dx, dy] of spots) {
        const box = { x0: x + dx, y0: y + dy - base, x1: x + dx + w, y1: y + dy - base + h };
        // outside the drawing: as bad as covering a label of its own size
        const inside = overlap(box, { x0: 0, y0: 0, x1: size.w, y1: size.h });
        let cost = w * h - inside;
        for (const o of boxes) cost += overlap(box, o);
        if (!best || cost < best.cost) best = { cost, box, dx, dy };
        if (cost === 0) break;
      }
      if (best.cost === 0) break;
    }
    t.setAttribute("x", (x + best.dx).toFixed(2));
    t.setAttribute("y", (y + best.dy).toFixed(2));
    boxes.push(best.box);
  }
  // fresh: called by draw(), which places every label anew; otherwise (a drag) the
  // points' labels make room among the labels already drawn
  function drawPoints(fresh) {
    if (!S.resp) return;
    const svg = $("view");
    const r = S.resp;
    const spec = S.draft || S.model;
    const cps = spec.control_points;
    const closed = r.knot_type === "closed" && r.kind === "bspline";
    const gp = layerGroup(svg, "polygon");
    el("path", { d: pathOf(cps, closed), fill: "none", stroke: "#98a2b3", "stroke-width": 1.2, "stroke-dasharray": "5 4", id: "polygon-path" }, gp);
    const g = layerGroup(svg, "points");
    if (!fresh) startLabels(svg);
    const pending = [];
    const active = new Set(r.construction.active);
    const labels = cps.length <= 30;
    cps.forEach((p, i) => {
      const [x, y] = toScreen(p);
      const sel = spec.selected === i;
      if (active.has(i) && S.layers.construction) el("circle", { cx: x, cy: y, r: 9, fill: "none", stroke: "#f08c00", "stroke-width": 1.5 }, g);
      el("circle", { cx: x, cy: y, r: sel ? 7.5 : 6, fill: sel ? "#1f5fbf" : "#ffffff", stroke: "#1f5fbf", "stroke-width": 2, class: "cp", "data-index": i, style: "cursor: grab" }, g);
      if (labels) {
        const w = r.weights && spec.weights ? spec.weights[i] : 1;
        pending.push([x, y, w !== 1 ? `p${i} (w=${fmt(w)})` : `p${i}`]);
      }
    });
    if (!fresh) startLabels(svg);   // now with the points themselves
    else for (const [x, y] of pending) S.boxes.view.push({ x0: x - 7, y0: y - 7, x1: x + 7, y1: y + 7 });
    for (const [x, y, text] of pending) label(g, x, y, text, "point-name", "#344054", 11);
  }

  // ---------------------------------------------------------------- drawing: basis panel
  function basisMap() {
    const svg = $("basis");
    const { w, h } = viewSize(svg);
    const r = S.resp;
    const [k0, k1] = r.basis ? r.basis.range : [r.knots.values[0], r.knots.values[r.knots.values.length - 1]];
    const left = 34, right = 16, top = 14, plotH = h - 86;
    const sx = (w - left - right) / Math.max(k1 - k0, 1e-12);
    return { w, h, k0, k1, left, right, top, plotH, lineY: h - 30,
      x: (u) => left + (u - k0) * sx, y: (v) => top + (1 - v) * plotH, u: (x) => k0 + (x - left) / sx };
  }

  let basisDrawn = null;
  function drawBasis() {
    const svg = $("basis");
    const r = S.resp;
    const m = basisMap();
    // during a drag of a point nothing here changes: keep what is drawn
    const key = [r.basis, r.construction.span, r.construction.u, JSON.stringify(r.influence && r.influence.intervals),
      S.model && S.model.selected, JSON.stringify(r.knots.values), JSON.stringify(S.layers), m.w, m.h].map(String).join("|");
    if (basisDrawn && basisDrawn.basis === r.basis && basisDrawn.key === key) return;
    basisDrawn = { basis: r.basis, key };
    svg.setAttribute("viewBox", `0 0 ${m.w} ${m.h}`);
    svg.setAttribute("width", m.w);
    svg.setAttribute("height", m.h);
    const g = layerGroup(svg, "basis");
    g.setAttribute("display", "inline");
    S.boxes.basis = [];
    const fixed = (t) => { t.classList.add("label"); const b = t.getBBox(); S.boxes.basis.push({ x0: b.x, y0: b.y, x1: b.x + b.width, y1: b.y + b.height }); };
    el("rect", { x: 0, y: 0, width: m.w, height: m.h, fill: "#ffffff" }, g);
    const [a, b] = r.knots.domain;
    // outside the domain: grey; the span of u: yellow; the influence: blue
    el("rect", { x: m.x(m.k0), y: m.top, width: Math.max(m.x(a) - m.x(m.k0), 0), height: m.plotH, fill: "#f1f3f5" }, g);
    el("rect", { x: m.x(b), y: m.top, width: Math.max(m.x(m.k1) - m.x(b), 0), height: m.plotH, fill: "#f1f3f5" }, g);
    const [s0, s1] = r.construction.interval;
    el("rect", { x: m.x(s0), y: m.top, width: Math.max(m.x(s1) - m.x(s0), 1), height: m.plotH, fill: "#fff3bf", id: "span-highlight" }, g);
    if (r.influence && S.layers.influence) {
      for (const [lo, hi] of r.influence.intervals) {
        el("rect", { x: m.x(lo), y: m.top, width: Math.max(m.x(hi) - m.x(lo), 1), height: m.plotH, fill: "#74c0fc", "fill-opacity": 0.3, class: "influence-band" }, g);
      }
    }
    // axes
    el("line", { x1: m.left, y1: m.y(0), x2: m.w - m.right, y2: m.y(0), stroke: "#98a2b3", "stroke-width": 1 }, g);
    el("line", { x1: m.left, y1: m.y(1), x2: m.w - m.right, y2: m.y(1), stroke: "#e4e7ec", "stroke-width": 1, "stroke-dasharray": "3 3" }, g);
    for (const v of [0, 1]) {
      const t = el("text", { x: m.left - 6, y: m.y(v) + 4, "font-size": 10, "text-anchor": "end", fill: "#667085", "font-family": "sans-serif" }, g);
      t.textContent = String(v);
      fixed(t);
    }
    // the basis functions
    const pendingNames = [];
    if (r.basis && S.layers.basis) {
      const active = new Set(r.construction.active_functions);
      const many = r.basis.functions.length > 16;
      for (const f of r.basis.functions) {
        let d = "";
        f.values.forEach((v, k) => {
          const u = r.basis.u[f.start + k];
          d += (k ? " L" : "M") + m.x(u).toFixed(2) + "," + m.y(v).toFixed(2);
        });
        const on = active.has(f.index);
        const sel = S.model && S.model.selected === f.point;
        const colour = PALETTE[f.index % PALETTE.length];
        el("path", { d, fill: "none", stroke: colour, "stroke-width": on || sel ? 2.4 : 1.1, "stroke-opacity": on || sel ? 1 : (many ? 0.35 : 0.55), class: on ? "basis-fn active" : "basis-fn", "data-index": f.index }, g);
        if (!many && f.values.length) {
          let k = 0;
          f.values.forEach((v, j) => { if (v > f.values[k]) k = j; });
          const lx = m.x(r.basis.u[f.start + k]);
          pendingNames.push([lx, m.y(f.values[k]), basisName(f.index, r.basis.rational), colour]);
        }
      }
    }
    // u
    const xu = m.x(r.construction.u);
    el("line", { x1: xu, y1: m.top, x2: xu, y2: m.lineY, stroke: "#e03131", "stroke-width": 1.3, id: "u-line" }, g);
    // the knot line: every knot, stacked by multiplicity, draggable
    const y = m.lineY;
    el("line", { x1: m.left, y1: y, x2: m.w - m.right, y2: y, stroke: "#475467", "stroke-width": 1.5 }, g);
    el("line", { x1: m.x(a), y1: y, x2: m.x(b), y2: y, stroke: "#1f5fbf", "stroke-width": 3.5 }, g);
    let first = 0, lastLabel = -Infinity, prevLabel = null;
    const pendingMult = [];
    r.knots.distinct.forEach((v, j) => {
      const mult = r.knots.multiplicities[j];
      const x = m.x(v);
      const gap = Math.min(8, 40 / mult);
      for (let s = 0; s < mult; s++) {
        const index = first + s;
        const inside = v >= a && v <= b;
        el("circle", { cx: x, cy: y - gap * s, r: 4.2, fill: inside ? "#1f5fbf" : "#98a2b3", stroke: "#fff", "stroke-width": 1, class: "knot", "data-index": index, style: r.knots.implied ? "" : "cursor: ew-resize" }, g);
      }
      const last = j === r.knots.distinct.length - 1;
      if (x - lastLabel >= 26 || last) {   // dense knots: label what fits, always the ends
        if (last && x - lastLabel < 26 && prevLabel) prevLabel.remove();
        const kl = el("text", { x, y: y + 15, "font-size": 10, "text-anchor": "middle", fill: "#475467", "font-family": "sans-serif", class: "knot-value" }, g);
        kl.textContent = fmt(v);
        lastLabel = x;
        prevLabel = kl;
      }
      if (mult > 1) pendingMult.push([x, y - gap * (mult - 1), mult]);
      first += mult;
    });
    const cap = el("text", { x: m.w - m.right, y: m.h - 2, "font-size": 10, "text-anchor": "end", fill: "#667085", "font-family": "sans-serif" }, g);
    cap.textContent = r.knots.implied ? "Bernstein basis: the Bezier curve's implied knots" : "drag a knot along the line; knots of equal value stack (multiplicity)";
    for (const kl of g.querySelectorAll("text.knot-value")) fixed(kl);
    fixed(cap);
    for (const [x, yy, mult] of pendingMult) label(g, x, yy, `×${mult}`, "multiplicity", "#1d2330", 10);
    // the continuity at each interior knot: C^(p - r) (C^-1: the curve may jump there)
    if (S.layers.continuity) {
      for (const c of r.continuity) {
        const top = y - Math.min(8, 40 / c.multiplicity) * (c.multiplicity - 1) - 6;
        const t = label(g, m.x(c.u), top, `C${superscript(c.order)}`, "continuity", c.order < 0 ? "#c92a2a" : "#2b8a3e", 10.5, 600);
        t.setAttribute("data-u", c.u);
        t.setAttribute("data-order", c.order);
      }
    }
    for (const [x, yy, text, colour] of pendingNames) label(g, x, yy, text, "basis-name", colour, 10);
  }

  const SUPERSCRIPT = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹" };
  const superscript = (n) => String(n).split("").map((ch) => SUPERSCRIPT[ch]).join("");

  // ---------------------------------------------------------------- numbers at u
  // the basis function's name in the chosen notation: N_{i,p} (degree) or N_{i,k} (order)
  function basisName(i, rational) {
    const second = S.notation === "order" ? S.resp.degree + 1 : S.resp.degree;
    return `${rational ? "R" : "N"}${i},${second}`;
  }
  function html(tag, attrs, text, parent) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    if (parent) parent.appendChild(node);
    return node;
  }
  const pair = (p) => `(${p.map(fmt).join(", ")})`;
  function indexed(parent, base, sub, sup) {
    parent.appendChild(document.createTextNode(base));
    html("sub", {}, String(sub), parent);
    if (sup !== undefined) html("sup", {}, String(sup), parent);
  }
  // Every level of the construction, the non-zero basis values and their sum, P(u),
  // P'(u) and the span: the server's numbers (knotwork's), as they are.
  function drawNumbers() {
    const r = S.resp, c = r.construction, p = r.degree;
    const bezier = c.algorithm === "de_casteljau";
    const k = S.notation === "order" ? `order k = ${p + 1}` : `degree p = ${p}`;
    $("num-span").textContent = bezier
      ? `de Casteljau, ${k}: u = ${fmt(c.u)} in [0, 1]`
      : `de Boor, ${k}: span j = ${c.span}, u = ${fmt(c.u)} in [u${c.span}, u${c.span + 1}) = [${fmt(c.interval[0])}, ${fmt(c.interval[1])}${c.interval[1] >= r.knots.domain[1] ? "]" : ")"}`;
    const levels = $("num-levels");
    levels.textContent = "";
    const head = html("tr", {}, undefined, levels);
    html("th", {}, "level r", head);
    html("th", {}, "points", head);
    c.levels.slice(0, 24).forEach((level, rr) => {
      level.forEach((pt, q) => {
        const tr = html("tr", { class: "level-row", "data-level": rr, "data-index": q }, undefined, levels);
        const th = html("th", {}, undefined, tr);
        indexed(th, "P", bezier ? q : c.span - p + rr + q, rr);   // de Casteljau: P_i^r, i = 0 .. n - r
        html("td", { class: "num-point", "data-x": pt[0], "data-y": pt[1] }, pair(pt), tr);
      });
    });
    const basis = $("num-basis");
    basis.textContent = "";
    const bh = html("tr", {}, undefined, basis);
    html("th", {}, "basis at u", bh);
    html("th", {}, "value", bh);
    html("th", {}, "× point", bh);
    const rational = !!r.weights;
    c.basis_values.forEach((v, q) => {
      const i = c.active_functions[q];
      const tr = html("tr", { class: "basis-row", "data-index": i }, undefined, basis);
      const name = basisName(i, rational).split(",");
      const th = html("th", {}, undefined, tr);
      indexed(th, name[0][0], `${name[0].slice(1)},${name[1]}`);
      html("td", { class: "num-basis", "data-value": v }, fmt(v), tr);
      html("td", {}, `p${c.function_points[q]}`, tr);
    });
    const sum = html("tr", { class: "sum" }, undefined, basis);
    html("td", {}, "sum", sum);
    html("td", { id: "num-sum", "data-value": c.basis_sum }, fmt(c.basis_sum), sum);
    html("td", {}, "", sum);
    $("num-point").textContent = `P(${fmt(c.u)}) = ${pair(c.point)}`;
    $("num-point").dataset.x = c.point[0]; $("num-point").dataset.y = c.point[1];
    $("num-derivative").textContent = `P'(${fmt(c.u)}) = ${pair(c.derivative)}`;
    $("num-derivative").dataset.x = c.derivative[0]; $("num-derivative").dataset.y = c.derivative[1];
    const f = r.frame;
    $("num-frame").textContent = f ? `T = ${pair(f.tangent)}, N = ${pair(f.normal)}, κ = ${fmt(f.curvature)}` : "P'(u) = 0: no tangent at this u";
    $("undo").disabled = !S.undo.length;
    $("redo").disabled = !S.redo.length;
  }

  // ---------------------------------------------------------------- the side panel
  function syncControls() {
    const r = S.resp, m = S.model;
    const keep = (f) => S.errors[f] !== undefined;
    $("kind").value = r.kind;
    $("knot-type").value = r.knot_type === "closed" && m.knots ? "closed-custom" : r.knot_type;
    $("knot-type").disabled = r.kind === "bezier";
    if (!keep("degree")) $("degree").value = r.degree;
    $("degree").disabled = r.kind === "bezier";
    $("degree").title = r.kind === "bezier" ? "a Bezier curve's degree is its number of points - 1: add or delete points, or elevate" : "";
    $("order").textContent = `order k = ${r.degree + 1}`;
    if (!keep("knots") && document.activeElement !== $("knots")) $("knots").value = r.knots.values.map(fmt).join(", ");
    $("knots").disabled = r.kind === "bezier";
    const n = r.control_points.length;
    const mults = r.knots.distinct.map((v, j) => (r.knots.multiplicities[j] > 1 ? `${fmt(v)}×${r.knots.multiplicities[j]}` : null)).filter(Boolean);
    $("knot-summary").textContent = r.knots.implied
      ? `Bezier: implied knots, degree n = ${r.degree}`
      : `${r.knots.values.length} knots = n_control + p + 1${r.knot_type === "closed" ? " + p (closed: wrapped)" : ""}; domain [${fmt(r.knots.domain[0])}, ${fmt(r.knots.domain[1])}]` + (mults.length ? `; multiple: ${mults.join(", ")}` : "");
    $("u").value = m.t;
    const c = r.construction;
    $("u-value").textContent = `u = ${fmt(c.u)}`;
    $("span-info").textContent = `${c.algorithm === "de_boor" ? "de Boor" : "de Casteljau"}, span ${c.span} [${fmt(c.interval[0])}, ${fmt(c.interval[1])}), ${c.levels.length} levels; points ${c.active.join(", ")}`;
    const i = m.selected;
    const has = i !== null && i !== undefined && i < n;
    $("point-fields").hidden = !has;
    $("point-none").hidden = has;
    if (has) {
      if (document.activeElement !== $("px")) $("px").value = fmt(m.control_points[i][0]);
      if (document.activeElement !== $("py")) $("py").value = fmt(m.control_points[i][1]);
      if (!keep("weights") && document.activeElement !== $("pw")) $("pw").value = m.weights ? fmt(m.weights[i]) : "1";
      $("weight-note").textContent = "weights make the curve a NURBS (knotwork.NURBS)";
      $("influence-info").textContent = r.influence ? `moving p${i} changes the curve on ${r.influence.intervals.map(([lo, hi]) => `[${fmt(lo)}, ${fmt(hi)})`).join(" ∪ ")}` : "";
      $("delete-point").disabled = n <= 1;
    }
    $("polynomial-panel").hidden = !S.layers.polynomial;
    $("closed-note").textContent = r.knots.closed_rule || "";
    $("erratum-note").textContent = r.knots.erratum || "";
    $("notation").value = S.notation;
    drawNumbers();
    $("source").textContent = S.source ? `— ${S.source}` : (m.name ? `— ${m.name}` : "");
  }

  // candidate from the curve controls: degree and knots together, so that a degree
  // change and the knots it needs can be typed one after the other
  function controlsCandidate(base, typedKnots) {
    const spec = clone(base);
    const dtext = $("degree").value.trim();
    const d = Number(dtext);
    spec.degree = dtext !== "" && Number.isInteger(d) ? d : dtext;
    // custom knots, or a closed curve's own knots (typed, or kept from before)
    const edited = typedKnots && (S.pending.knots || $("knots").value !== S.resp.knots.values.map(fmt).join(", "));
    if (spec.knot_type === "custom" || (spec.knot_type === "closed" && (spec.knots || edited))) {
      spec.knots = $("knots").value.split(/[\s,;]+/).filter((t) => t !== "").map(numberOrRaw);
    }
    return spec;
  }

  // ---------------------------------------------------------------- interactions
  function selectPoint(i) {
    const spec = clone(S.model);
    spec.selected = i;
    return propose(spec, "selected");
  }

  function onViewPointerDown(evt) {
    if (!S.resp || evt.button !== 0) return;
    const target = evt.target;
    const svg = $("view");
    svg.setPointerCapture(evt.pointerId);
    if (target.classList && target.classList.contains("cp")) {
      const i = Number(target.getAttribute("data-index"));
      const spec = clone(S.model);
      spec.selected = i;
      S.drag = { kind: "point", index: i, moved: false, start: [evt.clientX, evt.clientY], before: clone(S.model) };
      const path = document.getElementById("curve-path");
      S.ghost = path ? path.getAttribute("d") : null;   // the curve before the drag, drawn under it
      S.draft = spec;
      propose(spec, "control_points", { transient: true });
    } else {
      S.drag = { kind: "pan", start: [evt.clientX, evt.clientY], view: Object.assign({}, S.view), moved: false };
    }
  }

  function onViewPointerMove(evt) {
    const d = S.drag;
    if (!d) return;
    const dx = evt.clientX - d.start[0], dy = evt.clientY - d.start[1];
    if (Math.abs(dx) + Math.abs(dy) > 2) d.moved = true;
    if (d.kind === "point" && d.moved) {
      const spec = clone(S.draft || S.model);
      spec.selected = d.index;
      spec.control_points[d.index] = tidyPoint(pointerWorld(evt));
      S.draft = spec;
      drawPoints();
      propose(spec, "control_points", { transient: true });
    } else if (d.kind === "pan" && d.moved) {
      S.view = { scale: d.view.scale, ox: d.view.ox + dx, oy: d.view.oy + dy, fitted: false };
      draw();
    }
  }

  function onViewPointerUp(evt) {
    const d = S.drag;
    S.drag = null;
    if (!d) return;
    if (d.kind === "point") {
      const spec = S.draft;
      S.draft = null;
      S.ghost = null;
      if (spec) propose(spec, "control_points", { before: d.before });
      else draw();
    } else if (d.kind === "pan" && !d.moved && S.model.selected !== null && S.model.selected !== undefined) {
      const spec = clone(S.model);
      spec.selected = null;
      propose(spec, "selected");
    }
    void evt;
  }

  function onViewDoubleClick(evt) {
    if (!S.model || (evt.target.classList && evt.target.classList.contains("cp"))) return;
    const spec = clone(S.model);
    const p = tidyPoint(pointerWorld(evt));
    const i = nearestEdge(spec.control_points, p, S.resp.knot_type === "closed" && S.resp.kind === "bspline");
    spec.control_points.splice(i, 0, p);
    if (spec.weights) spec.weights.splice(i, 0, 1);
    spec.selected = i;
    propose(spec, "control_points");
  }

  // Where a point added at q goes: between the ends of the polygon's edge nearest to q
  // (a closed polygon's last edge too); past the end when that end is nearer than any edge.
  function nearestEdge(points, q, closed) {
    const n = points.length;
    if (n < 2) return n;
    const dist = (a, b) => {
      const [ax, ay] = toScreen(a), [bx, by] = toScreen(b), [qx, qy] = toScreen(q);
      const dx = bx - ax, dy = by - ay, len = dx * dx + dy * dy;
      const s = len > 0 ? Math.min(1, Math.max(0, ((qx - ax) * dx + (qy - ay) * dy) / len)) : 0;
      return { d: Math.hypot(qx - ax - s * dx, qy - ay - s * dy), s };
    };
    let best = { d: Infinity, at: n };
    const edges = closed ? n : n - 1;
    for (let k = 0; k < edges; k++) {
      const e = dist(points[k], points[(k + 1) % n]);
      // beyond an open polygon's end: the point extends it
      const at = !closed && k === 0 && e.s === 0 ? 0 : !closed && k === n - 2 && e.s === 1 ? n : k + 1;
      if (e.d < best.d) best = { d: e.d, at };
    }
    return best.at;
  }

  function deleteSelected() {
    const m = S.model;
    if (!m || m.selected === null || m.selected === undefined) return;
    const spec = clone(m);
    spec.control_points.splice(m.selected, 1);
    if (spec.weights) spec.weights.splice(m.selected, 1);
    spec.selected = spec.control_points.length ? Math.min(m.selected, spec.control_points.length - 1) : null;
    propose(spec, "control_points");
  }

  function onWheel(evt) {
    if (!S.view) return;
    evt.preventDefault();
    const r = $("view").getBoundingClientRect();
    const sx = evt.clientX - r.left, sy = evt.clientY - r.top;
    const [wx, wy] = toWorld(sx, sy);
    const f = Math.exp(-evt.deltaY * 0.0015);
    const scale = S.view.scale * f;
    S.view = { scale, ox: sx - scale * wx, oy: sy + scale * wy, fitted: false };
    draw();
  }

  // knots: drag on the knot line
  function onBasisPointerDown(evt) {
    if (!S.resp || evt.button !== 0) return;
    const t = evt.target;
    const svg = $("basis");
    const m = basisMap();
    if (t.classList && t.classList.contains("knot")) {
      if (S.resp.knots.implied) { showError("knotline", "a Bezier curve's knots are implied: switch to B-spline to edit knots"); return; }
      svg.setPointerCapture(evt.pointerId);
      S.drag = { kind: "knot", index: Number(t.getAttribute("data-index")), knots: S.resp.knots.values.slice(), before: clone(S.model) };
    } else if (evt.offsetY < m.lineY - 6) {
      svg.setPointerCapture(evt.pointerId);
      S.drag = { kind: "u" };
      setUFromX(evt);
    }
  }
  function setUFromX(evt) {
    const m = basisMap();
    const [a, b] = S.resp.knots.domain;
    const u = m.u(evt.offsetX);
    const spec = clone(S.model);
    spec.t = Math.min(1, Math.max(0, (u - a) / (b - a)));
    propose(spec, "t", { transient: true });
  }
  function onBasisPointerMove(evt) {
    const d = S.drag;
    if (!d) return;
    if (d.kind === "u") { setUFromX(evt); return; }
    if (d.kind !== "knot") return;
    const m = basisMap();
    const k = d.index, knots = d.knots.slice();
    let v = m.u(evt.offsetX);
    const lo = k > 0 ? knots[k - 1] : -Infinity, hi = k < knots.length - 1 ? knots[k + 1] : Infinity;
    const px = 5 / ((m.x(1) - m.x(0)) || 1);   // snap to a neighbour within 5 px: multiplicity
    if (Math.abs(v - lo) < px) v = lo; else if (Math.abs(v - hi) < px) v = hi;
    else {
      const range = Math.max(m.k1 - m.k0, 1e-9);
      const step = Math.pow(10, Math.floor(Math.log10(range)) - 2);
      v = Number((Math.round(v / step) * step).toPrecision(12));
    }
    v = Math.min(hi, Math.max(lo, v));
    const spec = clone(S.model);
    spec.kind = "bspline";
    if (S.resp.knot_type === "closed") {
      // a closed curve's knot spacing repeats every n knots: its copies move with it
      const n = S.resp.control_points.length, shift = v - d.knots[k];
      for (let j = k % n; j < knots.length; j += n) knots[j] = Number((d.knots[j] + shift).toPrecision(12));
      knots[k] = v;
    } else {
      knots[k] = v;
      spec.knot_type = "custom";
      spec.periodic = false;
    }
    spec.knots = knots;
    d.spec = spec;
    propose(spec, "knotline", { transient: true, clears: ["knotline", "knots"] });
  }
  function onBasisPointerUp() {
    const d = S.drag;
    S.drag = null;
    if (!d) return;
    if (d.kind === "knot" && d.spec) propose(d.spec, "knotline", { clears: ["knotline", "knots"], before: d.before });
    if (d.kind === "u") { writeHash(); updateSymbolic(); }
  }

  // ---------------------------------------------------------------- files, export, share
  function download(name, blob) {
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }

  async function save() {
    const res = await post("/api/save", Object.assign({}, S.model, { basis: false }));
    if (!res.ok) { showError("text", res.data.error); return; }
    clearError("text");
    download(res.data.filename, new Blob([res.data.text], { type: "application/json" }));
    $("status").textContent = `saved ${res.data.filename}`;
  }

  async function loadText(text, name) {
    const res = await post("/api/load", { text });
    if (!res.ok) { showError("text", `${name}: ${res.data.error}`); return false; }
    const spec = res.data;
    spec.selected = null;
    S.view = null;
    const ok = await propose(spec, "text", { clears: ["text", "degree", "knots", "weights"] });
    if (ok) { S.source = name; fit(); draw(); }
    return ok;
  }

  function exportSVGText() {
    const view = $("view"), basis = $("basis");
    const v = viewSize(view), b = viewSize(basis);
    const w = Math.round(Math.max(v.w, b.w)), h = Math.round(v.h + b.h + 8);
    const out = document.createElementNS(SVGNS, "svg");
    out.setAttribute("xmlns", SVGNS);
    out.setAttribute("width", w);
    out.setAttribute("height", h);
    out.setAttribute("viewBox", `0 0 ${w} ${h}`);
    el("rect", { width: w, height: h, fill: "#ffffff" }, out);
    const top = view.cloneNode(true);
    top.removeAttribute("id"); top.setAttribute("x", 0); top.setAttribute("y", 0);
    const bottom = basis.cloneNode(true);
    bottom.removeAttribute("id"); bottom.setAttribute("x", 0); bottom.setAttribute("y", v.h + 8);
    out.appendChild(top);
    out.appendChild(bottom);
    for (const node of out.querySelectorAll('[display="none"]')) node.remove();
    return new XMLSerializer().serializeToString(out);
  }

  function exportSVG() {
    download("knotwork-view.svg", new Blob([exportSVGText()], { type: "image/svg+xml" }));
  }

  function exportPNG() {
    const text = exportSVGText();
    const img = new Image();
    const url = URL.createObjectURL(new Blob([text], { type: "image/svg+xml" }));
    img.onload = () => {
      const scale = 2;
      const canvas = document.createElement("canvas");
      canvas.width = img.width * scale;
      canvas.height = img.height * scale;
      const ctx = canvas.getContext("2d");
      ctx.scale(scale, scale);
      ctx.drawImage(img, 0, 0);
      URL.revokeObjectURL(url);
      canvas.toBlob((blob) => download("knotwork-view.png", blob), "image/png");
    };
    img.onerror = () => showError("general", "the browser could not render the SVG to PNG");
    img.src = url;
  }

  async function share() {
    writeHash();
    try {
      await navigator.clipboard.writeText(location.href);
      $("status").textContent = "link copied: it carries the curve";
    } catch (e) {
      $("status").textContent = "copy the address bar: it carries the curve";
    }
  }

  // ---------------------------------------------------------------- wiring
  function wire() {
    const view = $("view");
    view.addEventListener("pointerdown", onViewPointerDown);
    view.addEventListener("pointermove", onViewPointerMove);
    view.addEventListener("pointerup", onViewPointerUp);
    view.addEventListener("pointercancel", onViewPointerUp);
    view.addEventListener("dblclick", onViewDoubleClick);
    view.addEventListener("wheel", onWheel, { passive: false });
    const basis = $("basis");
    basis.addEventListener("pointerdown", onBasisPointerDown);
    basis.addEventListener("pointermove", onBasisPointerMove);
    basis.addEventListener("pointerup", onBasisPointerUp);
    basis.addEventListener("pointercancel", onBasisPointerUp);

    $("kind").addEventListener("change", () => {
      const spec = clone(S.model);
      spec.kind = $("kind").value;
      if (spec.kind === "bspline" && spec.knot_type === "custom" && !spec.knots) spec.knot_type = "clamped";
      propose(spec, "kind", { clears: ["kind", "degree", "knots"] });
    });
    $("knot-type").addEventListener("change", async () => {
      const spec = clone(S.model);
      const choice = $("knot-type").value, wasClosed = S.resp.knot_type === "closed";
      spec.periodic = false;
      if (choice === "closed-custom" || (choice === "custom" && wasClosed)) {
        // custom knots on a closed curve keep it closed: its own knots, now editable
        spec.knot_type = "closed";
        spec.knots = wasClosed ? S.resp.knots.values.slice() : null;
      } else if (choice === "custom") {
        spec.knot_type = "custom";
        spec.knots = S.resp.knots.as_open.slice();
      } else {
        spec.knot_type = choice;
        spec.knots = null;
      }
      const ok = await propose(spec, "knot_type", { clears: ["knot_type", "knots", "degree"] });
      if (ok && spec.knot_type === "closed" && !spec.knots) {
        propose(Object.assign(clone(S.model), { knots: S.resp.knots.values.slice() }), "knot_type");
      }
    });
    $("degree").addEventListener("change", () => {
      propose(controlsCandidate(S.model, true), "degree", { clears: ["degree", "knots"] });
    });
    $("knots").addEventListener("keydown", (evt) => {
      if (evt.key === "Enter" && !evt.shiftKey) { evt.preventDefault(); applyKnots(); }
      if (evt.key === "Escape") { delete S.pending.knots; clearError("knots"); $("knots").blur(); syncControls(); }
    });
    $("knots").addEventListener("change", applyKnots);
    $("u").addEventListener("input", () => {
      const spec = clone(S.model);
      spec.t = Number($("u").value);
      propose(spec, "t", { transient: true });
    });
    $("u").addEventListener("change", () => { writeHash(); updateSymbolic(); });
    for (const [id, axis] of [["px", 0], ["py", 1]]) {
      $(id).addEventListener("change", () => {
        const spec = clone(S.model);
        spec.control_points[spec.selected][axis] = numberOrRaw($(id).value);
        propose(spec, "control_points");
      });
    }
    $("pw").addEventListener("change", () => {
      const spec = clone(S.model);
      const n = spec.control_points.length;
      spec.weights = spec.weights ? spec.weights.slice() : Array(n).fill(1);
      spec.weights[spec.selected] = numberOrRaw($("pw").value);
      propose(spec, "weights");
    });
    $("delete-point").addEventListener("click", deleteSelected);
    $("notation").addEventListener("change", () => {
      S.notation = $("notation").value;
      basisDrawn = null;
      draw();
      updateSymbolic(true);
    });
    document.addEventListener("keydown", (evt) => {
      const tag = (document.activeElement && document.activeElement.tagName) || "";
      if (["INPUT", "TEXTAREA", "SELECT"].includes(tag)) return;
      if (evt.key === "Delete" || evt.key === "Backspace") { evt.preventDefault(); deleteSelected(); }
    });
    for (const [id, op] of [["elevate", "elevate"], ["insert-knot", "insert_knot"]]) {
      $(id).addEventListener("click", async () => {
        const res = await post("/api/edit", { op, curve: Object.assign({}, S.model, { basis: false }) });
        if (!res.ok) { showError(res.data.field === "degree" ? "degree" : "kind", res.data.error); return; }
        const spec = res.data;
        spec.selected = S.model.selected !== null && S.model.selected < spec.control_points.length ? S.model.selected : null;
        const before = S.model.control_points;
        // the new form's points that the old polygon does not have (exactly)
        const indices = spec.control_points.map((q, k) => (before.some((b) => b[0] === q[0] && b[1] === q[1]) ? -1 : k)).filter((k) => k >= 0);
        const ok = await propose(spec, "kind", { clears: ["kind", "degree", "knots"], keepChanged: true });
        if (ok) { S.changed = { op, before: clone(before), indices }; draw(); }
      });
    }
    for (const box of document.querySelectorAll("#layers input[data-layer]")) {
      box.addEventListener("change", () => {
        S.layers[box.dataset.layer] = box.checked;
        draw();
        writeHash();
        if (box.dataset.layer === "polynomial" && box.checked) updateSymbolic(true);
      });
    }
    $("file").addEventListener("change", async () => {
      const f = $("file").files[0];
      if (f) await loadText(await f.text(), f.name);
      $("file").value = "";
    });
    document.addEventListener("dragover", (evt) => evt.preventDefault());
    document.addEventListener("drop", async (evt) => {
      evt.preventDefault();
      const f = evt.dataTransfer.files[0];
      if (f) await loadText(await f.text(), f.name);
    });
    $("save").addEventListener("click", save);
    $("export-svg").addEventListener("click", exportSVG);
    $("export-png").addEventListener("click", exportPNG);
    $("share").addEventListener("click", share);
    $("fit").addEventListener("click", () => { fit(); draw(); });
    // a new window size refits the curve, unless the user has panned or zoomed it
    window.addEventListener("resize", () => {
      if (!S.resp) return;
      if (!S.view || S.view.fitted) fit();
      basisDrawn = null;
      draw();
    });
    window.addEventListener("hashchange", async () => {
      const data = readHash();
      if (data && S.model && (data.preset || !sameJSON(data.curve, hashState().curve))) await openState(data);
    });
    $("preset").addEventListener("change", () => { if ($("preset").value) location.hash = `preset=${$("preset").value}`; });
    $("undo").addEventListener("click", undo);
    $("redo").addEventListener("click", redo);
    document.addEventListener("keydown", (evt) => {
      const tag = (document.activeElement && document.activeElement.tagName) || "";
      if (["INPUT", "TEXTAREA"].includes(tag) || !(evt.ctrlKey || evt.metaKey)) return;
      const key = evt.key.toLowerCase();
      if (key === "z" && !evt.shiftKey) { evt.preventDefault(); undo(); }
      else if (key === "y" || (key === "z" && evt.shiftKey)) { evt.preventDefault(); redo(); }
    });
  }

  function applyKnots() {
    if (!S.model || S.model.kind === "bezier") return;
    const base = clone(S.model);
    // typed knots on a closed curve keep it closed (n + 2p + 1 knots, periodic spacing)
    if (base.knot_type === "closed") base.knots = base.knots || [];
    else if (base.knot_type !== "custom") { base.knot_type = "custom"; base.periodic = false; }
    propose(controlsCandidate(base, true), "knots", { clears: ["knots", "degree"] });
  }

  async function loadPresets() {
    if (!S.presets) S.presets = (await fetch("/api/presets").then((r) => r.json())).presets;
    return S.presets;
  }
  async function openState(data) {
    if (data.preset) {
      const found = (await loadPresets()).find((p) => p.name === data.preset);
      if (!found) { showError("general", `no preset "${data.preset}" (the Presets menu lists them)`); return false; }
      $("preset").value = found.name;
      $("status").textContent = `${found.title} — the notes: ${found.notes}`;
      data = { curve: found.curve, hidden: [] };
    }
    const spec = Object.assign({ kind: "bspline", knot_type: "clamped", degree: 3, t: 0.5, selected: null }, data.curve);
    if (Array.isArray(data.hidden) || Array.isArray(data.shown)) {
      const hidden = data.hidden || [], shown = data.shown || [];
      for (const k of LAYERS) S.layers[k] = shown.includes(k) || (!hidden.includes(k) && !OFF_AT_START.includes(k));
      for (const box of document.querySelectorAll("#layers input[data-layer]")) box.checked = S.layers[box.dataset.layer];
    }
    S.view = null;
    return propose(spec, "general");
  }

  async function start() {
    wire();
    loadPresets().then((list) => {
      for (const p of list) { const o = html("option", { value: p.name }, p.title); $("preset").appendChild(o); }
      const named = readHash();
      if (named && named.preset) $("preset").value = named.preset;
    });
    const init = await fetch("/api/initial").then((r) => r.json());
    S.source = init.source;
    S.model = init.curve;
    const data = readHash();
    let ok = false;
    if (data) ok = await openState(data);
    if (!ok) ok = await propose(init.curve, "general");
    if (ok) { fit(); draw(); }
    document.body.dataset.ready = "1";
  }

  // for tests and the curious: the page's state and a few of its functions
  window.studio = { state: S, propose, fit, draw, exportSVGText, loadText };
  document.addEventListener("DOMContentLoaded", start);
})();
