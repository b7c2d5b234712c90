// The drag benchmark's peer: JSXGraph doing the applet's stage job — six draggable points
// q0..q5, the quintic Hermite curve through them and the four vector arrows. The query string
// gives the renderer (svg, JSXGraph's default, or canvas) and our stage's place, size and view
// (left, top, w, h in CSS px; view = xmin,xmax,ymin,ymax), so both draw the same picture in the
// same spot; dragging q3 carries q4 and q5 along, as the applet's position handle does.
import JXG from "jsxgraph";
import "../../../node_modules/jsxgraph/distrib/jsxgraph.css"; // not in the package's exports
import { hermite } from "./hermite.js";

const q = new URLSearchParams(location.search);
const num = (name, fallback) => (q.has(name) ? Number(q.get(name)) : fallback);
const [xmin, xmax, ymin, ymax] = (q.get("view") ?? "-4.93,9.93,-3.64,5.64").split(",").map(Number);
const box = document.getElementById("board");
Object.assign(box.style, { left: `${num("left", 17)}px`, top: `${num("top", 194)}px`, width: `${num("w", 906)}px`, height: `${num("h", 566)}px` });

const board = JXG.JSXGraph.initBoard("board", {
  renderer: q.get("renderer") ?? "svg",
  boundingbox: [xmin, ymax, xmax, ymin],
  keepAspectRatio: false,
  axis: true,
  grid: true,
  showCopyright: false,
  showNavigation: false,
  pan: { enabled: false },
  zoom: { enabled: false },
});

// The applet's default handles (src/model/defaults.ts), and its colours by kind.
const HANDLES = [[0, 0], [1, 5], [3, -3], [4, 0], [5, 5], [1, 3]];
const COLOURS = ["#1565c0", "#b34700", "#00796b"];
const pts = HANDLES.map(([x, y], i) => board.create("point", [x, y], { name: `q${i}`, size: 5, strokeColor: COLOURS[i % 3], fillColor: COLOURS[i % 3] }));
for (const [from, to] of [[0, 1], [0, 2], [3, 4], [3, 5]]) {
  board.create("arrow", [pts[from], pts[to]], { strokeColor: COLOURS[to % 3], strokeWidth: 2 });
}
const at = (t) => hermite(pts.map((p) => [p.X(), p.Y()]), t);
board.create("curve", [(t) => at(t)[0], (t) => at(t)[1], 0, 1], { strokeColor: "#222", strokeWidth: 2.5 });

// Moving q3 (p1) keeps v1 = q4 − q3 and a1 = q5 − q3: q4 and q5 travel with it. The bench reads
// how many drag events q3 saw and how far (screen px) it got from where it started.
const seen = { drags: 0, travel: 0 };
const home = pts[3].coords.scrCoords.slice(1);
let last = [pts[3].X(), pts[3].Y()];
pts[3].on("drag", () => {
  const dx = pts[3].X() - last[0], dy = pts[3].Y() - last[1];
  for (const p of [pts[4], pts[5]]) p.setPositionDirectly(JXG.COORDS_BY_USER, [p.X() + dx, p.Y() + dy]);
  last = [pts[3].X(), pts[3].Y()];
  const [sx, sy] = pts[3].coords.scrCoords.slice(1);
  seen.drags++;
  seen.travel = Math.max(seen.travel, Math.hypot(sx - home[0], sy - home[1]));
});
board.update();
window.__qhDrawn?.(); // the start-up bench's probe (paint-probe.mjs): the board has drawn

/** For the bench: the renderer in use, q3's drag record, point `i`'s page position (CSS px) and world coordinates. */
window.__jxg = {
  renderer: board.renderer.type,
  seen,
  point(i) {
    const r = box.getBoundingClientRect(), s = pts[i].coords.scrCoords;
    return { x: r.left + s[1], y: r.top + s[2], X: pts[i].X(), Y: pts[i].Y() };
  },
};
