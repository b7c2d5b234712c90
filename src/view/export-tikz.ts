import { CubicHermiteSpline, quinticToCubics, splitBezier, type QuinticSpline, type Vec2 } from "../core/index";
import { handleAnchor, handleIds, handlePosition, segmentHandleNumber } from "../model/handles";
import type { AppState, HandleId, ViewState } from "../model/state";
import { lightPalette, type Palette } from "./palette";

/** The figure's default width in cm (the view's width maps to it; x and y share one scale). */
export const TIKZ_WIDTH_CM = 12;

/**
 * How close the TikZ curve is to the quintic, as a fraction of the figure's width: every point of
 * the drawn cubic pieces is within this of the curve's point at the same parameter (0.012 mm at
 * 12 cm), by the convex-hull bound of quinticToCubics; printing the coordinates to 4 decimals of
 * a cm adds at most 0.0005 mm more.
 */
export const TIKZ_TOLERANCE = 1e-4;

/** Beyond this many knots only the knots' positions are drawn, as on the canvas (stage-model's DENSE_KNOTS). */
const DENSE_KNOTS = 50;
/** Up to this many handles every one is labelled, beyond it only the positions (stage-model's LABEL_ALL_MAX). */
const LABEL_ALL_MAX = 30;
/** Coordinates stay within this many cm of the figure (TeX's dimensions end near 575 cm); pieces beyond it are split, then left out: the clip hides them anyway. */
const REACH_CM = 100;

/** Options of exportTikz. */
export interface TikzOptions {
  /** The figure's width in cm (default TIKZ_WIDTH_CM). */
  widthCm?: number;
  /** Colours (default lightPalette: ink on paper). */
  palette?: Readonly<Palette>;
}

/** A number in cm for TikZ: 4 decimals, no exponent, no "-0". */
function cm(x: number): string {
  const s = x.toFixed(4).replace(/\.?0+$/, "");
  return s === "-0" ? "0" : s;
}

/** A world number for a comment: 6 significant digits. */
const g = (x: number): string => String(Number(x.toPrecision(6)));

const hex = (color: string): string => color.replace(/^#/, "").toUpperCase();

/**
 * The curve and its handles as a TikZ picture (`\begin{tikzpicture}` … `\end{tikzpicture}`,
 * for `\usepackage{tikz}`; no TikZ library needed) of the world rectangle `view` (the stage's
 * visible view), widthCm wide, y up, clipped to the view: the quintic as cubic Bézier pieces
 * (`.. controls ..`; a quintic is no TikZ primitive) within TIKZ_TOLERANCE of the figure's width,
 * the cubic comparison (exact: it is cubic) dashed when state.basis.cubic, then each velocity and
 * acceleration as an arrow from its knot with its marker (square, triangle), each position as a
 * dot, and the labels q0…q5 (a chain's p_k, v_k, a_k), in the palette's role colours (defined as
 * qhcurve, qhposition, … so a document can change them). Figure 7's side paths are not drawn.
 */
export function exportTikz(state: AppState, spline: QuinticSpline, view: ViewState, options: TikzOptions = {}): string {
  const palette = options.palette ?? lightPalette;
  const width = options.widthCm ?? TIKZ_WIDTH_CM;
  const s = width / (view.xmax - view.xmin);
  const W = width;
  const H = (view.ymax - view.ymin) * s;
  const at = (p: Vec2): Vec2 => [(p[0] - view.xmin) * s, (p[1] - view.ymin) * s];
  const pt = (p: Vec2): string => `(${cm(p[0])},${cm(p[1])})`;
  const tolerance = TIKZ_TOLERANCE * W;
  const colors: [string, string][] = [
    ["qhcurve", palette.curve],
    ["qhcubic", palette.cubic],
    ["qhposition", palette.position],
    ["qhvelocity", palette.velocity],
    ["qhacceleration", palette.acceleration],
    ["qhtext", palette.text],
  ];
  const out: string[] = [
    "% The quintic Hermite curve and its handles, from the Quintic Hermite applet.",
    `% Needs \\usepackage{tikz}. Coordinates in cm: the view x in [${g(view.xmin)}, ${g(view.xmax)}], y in [${g(view.ymin)}, ${g(view.ymax)}] is ${cm(W)} cm × ${cm(H)} cm.`,
    `% The curve: cubic Bézier pieces within ${TIKZ_TOLERANCE} of the figure's width (${cm(tolerance * 10)} mm) of the quintic.`,
    "\\begin{tikzpicture}",
    ...colors.map(([name, c]) => `\\definecolor{${name}}{HTML}{${hex(c)}}`),
    `\\clip (0,0) rectangle ${pt([W, H])};`,
  ];
  // A segment whose pieces would leave the double range in cm lies far beyond the figure: left out.
  const curve = spline.bezier().flatMap((q) => {
    try {
      return quinticToCubics(q.map(at), tolerance).pieces;
    } catch (e) {
      if (e instanceof RangeError) return [];
      throw e;
    }
  });
  const path = bezierPath(curve, W, H, pt);
  if (path) out.push(`\\draw[qhcurve, line width=1.2pt, line cap=round, line join=round] ${path};`);
  if (state.basis.cubic) {
    const cubic = bezierPath(new CubicHermiteSpline(state.knots).bezier().map((b) => b.map(at)), W, H, pt);
    if (cubic) out.push(`\\draw[qhcubic, line width=0.8pt, dash pattern=on 3.5pt off 2.5pt] ${cubic};`);
  }
  out.push(...handleCommands(state, at, W, H, pt));
  out.push("\\end{tikzpicture}", "");
  return out.join("\n");
}

/** Whether the points' bounding box meets the figure (with a margin of 1 cm). */
function meets(points: readonly Vec2[], W: number, H: number): boolean {
  const xs = points.map((p) => p[0]), ys = points.map((p) => p[1]);
  return Math.max(...xs) >= -1 && Math.min(...xs) <= W + 1 && Math.max(...ys) >= -1 && Math.min(...ys) <= H + 1;
}

const within = (points: readonly Vec2[], W: number, H: number): boolean => points.every((p) => p[0] > -REACH_CM && p[0] < W + REACH_CM && p[1] > -REACH_CM && p[1] < H + REACH_CM);

/**
 * One TikZ path through cubic pieces (in cm): pieces that miss the figure are left out (the path
 * moves on), those reaching too far are split (exactly: the same cubic) until they don't.
 */
function bezierPath(pieces: readonly Vec2[][], W: number, H: number, pt: (p: Vec2) => string): string {
  const kept: Vec2[][] = [];
  const keep = (b: readonly Vec2[], depth: number): void => {
    if (!meets(b, W, H) || !b.every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]))) return;
    if (within(b, W, H)) return void kept.push([...b]);
    if (depth >= 40) return;
    for (const half of splitBezier(b)) keep(half, depth + 1);
  };
  for (const b of pieces) keep(b, 0);
  let d = "";
  let end: Vec2 | null = null;
  for (const b of kept) {
    if (!end || end[0] !== b[0][0] || end[1] !== b[0][1]) d += `${d ? " " : ""}${pt(b[0])}`;
    d += ` .. controls ${pt(b[1])} and ${pt(b[2])} .. ${pt(b[3])}`;
    end = b[3];
  }
  return d;
}

