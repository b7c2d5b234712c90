// The start-up baseline: a bare page that draws the applet's default picture on a canvas — grid,
// axes, the quintic Hermite curve (200 segments), the four vector arrows and the six handles —
// with no framework. The query string gives the stage's place, size and view as for the
// JSXGraph peer (left, top, w, h in CSS px; view = xmin,xmax,ymin,ymax).
import { hermite } from "../jsxgraph/hermite.js";

const q = new URLSearchParams(location.search);
const num = (name, fallback) => (q.has(name) ? Number(q.get(name)) : fallback);
const [xmin, xmax, ymin, ymax] = (q.get("view") ?? "-4.93,9.93,-3.64,5.64").split(",").map(Number);
const w = num("w", 906), h = num("h", 566), dpr = devicePixelRatio;
const canvas = document.getElementById("stage");
Object.assign(canvas.style, { left: `${num("left", 17)}px`, top: `${num("top", 194)}px`, width: `${w}px`, height: `${h}px` });
canvas.width = Math.round(w * dpr);
canvas.height = Math.round(h * dpr);
const ctx = canvas.getContext("2d");
ctx.scale(dpr, dpr);
const X = (x) => ((x - xmin) / (xmax - xmin)) * w;
const Y = (y) => ((ymax - y) / (ymax - ymin)) * h;
const line = (x0, y0, x1, y1) => { ctx.moveTo(X(x0), Y(y0)); ctx.lineTo(X(x1), Y(y1)); };

ctx.strokeStyle = "#e3e6ea";
ctx.beginPath();
for (let x = Math.ceil(xmin); x <= xmax; x++) line(x, ymin, x, ymax);
for (let y = Math.ceil(ymin); y <= ymax; y++) line(xmin, y, xmax, y);
ctx.stroke();
ctx.strokeStyle = "#666";
ctx.beginPath();
line(xmin, 0, xmax, 0);
line(0, ymin, 0, ymax);
ctx.stroke();

// The applet's default handles (src/model/defaults.ts) and its colours by kind.
const HANDLES = [[0, 0], [1, 5], [3, -3], [4, 0], [5, 5], [1, 3]];
const COLOURS = ["#1565c0", "#b34700", "#00796b"];
ctx.lineWidth = 2;
for (const [from, to] of [[0, 1], [0, 2], [3, 4], [3, 5]]) {
  ctx.strokeStyle = COLOURS[to % 3];
  ctx.beginPath();
  line(...HANDLES[from], ...HANDLES[to]);
  ctx.stroke();
}
ctx.strokeStyle = "#222";
ctx.lineWidth = 2.5;
ctx.beginPath();
for (let i = 0; i <= 200; i++) {
  const [x, y] = hermite(HANDLES, i / 200);
  ctx.lineTo(X(x), Y(y));
}
ctx.stroke();
HANDLES.forEach(([x, y], i) => {
  ctx.fillStyle = COLOURS[i % 3];
  ctx.beginPath();
  ctx.arc(X(x), Y(y), 6, 0, 2 * Math.PI);
  ctx.fill();
});
window.__qhDrawn?.(); // the start-up bench's probe (paint-probe.mjs): the first frame is drawn
