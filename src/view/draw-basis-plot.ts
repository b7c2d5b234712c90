import { plotFactor, plotName, timeAt, timeCaption, timeLabel, type BasisTime } from "./basis-weights";
import { FUNCTION_COUNT, SEPTIC_FIRST, functionColor, functionExtrema, functionValue, labelSpots } from "./basis-set";
import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import type { Palette } from "./palette";
import { clearPanel, drawPlotGrid, linearMap, type LinearMap, type PlotRect } from "./plot-frame";
import { strokePolyline } from "./polyline";
import { clampPx } from "./safe";
import { formatTick, niceStep } from "./nice-step";
import { tickValues } from "./ticks";

/** Input of {@link drawBasisPlot}. Sizes in CSS px (caller applies the dpr transform). */
export interface BasisPlotOptions {
  width: number;
  height: number;
  palette: Palette;
  /** H0..H5 shown (notes' order p0, v0, a0, a1, v1, p1). */
  quintic: readonly boolean[];
  /** Also show the cubic basis H0³..H3³ (dotted, thinner). */
  cubic: boolean;
  /** Also show the septic basis H0⁷..H7⁷ (dash-dotted, thinner). */
  septic?: boolean;
  /** Plot the functions (0, default), their first (1) or second (2) derivatives in τ. */
  derivative?: number;
  /** The cursor's local τ in [0, 1] (clamped; non-finite hides the cursor). */
  t: number;
  /** E.g. "segment 2 of 3", printed at the top left. */
  segmentLabel?: string;
  /**
   * Exercise 3's interval: the horizontal axis in t = t0 + h·τ (numbers t0, midpoint, t1, the
   * cursor as "t = …"), and with `scaled` the weights in t, h^k·H (see basis-weights.ts).
   */
  time?: BasisTime | null;
}

/** Value range (min, max) of a plot's vertical axis. */
export interface ValueRange {
  min: number;
  max: number;
}

/** Mapping of the basis plot: plot rectangle, τ ↔ x and value ↔ y, and the value-list column. */
export interface BasisPlotLayout {
  readonly rect: PlotRect;
  readonly tau: LinearMap;
  readonly value: LinearMap;
  /** Left edge of the cursor value list; `listInside` when it overlays the plot (narrow panels). */
  readonly listX: number;
  readonly listInside: boolean;
  /** Pointer x (CSS px) → τ, clamped to [0, 1]. */
  xToTau(x: number): number;
  /** τ → x (CSS px). */
  tauToX(tau: number): number;
}

/** Which plot functions (see basis-set.ts) are shown: the quintic toggles, the cubic's four, the septic's eight. */
function shownFunctions(quintic: readonly boolean[], cubic: boolean, septic: boolean): number[] {
  return Array.from({ length: FUNCTION_COUNT }, (_, f) => f).filter((f) => (f < 6 ? quintic[f] : f < SEPTIC_FIRST ? cubic : septic));
}

/**
 * The vertical range that shows the chosen functions (or their `derivative`-th derivatives):
 * from min(0, their minimum) to their maximum on τ ∈ [0, 1] (H4's minimum ≈ −0.2; H2 and H3
 * alone peak near 0.017, so they get an axis of their own; H0″ reaches ±5.8), each times its
 * factor when `time.scaled` (h·H1, h²·H2, …), plus 6 % padding; [0, 1] when none is shown.
 */
export function basisValueRange(quintic: readonly boolean[], cubic: boolean, time?: BasisTime | null, derivative = 0, septic = false): ValueRange {
  const fns = shownFunctions(quintic, cubic, septic);
  let lo = 0;
  let hi = fns.length ? 0 : 1;
  for (const f of fns) {
    const w = plotFactor(f, time);
    const [min, max] = functionExtrema(f, derivative);
    (lo = Math.min(lo, w * min)), (hi = Math.max(hi, w * max));
  }
  const pad = (hi - lo) * 0.06;
  return { min: lo - pad, max: hi + pad };
}

/** The range of H0–H5 and the cubic's four (basisPlotLayout's default), computed at its first use, not at load. */
let allRange: ValueRange | null = null;