/** The segment [a, b] clipped to the figure with a margin of 1 cm (Liang–Barsky), or null when it misses it. */
function clipSegment(a: Vec2, b: Vec2, W: number, H: number): [Vec2, Vec2] | null {
  let t0 = 0, t1 = 1;
  const d: Vec2 = [b[0] - a[0], b[1] - a[1]];
  const edges: [number, number][] = [[-d[0], a[0] + 1], [d[0], W + 1 - a[0]], [-d[1], a[1] + 1], [d[1], H + 1 - a[1]]];
  for (const [p, q] of edges) {
    if (p === 0) {
      if (q < 0) return null;
    } else if (p < 0) t0 = Math.max(t0, q / p);
    else t1 = Math.min(t1, q / p);
  }
  if (t0 > t1) return null;
  return [[a[0] + t0 * d[0], a[1] + t0 * d[1]], [a[0] + t1 * d[0], a[1] + t1 * d[1]]];
}

/** The handles: arrows (velocity, acceleration) with their markers, then the positions on top, then the labels. */
function handleCommands(state: AppState, at: (p: Vec2) => Vec2, W: number, H: number, pt: (p: Vec2) => string): string[] {
  const ids = handleIds(state).filter((id) => id.path === undefined && (id.kind === "p" || state.knots.length <= DENSE_KNOTS));
  const inside = (p: Vec2): boolean => p[0] >= -1 && p[0] <= W + 1 && p[1] >= -1 && p[1] <= H + 1;
  const arrows: string[] = [];
  const dots: string[] = [];
  const labels: string[] = [];
  const labelled = (id: HandleId): boolean => id.kind === "p" || ids.length <= LABEL_ALL_MAX;
  for (const id of ids) {
    const p = at(handlePosition(state, id));
    const color = id.kind === "p" ? "qhposition" : id.kind === "v" ? "qhvelocity" : "qhacceleration";
    if (id.kind !== "p") {
      const seg = clipSegment(at(handleAnchor(state, id)), p, W, H);
      const length = seg ? Math.hypot(seg[1][0] - seg[0][0], seg[1][1] - seg[0][1]) : 0;
      if (seg && length > 1e-3) arrows.push(`\\draw[${color}, line width=0.8pt${inside(p) ? ", -latex" : ""}] ${pt(seg[0])} -- ${pt(seg[1])};`);
    }
    if (!inside(p)) continue;
    if (id.kind === "p") dots.push(`\\fill[${color}] ${pt(p)} circle (2.4pt);`);
    else if (id.kind === "v") arrows.push(`\\fill[${color}] ${pt(p)} ++(-2.2pt,-2.2pt) rectangle ++(4.4pt,4.4pt);`);
    else arrows.push(`\\fill[${color}] ${pt(p)} ++(0pt,3pt) -- ++(-2.6pt,-4.5pt) -- ++(5.2pt,0pt) -- cycle;`);
    if (labelled(id)) labels.push(`\\node[above right, inner sep=2pt, font=\\footnotesize, text=qhtext] at ${pt(p)} {$${tikzLabel(state, id)}$};`);
  }
  return [...arrows, ...dots, ...labels];
}

/** A handle's label in TeX math: q_{0}…q_{5} in segment mode, p_{k}, v_{k}, a_{k} on a chain. */
function tikzLabel(state: AppState, id: HandleId): string {
  return state.mode === "segment" ? `q_{${segmentHandleNumber(id)}}` : `${id.kind}_{${id.knot}}`;
}
