import { hornerDerivative, type Knot } from "../core/index";
import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import { formatTick, niceStep } from "./nice-step";
import type { Palette } from "./palette";
import { clearPanel, linearMap, type LinearMap, type PlotRect } from "./plot-frame";
import { strokePolyline } from "./polyline";
import { clampPx } from "./safe";

/** What the motion plot needs of a spline (QuinticSpline fits). */
export interface MotionCurve {
  readonly knots: readonly Knot[];
  readonly degree: number;
  readonly start: number;
  readonly end: number;
  coefficients(i: number): { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> };
  derivative(t: number, order: number): readonly [number, number];
}

/** Input of {@link drawMotionPlot}. Sizes in CSS px. */
export interface MotionPlotOptions {
  width: number;
  height: number;
  palette: Palette;
  spline: MotionCurve;
  /** Global t of the cursor; non-finite hides it. */
  t: number;
}

/** Samples of |c^(k)| on one segment's closed interval [t_i, t_{i+1}]. */
export interface MotionPiece {
  readonly t: Float64Array;
  readonly v: Float64Array;
}

/** Layout of the motion plot: three stacked panels (|c′|, |c″|, |c‴|) sharing one t axis. */
export interface MotionPlotLayout {
  readonly panels: readonly PlotRect[];
  readonly time: LinearMap;
  /** Pointer x (CSS px) → global t, clamped to [t0, t1]. */
  xToT(x: number): number;
  /** Global t → x (CSS px). */
  tToX(t: number): number;
}

/** Number of stacked panels: |c′|, |c″|, |c‴| and |κ|. */
export const MOTION_PANELS = 4;

/** The stacked panels for a width × height CSS px canvas showing t ∈ [t0, t1]. */
export function motionPlotLayout(width: number, height: number, t0: number, t1: number): MotionPlotLayout {
  const w = Math.max(1, width);
  const h = Math.max(1, height);
  const left = 44;
  const right = Math.max(left + 1, w - 10);
  const top = 6;
  const bottom = Math.max(top + 3, h - 20);
  const gap = 8;
  const ph = Math.max(1, (bottom - top - (MOTION_PANELS - 1) * gap) / MOTION_PANELS);
  const panels: PlotRect[] = Array.from({ length: MOTION_PANELS }, (_, k) => ({
    left,
    right,
    top: top + k * (ph + gap),
    bottom: top + k * (ph + gap) + ph,
  }));
  const time = linearMap(t0, t1, left, right);
  const lo = Math.min(t0, t1);
  const hi = Math.max(t0, t1);
  return {
    panels,
    time,
    xToT: (x) => Math.min(hi, Math.max(lo, time.fromPx(x))),
    tToX: (t) => time.toPx(t),
  };
}

/**
 * |d^k c/dt^k| sampled on each segment separately, `perSegment` + 1 uniform samples on its
 * closed interval, from that segment's own polynomial (so at an interior knot the left piece ends
 * with the left limit and the right piece starts with the right limit: c‴ jumps show as jumps).
 */
export function motionSeries(spline: MotionCurve, order: number, perSegment = 64): MotionPiece[] {
  const knots = spline.knots;
  const d = spline.degree;
  const n = Math.max(1, Math.floor(perSegment));
  const out: MotionPiece[] = [];
  for (let i = 0; i + 1 < knots.length; i++) {
    const t0 = knots[i].t;
    const h = knots[i + 1].t - t0;
    const c = spline.coefficients(i);
    const hit = cached(order, i, n, t0, h, c);
    if (hit) {
      out.push(hit);
      continue;
    }
    const s = Math.pow(h, order);
    const ts = new Float64Array(n + 1);
    const vs = new Float64Array(n + 1);
    for (let k = 0; k <= n; k++) {
      const tau = k / n;
      ts[k] = k === n ? knots[i + 1].t : t0 + tau * h;
      const x = hornerDerivative(c.x, 0, d, tau, order) / s;
      const y = hornerDerivative(c.y, 0, d, tau, order) / s;
      vs[k] = Math.hypot(x, y);
    }
    out.push(remember(order, i, n, t0, h, c, { t: ts, v: vs }));
  }
  return out;
}

/**
 * Samples computed in earlier frames, per series (orders 1–3, curvature as 4) and segment,
 * with the segment's data they came from: a drag changes two segments of a chain, so the other
 * pieces are reused — compared by value (t0, h, n and the coefficients), so never stale.
 */
const pieceCache = new Map<number, { sig: Float64Array; piece: MotionPiece }[]>();

