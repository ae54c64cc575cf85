// knotwork studio in a notebook: the anywidget front end of knotwork.studio.widget.
// The Python side computes everything (the studio's api.curve_view, i.e. knotwork):
// this draws the `view` it sends and writes the dragged control points back into
// `spec`; the kernel recomputes `view` and the widget's `.curve` follows the edit.
const SVGNS = "http://www.w3.org/2000/svg";
const W = 520, H = 340, M = 28;

function el(name, attrs, parent) {
  const node = document.createElementNS(SVGNS, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  parent.appendChild(node);
  return node;
}

function mapping(view) {
  const pts = view.control_points.concat(view.curve.points);
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of pts) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  const s = Math.min((W - 2 * M) / Math.max(x1 - x0, 1e-9), (H - 2 * M) / Math.max(y1 - y0, 1e-9));
  const ox = W / 2 - s * (x0 + x1) / 2, oy = H / 2 + s * (y0 + y1) / 2;
  return { s, ox, oy, to: ([x, y]) => [ox + s * x, oy - s * y], from: (sx, sy) => [(sx - ox) / s, (oy - sy) / s] };
}

function path(points, map) {
  return points.map((p, k) => { const [x, y] = map.to(p); return `${k ? "L" : "M"}${x.toFixed(2)},${y.toFixed(2)}`; }).join(" ");
}

function render({ model, el: host }) {
  const svg = document.createElementNS(SVGNS, "svg");
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  svg.setAttribute("width", W);
  svg.setAttribute("height", H);
  svg.setAttribute("class", "knotwork-widget");
  svg.style.border = "1px solid #d0d5dd";   // also where the notebook drops the CSS
  const error = document.createElement("div");
  error.className = "knotwork-widget-error";
  host.appendChild(svg);
  host.appendChild(error);
  let map = null, drag = null;

  function draw() {
    const view = model.get("view");
    error.textContent = model.get("error") || "";
    svg.textContent = "";
    if (!view || !view.curve) return;
    if (!drag) map = mapping(view);   // the mapping holds still while a point is dragged
    el("rect", { width: W, height: H, fill: "#fff" }, svg);
    el("path", { d: path(view.control_points, map), fill: "none", stroke: "#98a2b3", "stroke-dasharray": "5 4", class: "polygon" }, svg);
    // one subpath per continuous piece: the curve never joins across a jump
    const d = view.pieces.map((p) => path(view.curve.points.slice(p.range[0], p.range[1]), map)).join(" ");
    el("path", { d, fill: "none", stroke: "#1d2330", "stroke-width": 2.2, class: "curve" }, svg);
    view.control_points.forEach((p, i) => {
      const [x, y] = map.to(p);
      el("circle", { cx: x, cy: y, r: 6, fill: "#fff", stroke: "#1f5fbf", "stroke-width": 2, class: "cp", "data-index": i, style: "cursor: grab" }, svg);
    });
  }

  function pointer(evt) {
    const r = svg.getBoundingClientRect();
    return map.from((evt.clientX - r.left) * W / r.width, (evt.clientY - r.top) * H / r.height);
  }
  svg.addEventListener("pointerdown", (evt) => {
    const t = evt.target;
    if (!t.classList.contains("cp")) return;
    svg.setPointerCapture(evt.pointerId);
    drag = { index: Number(t.getAttribute("data-index")) };
  });
  svg.addEventListener("pointermove", (evt) => {
    if (!drag) return;
    const spec = JSON.parse(JSON.stringify(model.get("spec")));
    spec.control_points[drag.index] = pointer(evt).map((v) => Number(v.toPrecision(10)));
    model.set("spec", spec);
    model.save_changes();
  });
  const end = () => { if (drag) { drag = null; draw(); } };
  svg.addEventListener("pointerup", end);
  svg.addEventListener("pointercancel", end);
  model.on("change:view", draw);
  model.on("change:error", draw);
  draw();
}

export default { render };