/**
 * The basis plot's mapping for a width × height CSS px panel (τ ∈ [0, 1] left to right, value up).
 * `range` defaults to the range needed by all functions; pass `basisValueRange(...)` to match a plot
 * drawn with fewer. The τ mapping does not depend on `range`, so `xToTau` is all the element needs
 * to turn a pointer x into τ.
 */
export function basisPlotLayout(width: number, height: number, range: ValueRange = (allRange ??= basisValueRange([true, true, true, true, true, true], true))): BasisPlotLayout {
  const w = Math.max(1, width);
  const h = Math.max(1, height);
  const column = w >= 320 ? 104 : 0;
  // A header row above the plot (y 4–16) holds the segment's name and, over a narrow plot, τ, so
  // neither covers a curve or an H label.
  const rect: PlotRect = { left: 36, top: 34, right: Math.max(37, w - 12 - column), bottom: Math.max(35, h - 22) };
  const tau = linearMap(0, 1, rect.left, rect.right);
  const value = linearMap(range.min, range.max, rect.bottom, rect.top);
  return {
    rect,
    tau,
    value,
    listX: column ? w - column : Math.max(rect.left + 4, rect.right - 96),
    listInside: column === 0,
    xToTau: (x) => Math.min(1, Math.max(0, tau.fromPx(x))),
    tauToX: (t) => tau.toPx(t),
  };
}

/** A cursor value for the list: 3 or 4 decimals on an axis of ordinary steps, else 4 significant digits. */
function valueText(v: number, step: number): string {
  if (step < 1e-3 || Math.abs(v) >= 1e5) return String(Number(v.toPrecision(4)));
  const digits = step < 0.05 ? 4 : 3;
  return (Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits);
}

/** Dash of quintic H_i: H0, H1, H2 solid; their mirror partners H5, H4, H3 dashed. */
export function quinticDash(i: number): number[] {
  return i <= 2 ? [] : [7, 4];
}

/** Dash of the cubic basis functions (dotted and thinner than any quintic line). */
export const CUBIC_BASIS_DASH: readonly number[] = [2, 3];

/** Dash of the septic basis functions (dash-dotted, as thin as the cubic's). */
export const SEPTIC_BASIS_DASH: readonly number[] = [9, 3, 2, 3];

/**
 * Draws the basis-function panel: frame and gridlines (τ = 0, ½, 1, numbered in t with `time`;
 * values at nice steps), the shown quintic H_i in their role colours (H0–H2 solid, H3–H5 dashed),
 * the cubic H_i³ dotted when `cubic`, the septic H_i⁷ dash-dotted when `septic` — or, with
 * `derivative` 1 or 2, their derivatives H_i′, H_i″ in τ on a range of their own — each labelled
 * ("h·H1" when scaled, "H2″"), and the cursor as a vertical line with a dot on each shown function
 * and a list of values ("τ = 0.250" or "t = 2.500", "H0 = 0.500", …) in a column beside the plot
 * — over a plot too narrow for the column, only its first line, in the header. Returns every line
 * of that list (empty without a cursor).
 */
