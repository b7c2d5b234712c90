import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import { formatTick, niceStep } from "./nice-step";
import type { Palette } from "./palette";
import { clearPanel, linearMap, type LinearMap, type PlotRect } from "./plot-frame";
import { strokePolyline } from "./polyline";
import { curvatureMagnitude, curvatureSeries, motionSeries, type MotionCurve, type MotionPiece } from "./motion-series";
import { clampPx } from "./safe";
import { tickValues } from "./ticks";

export { curvatureSeries, motionSeries, type MotionCurve, type MotionPiece } from "./motion-series";

/** Input of {@link drawMotionPlot}. Sizes in CSS px. */
export interface MotionPlotOptions {
  width: number;
  height: number;
  palette: Palette;
  spline: MotionCurve;
  /** Global t of the cursor; non-finite hides it. */
  t: number;
  /**
   * Least scale per panel: top value and its label step (a live gesture keeps its scales from
   * shrinking, see MotionPanel); a panel that outgrows its floor gets 1.5× headroom.
   */
  floor?: readonly { vmax: number; step: number }[];
  /**
   * Comparison curves (the cubic, the septic) over the same knots, drawn thin and dashed in the
   * |c′|, |c″|, |c‴| panels and counted in their scales: the cubic's |c″| jumps at the knots where
   * the quintic's doesn't, the septic's |c‴| is continuous where the quintic's jumps.
   */
  compare?: readonly MotionComparison[];
}

/** A comparison curve in the motion plot: the curve, its colour and dash. */
export interface MotionComparison {
  readonly curve: MotionCurve;
  readonly color: string;
  readonly dash: readonly number[];
}

/** Layout of the motion plot: stacked panels (|c′|, |c″|, |c‴|, |κ|) sharing one t axis. */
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

/** Most t labels under the plot (niceStep gives 5–11; more means a degenerate range: then none). */
const MAX_T_LABELS = 50;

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

const NAMES = ["|c′(t)|", "|c″(t)|", "|c‴(t)|", "|κ(t)|"];

/** One panel of the plot as drawn: its rectangle, samples, scale and colour. */
export interface MotionPanelModel {
  readonly rect: PlotRect;
  readonly pieces: readonly MotionPiece[];
  /** The comparison curves' pieces in this panel (none in |κ|'s). */
  readonly extra: readonly { readonly pieces: readonly MotionPiece[]; readonly color: string; readonly dash: readonly number[] }[];
  readonly vmax: number;
  readonly step: number;
  readonly y: LinearMap;
  readonly color: string;
}

/** Everything {@link drawMotionPlot} draws, computed once (the plot drawn in parts shares it). */
export interface MotionPlotModel {
  readonly layout: MotionPlotLayout;
  /** Samples per segment. */
  readonly per: number;
  readonly pxPerSegment: number;
  readonly panels: readonly MotionPanelModel[];
  /** Cursor t clamped to the chain, or null; its x (px). */
  readonly cursor: number | null;
  readonly cx: number;
}

/**
 * The plot's model: layout, samples per segment (one per 2 px of a wide segment, at least 16 —
 * on a long chain whose segments are a few px wide, two per px, at least 2 intervals, so the cost
 * stays per pixel) and each panel's pieces and scale (its own maximum; |κ| at 1.5 × its 95th
 * percentile, since near a cusp it grows without bound).
 */
export function motionPlotModel(o: MotionPlotOptions, memo: QuantileMemo = new QuantileMemo()): MotionPlotModel {
  const { palette, spline } = o;
  const layout = motionPlotLayout(o.width, o.height, spline.start, spline.end);
  const colors = [palette.velocity, palette.acceleration, palette.text, palette.cursor];
  const pxPerSegment = (layout.panels[0].right - layout.panels[0].left) / Math.max(1, spline.knots.length - 1);
  const per = Math.max(2, Math.ceil(pxPerSegment / 2), Math.min(16, Math.ceil(2 * pxPerSegment)));
  const cursor = Number.isFinite(o.t) ? Math.min(spline.end, Math.max(spline.start, o.t)) : null;
  const panels = layout.panels.map((rect, k): MotionPanelModel => {
    const pieces = k < 3 ? motionSeries(spline, k + 1, per) : curvatureSeries(spline, per);
    const extra = k < 3 ? (o.compare ?? []).map((c) => ({ pieces: motionSeries(c.curve, k + 1, per), color: c.color, dash: c.dash })) : [];
    let max = 0;
    for (const set of [pieces, ...extra.map((e) => e.pieces)]) for (const p of set) for (const v of p.v) if (Number.isFinite(v) && v > max) max = v;
    if (k === 3) max = Math.min(max, memo.quantile(pieces, 0.95) * 1.5 || max);
    let step = niceStep(max > 0 ? max : 1, 2);
    let vmax = max > 0 ? Math.ceil((max * 1.02) / step) * step : 1;
    const floor = o.floor?.[k];
    if (floor && Number.isFinite(floor.vmax)) {
      if (floor.vmax >= vmax) ({ vmax, step } = floor);
      // Outgrown while live: half as much again as needed, so a growing drag rescales rarely.
      else vmax = Math.ceil((max * 1.5) / step) * step;
    }
    return { rect, pieces, extra, vmax, step, y: linearMap(0, vmax, rect.bottom, rect.top), color: colors[k] };
  });
  return { layout, per, pxPerSegment, panels, cursor, cx: cursor === null ? 0 : clampPx(layout.tToX(cursor)) };
}