function signature(n: number, t0: number, h: number, c: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> }): Float64Array {
  const m = c.x.length;
  const sig = new Float64Array(3 + 2 * m);
  sig[0] = n;
  sig[1] = t0;
  sig[2] = h;
  for (let k = 0; k < m; k++) {
    sig[3 + k] = c.x[k];
    sig[3 + m + k] = c.y[k];
  }
  return sig;
}

function cached(series: number, i: number, n: number, t0: number, h: number, c: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> }): MotionPiece | null {
  const e = pieceCache.get(series)?.[i];
  if (!e) return null;
  const sig = e.sig;
  const m = c.x.length;
  if (sig.length !== 3 + 2 * m || sig[0] !== n || sig[1] !== t0 || sig[2] !== h) return null;
  for (let k = 0; k < m; k++) if (sig[3 + k] !== c.x[k] || sig[3 + m + k] !== c.y[k]) return null;
  return e.piece;
}

function remember(series: number, i: number, n: number, t0: number, h: number, c: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> }, piece: MotionPiece): MotionPiece {
  let list = pieceCache.get(series);
  if (!list) pieceCache.set(series, (list = []));
  list[i] = { sig: signature(n, t0, h, c), piece };
  return piece;
}

/**
 * |κ(t)| = |x′y″ − y′x″| / |c′|³ sampled like {@link motionSeries} (per segment, closed
 * intervals); where |c′| = 0 (a cusp) the value is Infinity and the plot leaves a gap.
 */
export function curvatureSeries(spline: MotionCurve, perSegment = 64): MotionPiece[] {
  const v = motionSeries(spline, 1, perSegment);
  const knots = spline.knots;
  const d = spline.degree;
  const n = Math.max(1, Math.floor(perSegment));
  return v.map((piece, i) => {
    const t0 = knots[i].t;
    const h = knots[i + 1].t - t0;
    const c = spline.coefficients(i);
    const hit = cached(CURVATURE, i, n, t0, h, c);
    if (hit) return hit;
    const vs = new Float64Array(piece.t.length);
    for (let k = 0; k < piece.t.length; k++) {
      const tau = (piece.t[k] - t0) / h;
      const x1 = hornerDerivative(c.x, 0, d, tau, 1) / h, y1 = hornerDerivative(c.y, 0, d, tau, 1) / h;
      const x2 = hornerDerivative(c.x, 0, d, tau, 2) / (h * h), y2 = hornerDerivative(c.y, 0, d, tau, 2) / (h * h);
      const sp = Math.hypot(x1, y1);
      vs[k] = sp === 0 ? Infinity : Math.abs(x1 * y2 - y1 * x2) / (sp * sp * sp);
    }
    return remember(CURVATURE, i, n, t0, h, c, { t: piece.t, v: vs });
  });
}

/** The curvature series' slot in the piece cache (after orders 1–3). */
const CURVATURE = 4;

const NAMES = ["|c′(t)|", "|c″(t)|", "|c‴(t)|", "|κ(t)|"];

/**
 * Draws |c′|, |c″| and |c‴| along the whole chain in three stacked panels (each scaled to its
 * own maximum, labelled, value at the cursor printed), knots as vertical lines, and the t cursor.
 * Each segment is its own polyline, so the jump of c‴ at a knot is a visible break.
 */