export function drawBasisPlot(ctx: Ctx2D, o: BasisPlotOptions): string[] {
  const { palette } = o;
  const time = o.time ?? null;
  const order = o.derivative === 1 || o.derivative === 2 ? o.derivative : 0;
  const range = basisValueRange(o.quintic, o.cubic, time, order, !!o.septic);
  const L = basisPlotLayout(o.width, o.height, range);
  const { rect, tau, value } = L;
  clearPanel(ctx, Math.max(1, o.width), Math.max(1, o.height), palette);
  // Value gridlines at nice steps of the shown range, labelled with their true values.
  const step = niceStep(range.max - range.min, 3);
  const ys = tickValues(range.min, range.max, step).map((v) => ({ v, label: formatTick(v, step), strong: Math.abs(v) < step * 1e-6 }));
  const xs = [0, 0.5, 1].map((v) => ({ v, label: time ? timeLabel(timeAt(time, v), time) : String(v) }));
  drawPlotGrid(ctx, rect, tau, value, xs, ys, palette);
  const header = o.segmentLabel ?? (time ? timeCaption(time) : "");
  drawLabel(ctx, header, rect.left, 4, { color: palette.textMuted, halo: palette.background, font: uiFont(11), baseline: "top" });

  const n = Math.max(32, Math.min(400, Math.ceil((rect.right - rect.left) / 2)));
  // pts[f] holds x, y px of function f, by Horner on its row at each τ.
  const fns = shownFunctions(o.quintic, o.cubic, !!o.septic);
  const pts: Float64Array[] = [];
  const w = (f: number): number => plotFactor(f, time);
  for (const f of fns) {
    const line = (pts[f] = new Float64Array(2 * (n + 1)));
    for (let k = 0; k <= n; k++) (line[2 * k] = tau.toPx(k / n)), (line[2 * k + 1] = value.toPx(w(f) * functionValue(f, order, k / n)));
  }
  const name = (f: number): string => plotName(f, !!time?.scaled, order);
  const color = (f: number): string => functionColor(palette, f);
  // The comparisons first (under the quintic lines), then every label over all the lines.
  for (const f of fns) if (f >= 6) strokePolyline(ctx, pts[f], { color: color(f), width: 1.5, dash: [...(f < SEPTIC_FIRST ? CUBIC_BASIS_DASH : SEPTIC_BASIS_DASH)], alpha: 0.9 });
  for (const f of fns) if (f < 6) strokePolyline(ctx, pts[f], { color: color(f), width: 2.25, dash: quinticDash(f) });
  // The comparisons' labels only where the plot has room for ten (not on a phone's short plot).
  const spots = labelSpots(order);
  for (const f of fns.filter((f) => f < 6 || rect.bottom - rect.top >= 100)) {
    const spot = spots[f];
    drawLabel(ctx, name(f), tau.toPx(spot.tau), value.toPx(w(f) * spot.v) + (spot.up ? -6 : 6), {
      color: color(f),
      halo: palette.background,
      font: uiFont(f < 6 && rect.right - rect.left >= 260 ? 12 : 11, "600"),
      align: "center",
      baseline: spot.up ? "bottom" : "top",
    });
  }
  const cursor = Number.isFinite(o.t) ? Math.min(1, Math.max(0, o.t)) : null;
  if (cursor === null) return [];

  const shown = fns.map((f) => ({ name: name(f), color: color(f), v: w(f) * functionValue(f, order, cursor) }));
  const cx = clampPx(tau.toPx(cursor));
  ctx.save();
  ctx.setLineDash([]);
  ctx.strokeStyle = palette.cursor;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(cx, rect.top);
  ctx.lineTo(cx, rect.bottom);
  ctx.stroke();
  for (const s of shown) {
    ctx.fillStyle = s.color;
    ctx.strokeStyle = palette.background;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(cx, clampPx(value.toPx(s.v)), 3.5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  ctx.restore();
  const lines = [
    { text: time ? `t = ${timeAt(time, cursor).toFixed(3)}` : `τ = ${cursor.toFixed(3)}`, color: palette.cursor },
    ...shown.map((s) => ({ text: `${s.name} = ${valueText(s.v, step)}`, color: s.color })),
  ];
  // Beside the plot the list gets the column from the top (the header row is free there), its
  // lines closer when many are shown (cubic on); over a narrow plot only the first, so no curve
  // is hidden (the cursor panel lists every value).
  const inside = L.listInside;
  const listed = inside ? lines.slice(0, 1) : lines;
  const lineH = Math.max(10, Math.min(15, (o.height - 8) / listed.length));
  const font = uiFont(lineH < 11 ? 10 : lineH < 14 ? 11 : 12);
  listed.forEach((s, k) => {
    drawLabel(ctx, s.text, inside ? rect.right : L.listX, 4 + k * lineH, { color: s.color, halo: palette.background, font, baseline: "top", align: inside ? "right" : "left" });
  });
  return lines.map((l) => l.text);
}