/**
 * Draws |c′|, |c″|, |c‴| and |κ| along the whole chain in stacked panels (each scaled to its
 * own maximum, labelled, value at the cursor printed), knots as vertical lines, and the t cursor.
 * Each segment is its own polyline, so the jump of c‴ at a knot is a visible break.
 */
export function drawMotionPlot(ctx: Ctx2D, o: MotionPlotOptions, m: MotionPlotModel = motionPlotModel(o)): void {
  drawMotionBase(ctx, o, m);
  drawMotionTop(ctx, o, m);
}

/**
 * The plot without its titles and cursor: background, t labels and, of the panels `panels`
 * accepts (all by default), frames, knot lines, scale labels and the pieces of the segments
 * `keep` accepts (all by default).
 */
export function drawMotionBase(ctx: Ctx2D, o: MotionPlotOptions, m: MotionPlotModel, keep?: (i: number) => boolean, panels?: (k: number) => boolean): void {
  const { palette, spline } = o;
  const L = m.layout;
  clearPanel(ctx, Math.max(1, o.width), Math.max(1, o.height), palette);
  const small = uiFont(11);
  m.panels.forEach(({ rect, pieces, extra, vmax, step, y, color }, k) => {
    if (panels && !panels(k)) return;
    ctx.save();
    ctx.setLineDash([]);
    ctx.lineWidth = 1;
    ctx.strokeStyle = palette.gridMajor;
    ctx.beginPath();
    ctx.rect(rect.left + 0.5, rect.top + 0.5, rect.right - rect.left - 1, rect.bottom - rect.top - 1);
    ctx.stroke();
    // Knot lines closer than 3 px would only grey the panel: then none (the pieces still break there).
    if (m.pxPerSegment >= 3) {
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
    const drawn = keep ? pieces.filter((_, i) => keep(i)) : pieces;
    // the comparisons under the quintic's line, where segments are wide enough to tell apart
    if (m.pxPerSegment >= DENSE_PX) {
      for (const e of extra) strokePolyline(ctx, brokenAtKnots(keep ? e.pieces.filter((_, i) => keep(i)) : e.pieces, L, y, vmax), { color: e.color, width: 1.5, dash: [...e.dash] });
    }
    if (m.pxPerSegment < DENSE_PX) fillEnvelope(ctx, drawn, L, y, vmax, rect, color);
    else strokePolyline(ctx, brokenAtKnots(drawn, L, y, vmax), { color, width: 2 });
  });
  const bottom = L.panels[MOTION_PANELS - 1].bottom;
  const tickStep = niceStep(spline.end - spline.start, 5);
  for (const v of tickValues(spline.start, spline.end + tickStep * 1e-9, tickStep, MAX_T_LABELS)) {
    drawLabel(ctx, formatTick(v, tickStep), L.tToX(v), bottom + 4, { color: palette.textMuted, halo: palette.background, font: small, align: "center", baseline: "top" });
  }
}

/**
 * What lies on top of the plot and follows the cursor: each panel's title with its value at the
 * cursor, and the cursor line (titles sit inside their own panel, so drawing them after all
 * panels rather than after each changes nothing).
 */
export function drawMotionTop(ctx: Ctx2D, o: MotionPlotOptions, m: MotionPlotModel): void {
  const { palette, spline } = o;
  const { cursor, cx } = m;
  m.panels.forEach(({ rect, vmax, color }, k) => {
    let label = NAMES[k];
    if (cursor !== null) {
      const mag = k < 3 ? Math.hypot(...spline.derivative(cursor, k + 1)) : curvatureMagnitude(...spline.derivative(cursor, 1), ...spline.derivative(cursor, 2));
      if (Number.isFinite(mag)) label += ` = ${formatTick(mag, niceStep(vmax, 100))}`;
    }
    drawLabel(ctx, label, rect.left + 6, rect.top + 4, { color, halo: palette.background, font: uiFont(12, "600"), baseline: "top" });
  });
  if (cursor !== null) {
    const L = m.layout;
    ctx.save();
    ctx.setLineDash([]);
    ctx.strokeStyle = palette.cursor;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(cx, L.panels[0].top);
    ctx.lineTo(cx, L.panels[MOTION_PANELS - 1].bottom);
    ctx.stroke();
    ctx.restore();
  }
}

/** Segments narrower than this (px) are drawn as the plot's envelope (see fillEnvelope). */
const DENSE_PX = 2;

/**
 * All pieces in one array, each its own polyline (a NaN point between them, where the line
 * breaks: a jump at a knot shows as a break): one allocation and one stroke however long the chain.
 */
function brokenAtKnots(pieces: readonly MotionPiece[], L: MotionPlotLayout, y: LinearMap, vmax: number): Float64Array {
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
  return pts;
}

/**
 * Segments under DENSE_PX wide are finer than the plot can show (and so are their breaks): per
 * pixel column the least and greatest value, as a filled band 2 px thicker than that range (the
 * width of the line it stands for) — what the pieces would cover, at a fraction of the points,
 * and filled rather than stroked (a stroked zigzag cost Skia four times as much). One polygon per
 * run of columns with samples, all in one path and one fill; values above vmax are drawn at vmax;
 * NaN samples are skipped.
 */
function fillEnvelope(ctx: Ctx2D, pieces: readonly MotionPiece[], L: MotionPlotLayout, y: LinearMap, vmax: number, rect: PlotRect, color: string): void {
  const cols = Math.max(1, Math.ceil(rect.right - rect.left) + 1);
  const lo = new Float64Array(cols).fill(Infinity);
  const hi = new Float64Array(cols).fill(-Infinity);
  for (const p of pieces) {
    for (let i = 0; i < p.t.length; i++) {
      const v = Math.min(p.v[i], vmax);
      if (Number.isNaN(v)) continue;
      const c = Math.min(cols - 1, Math.max(0, Math.floor(L.tToX(p.t[i]) - rect.left)));
      if (v < lo[c]) lo[c] = v;
      if (v > hi[c]) hi[c] = v;
    }
  }
  // Each column reaches halfway to its neighbours' values too: with the 1 px added above and
  // below, the band is about 2 px wide across steep stretches as well, like the line.
  const top = new Float64Array(cols);
  const bottom = new Float64Array(cols);
  for (let c = 0; c < cols; c++) {
    if (!(lo[c] <= hi[c])) continue;
    let a = hi[c], b = lo[c];
    for (const n of [c - 1, c + 1]) {
      if (n < 0 || n >= cols || !(lo[n] <= hi[n])) continue;
      a = Math.max(a, (hi[c] + hi[n]) / 2);
      b = Math.min(b, (lo[c] + lo[n]) / 2);
    }
    top[c] = y.toPx(a) - 1;
    bottom[c] = y.toPx(b) + 1;
  }
  const x = (k: number) => rect.left + k + 0.5;
  ctx.save();
  ctx.fillStyle = color;
  ctx.beginPath();
  for (let c = 0; c < cols; c++) {
    if (!(lo[c] <= hi[c])) continue;
    let e = c;
    while (e + 1 < cols && lo[e + 1] <= hi[e + 1]) e++;
    // Top edge left to right, bottom edge back, 1 px past the end columns (a lone column is 2 px wide too).
    ctx.moveTo(x(c) - 1, top[c]);
    for (let k = c; k <= e; k++) ctx.lineTo(x(k), top[k]);
    ctx.lineTo(x(e) + 1, top[e]);
    ctx.lineTo(x(e) + 1, bottom[e]);
    for (let k = e; k >= c; k--) ctx.lineTo(x(k), bottom[k]);
    ctx.lineTo(x(c) - 1, bottom[c]);
    ctx.closePath();
    c = e;
  }
  ctx.fill();
  ctx.restore();
}

/**
 * Remembers the last quantile asked for, kept while the pieces are the same (a drag reuses most):
 * owned by whoever draws the plot frame after frame (the motion panel), not by this module.
 */
export class QuantileMemo {
  #last: { pieces: readonly MotionPiece[]; q: number; value: number } | null = null;

  /** The q-quantile of the finite values of all pieces (0 when there are none). */
  quantile(pieces: readonly MotionPiece[], q: number): number {
    const last = this.#last;
    if (last && last.q === q && last.pieces.length === pieces.length && last.pieces.every((p, i) => p === pieces[i])) return last.value;
    const value = quantile(pieces, q);
    this.#last = { pieces, q, value };
    return value;
  }
}

function quantile(pieces: readonly MotionPiece[], q: number): number {
  let n = 0;
  for (const p of pieces) n += p.v.length;
  const all = new Float64Array(n);
  let m = 0;
  for (const p of pieces) for (const v of p.v) if (Number.isFinite(v)) all[m++] = v;
  if (m === 0) return 0;
  const finite = all.subarray(0, m).sort(); // typed-array sort: numeric, no comparator calls
  return finite[Math.min(m - 1, Math.floor(q * m))];
}