export function drawMotionPlot(ctx: Ctx2D, o: MotionPlotOptions): void {
  const { palette, spline } = o;
  const L = motionPlotLayout(o.width, o.height, spline.start, spline.end);
  clearPanel(ctx, Math.max(1, o.width), Math.max(1, o.height), palette);
  const colors = [palette.velocity, palette.acceleration, palette.text, palette.cursor];
  // Samples per segment: one per 2 px of a wide segment, at least 16 — but on a long chain whose
  // segments are a few px wide, two per px (at least 2 intervals), so the cost stays per pixel.
  const pxPerSegment = (L.panels[0].right - L.panels[0].left) / Math.max(1, spline.knots.length - 1);
  const per = Math.max(2, Math.ceil(pxPerSegment / 2), Math.min(16, Math.ceil(2 * pxPerSegment)));
  const cursor = Number.isFinite(o.t) ? Math.min(spline.end, Math.max(spline.start, o.t)) : null;
  const cx = cursor === null ? 0 : clampPx(L.tToX(cursor));
  const small = uiFont(11);

  for (let k = 0; k < MOTION_PANELS; k++) {
    const rect = L.panels[k];
    const pieces = k < 3 ? motionSeries(spline, k + 1, per) : curvatureSeries(spline, per);
    let max = 0;
    for (const p of pieces) for (const v of p.v) if (Number.isFinite(v) && v > max) max = v;
    // Near a cusp |κ| grows without bound: scale to the 95th percentile so the rest stays readable.
    if (k === 3) max = Math.min(max, percentile(pieces, 0.95) * 1.5 || max);
    const step = niceStep(max > 0 ? max : 1, 2);
    const vmax = max > 0 ? Math.ceil((max * 1.02) / step) * step : 1;
    const y = linearMap(0, vmax, rect.bottom, rect.top);

    ctx.save();
    ctx.setLineDash([]);
    ctx.lineWidth = 1;
    ctx.strokeStyle = palette.gridMajor;
    ctx.beginPath();
    ctx.rect(rect.left + 0.5, rect.top + 0.5, rect.right - rect.left - 1, rect.bottom - rect.top - 1);
    ctx.stroke();
    // Knot lines closer than 3 px would only grey the panel: then none (the pieces still break there).
    if (pxPerSegment >= 3) {
      ctx.beginPath();
      for (const kn of spline.knots) {
        const x = Math.round(clampPx(L.tToX(kn.t))) + 0.5;
        ctx.moveTo(x, rect.top);
        ctx.lineTo(x, rect.bottom);
      }
      ctx.stroke();
    }
    ctx.restore();
    drawLabel(ctx, formatTick(vmax, step), rect.left - 4, rect.top + 1, { color: palette.textMuted, halo: palette.background, font: small, align: "right", baseline: "top" });
    drawLabel(ctx, "0", rect.left - 4, rect.bottom, { color: palette.textMuted, halo: palette.background, font: small, align: "right", baseline: "bottom" });

    // All pieces in one array, separated by a NaN point (where the polyline breaks): one
    // allocation and one stroke per panel however long the chain.
    let n = 0;
    for (const p of pieces) n += p.t.length + 1;
    const pts = new Float64Array(2 * n);
    let j = 0;
    for (const p of pieces) {
      for (let i = 0; i < p.t.length; i++) {
        pts[j++] = L.tToX(p.t[i]);
        pts[j++] = y.toPx(Math.min(p.v[i], vmax));
      }
      pts[j++] = NaN;
      pts[j++] = NaN;
    }
    strokePolyline(ctx, pts, { color: colors[k], width: 2 });

    let label = NAMES[k];
    if (cursor !== null) {
      const d = spline.derivative(cursor, Math.min(k + 1, 3));
      const mag = k < 3 ? Math.hypot(d[0], d[1]) : Math.abs(curvatureAt(spline, cursor));
      if (Number.isFinite(mag)) label += ` = ${formatTick(mag, niceStep(vmax, 100))}`;
    }
    drawLabel(ctx, label, rect.left + 6, rect.top + 4, { color: colors[k], halo: palette.background, font: uiFont(12, "600"), baseline: "top" });
  }

  const bottom = L.panels[MOTION_PANELS - 1].bottom;
  const tickStep = niceStep(spline.end - spline.start, 5);
  for (let v = Math.ceil(spline.start / tickStep) * tickStep, n = 0; v <= spline.end + tickStep * 1e-9 && n < 50; v += tickStep, n++) {
    drawLabel(ctx, formatTick(v, tickStep), L.tToX(v), bottom + 4, { color: palette.textMuted, halo: palette.background, font: small, align: "center", baseline: "top" });
  }
  if (cursor !== null) {
    ctx.save();
    ctx.setLineDash([]);
    ctx.strokeStyle = palette.cursor;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(cx, L.panels[0].top);
    ctx.lineTo(cx, bottom);
    ctx.stroke();
    ctx.restore();
  }
}

/** The last percentile asked for, kept while the pieces are the same (a drag reuses most). */
let lastPercentile: { pieces: readonly MotionPiece[]; q: number; value: number } | null = null;

/** The q-quantile of the finite values of all pieces (0 when there are none). */
function percentile(pieces: readonly MotionPiece[], q: number): number {
  const last = lastPercentile;
  if (last && last.q === q && last.pieces.length === pieces.length && last.pieces.every((p, i) => p === pieces[i])) return last.value;
  const value = quantile(pieces, q);
  lastPercentile = { pieces, q, value };
  return value;
}

function quantile(pieces: readonly MotionPiece[], q: number): number {
  const all: number[] = [];
  for (const p of pieces) for (const v of p.v) if (Number.isFinite(v)) all.push(v);
  if (all.length === 0) return 0;
  all.sort((a, b) => a - b);
  return all[Math.min(all.length - 1, Math.floor(q * all.length))];
}

/** Signed curvature at t from the curve's first two derivatives (Infinity where c′ = 0). */
function curvatureAt(spline: MotionCurve, t: number): number {
  const [x1, y1] = spline.derivative(t, 1);
  const [x2, y2] = spline.derivative(t, 2);
  const sp = Math.hypot(x1, y1);
  return sp === 0 ? Infinity : (x1 * y2 - y1 * x2) / (sp * sp * sp);
}
