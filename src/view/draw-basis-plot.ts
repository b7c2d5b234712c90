import { cubicBasis, quinticBasis } from "../core/index";
import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import { basisRole, cubicBasisRole, roleColor, type Palette } from "./palette";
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
  /** The cursor's local τ in [0, 1] (clamped; non-finite hides the cursor). */
  t: number;
  /** E.g. "segment 2 of 3", printed at the top left. */
  segmentLabel?: string;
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

/** Evaluates quintic H_i (i < 6) or cubic H_j³ at τ. */
function basisAt(kind: "q" | "c", i: number, tau: number): number {
  return (kind === "q" ? quinticBasis(tau) : cubicBasis(tau))[i];
}

/**
 * The vertical range that shows the chosen functions: from min(0, their minimum) to their
 * maximum on τ ∈ [0, 1] (H4's minimum ≈ −0.2; H2 and H3 alone peak near 0.017, so they get an
 * axis of their own), plus 6 % padding; [0, 1] when none is shown.
 */
export function basisValueRange(quintic: readonly boolean[], cubic: boolean): ValueRange {
  const key = quintic.slice(0, 6).map((b) => (b ? 1 : 0)).join("") + (cubic ? 1 : 0);
  const hit = rangeCache.get(key);
  if (hit) return hit;
  let lo = 0;
  let hi = quintic.slice(0, 6).some(Boolean) || cubic ? 0 : 1;
  for (let k = 0; k <= 200; k++) {
    const tau = k / 200;
    const q = quinticBasis(tau);
    for (let i = 0; i < 6; i++) if (quintic[i]) (lo = Math.min(lo, q[i])), (hi = Math.max(hi, q[i]));
    if (cubic) for (const v of cubicBasis(tau)) (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
  }
  const pad = (hi - lo) * 0.06;
  const range = Object.freeze({ min: lo - pad, max: hi + pad });
  rangeCache.set(key, range);
  return range;
}

const rangeCache = new Map<string, ValueRange>();

const ALL_RANGE = basisValueRange([true, true, true, true, true, true], true);

/**
 * The basis plot's mapping for a width × height CSS px panel (τ ∈ [0, 1] left to right, value up).
 * `range` defaults to the range needed by all functions; pass `basisValueRange(...)` to match a plot
 * drawn with fewer. The τ mapping does not depend on `range`, so `xToTau` is all the element needs
 * to turn a pointer x into τ.
 */
export function basisPlotLayout(width: number, height: number, range: ValueRange = ALL_RANGE): BasisPlotLayout {
  const w = Math.max(1, width);
  const h = Math.max(1, height);
  const column = w >= 320 ? 104 : 0;
  const rect: PlotRect = { left: 36, top: 22, right: Math.max(37, w - 12 - column), bottom: Math.max(23, h - 22) };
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

/** Where to put the label of quintic H_i: near its largest |value| on τ ∈ [0.1, 0.9]. */
const LABEL_SPOTS: readonly { tau: number; v: number }[] = [0, 1, 2, 3, 4, 5].map((i) => {
  let best = { tau: 0.1, v: basisAt("q", i, 0.1) };
  for (let k = 10; k <= 90; k++) {
    const tau = k / 100;
    const v = basisAt("q", i, tau);
    if (Math.abs(v) > Math.abs(best.v) + 1e-12) best = { tau, v };
  }
  return best;
});

/** Dash of quintic H_i: H0, H1, H2 solid; their mirror partners H5, H4, H3 dashed. */
export function quinticDash(i: number): number[] {
  return i <= 2 ? [] : [7, 4];
}

/** Dash of the cubic basis functions (dotted and thinner than any quintic line). */
export const CUBIC_BASIS_DASH: readonly number[] = [2, 3];

/**
 * Draws the basis-function panel: frame and gridlines (τ = 0, ½, 1; value 0, ½, 1), the shown
 * quintic H_i in their role colours (H0–H2 solid, H3–H5 dashed, each labelled), the cubic H_i³
 * dotted when `cubic`, and the τ cursor as a vertical line with a dot on each shown function and
 * a compact list of values ("τ = 0.250", "H0 = 0.500", …) in a column beside the plot — over a
 * plot too narrow for the column, only "τ = …".
 */
export function drawBasisPlot(ctx: Ctx2D, o: BasisPlotOptions): void {
  const { palette } = o;
  const range = basisValueRange(o.quintic, o.cubic);
  const L = basisPlotLayout(o.width, o.height, range);
  const { rect, tau, value } = L;
  clearPanel(ctx, Math.max(1, o.width), Math.max(1, o.height), palette);
  // Value gridlines at nice steps of the shown range, labelled with their true values.
  const step = niceStep(range.max - range.min, 3);
  const ys = tickValues(range.min, range.max, step).map((v) => ({ v, label: formatTick(v, step), strong: Math.abs(v) < step * 1e-6 }));
  drawPlotGrid(ctx, rect, tau, value, [{ v: 0, label: "0" }, { v: 0.5, label: "0.5" }, { v: 1, label: "1" }], ys, palette);
  if (o.segmentLabel) {
    drawLabel(ctx, o.segmentLabel, rect.left, 6, { color: palette.textMuted, halo: palette.background, font: uiFont(11), baseline: "top" });
  }

  const n = Math.max(32, Math.min(400, Math.ceil((rect.right - rect.left) / 2)));
  // One basis evaluation per τ, shared by all curves: xs[k], then per function its y px.
  const py: Float64Array[] = Array.from({ length: 10 }, () => new Float64Array(n + 1));
  const xs = new Float64Array(n + 1);
  for (let k = 0; k <= n; k++) {
    const s = k / n;
    xs[k] = tau.toPx(s);
    const q = quinticBasis(s);
    for (let i = 0; i < 6; i++) py[i][k] = value.toPx(q[i]);
    if (o.cubic) {
      const c = cubicBasis(s);
      for (let i = 0; i < 4; i++) py[6 + i][k] = value.toPx(c[i]);
    }
  }
  const curve = (kind: "q" | "c", i: number): Float64Array => {
    const y = py[kind === "q" ? i : 6 + i];
    const pts = new Float64Array(2 * (n + 1));
    for (let k = 0; k <= n; k++) (pts[2 * k] = xs[k]), (pts[2 * k + 1] = y[k]);
    return pts;
  };

  const shown: { name: string; color: string; v: number }[] = [];
  const cursor = Number.isFinite(o.t) ? Math.min(1, Math.max(0, o.t)) : null;
  if (o.cubic) {
    for (let i = 0; i < 4; i++) {
      const color = roleColor(palette, cubicBasisRole(i));
      strokePolyline(ctx, curve("c", i), { color, width: 1.5, dash: [...CUBIC_BASIS_DASH], alpha: 0.9 });
    }
  }
  for (let i = 0; i < 6; i++) {
    if (!o.quintic[i]) continue;
    const color = roleColor(palette, basisRole(i));
    strokePolyline(ctx, curve("q", i), { color, width: 2.25, dash: quinticDash(i) });
    const spot = LABEL_SPOTS[i];
    const up = spot.v >= 0;
    drawLabel(ctx, `H${i}`, tau.toPx(spot.tau), value.toPx(spot.v) + (up ? -6 : 6), {
      color,
      halo: palette.background,
      font: uiFont(12, "600"),
      align: "center",
      baseline: up ? "bottom" : "top",
    });
  }
  if (cursor === null) return;

  shown.push({ name: "τ", color: palette.cursor, v: cursor });
  for (let i = 0; i < 6; i++) if (o.quintic[i]) shown.push({ name: `H${i}`, color: roleColor(palette, basisRole(i)), v: basisAt("q", i, cursor) });
  if (o.cubic) for (let i = 0; i < 4; i++) shown.push({ name: `H${i}³`, color: roleColor(palette, cubicBasisRole(i)), v: basisAt("c", i, cursor) });

  const cx = clampPx(tau.toPx(cursor));
  ctx.save();
  ctx.setLineDash([]);
  ctx.strokeStyle = palette.cursor;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(cx, rect.top);
  ctx.lineTo(cx, rect.bottom);
  ctx.stroke();
  for (const s of shown.slice(1)) {
    ctx.fillStyle = s.color;
    ctx.strokeStyle = palette.background;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(cx, clampPx(value.toPx(s.v)), 3.5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  ctx.restore();
  // Beside the plot the list gets the column, its lines closer when many are shown (cubic on);
  // over a narrow plot only τ, so no curve is hidden (the cursor panel lists every value).
  const listed = L.listInside ? shown.slice(0, 1) : shown;
  const lineH = Math.max(11, Math.min(15, (o.height - rect.top - 6) / Math.max(1, listed.length)));
  const font = uiFont(lineH < 14 ? 11 : 12);
  const digits = step < 0.05 ? 4 : 3;
  if (L.listInside) {
    ctx.save();
    ctx.globalAlpha = 0.85;
    ctx.fillStyle = palette.background;
    ctx.fillRect(L.listX - 4, rect.top, 100, listed.length * lineH + 6);
    ctx.restore();
  }
  listed.forEach((s, k) => {
    const text = `${s.name} = ${(Math.abs(s.v) < 0.5 * 10 ** -digits ? 0 : s.v).toFixed(digits)}`;
    drawLabel(ctx, text, L.listX, rect.top + 4 + k * lineH, { color: s.color, halo: palette.background, font, baseline: "top" });
  });
}
