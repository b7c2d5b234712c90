import type { Vec2 } from "../core/index";
import type { MapFrame } from "../model/length-map";
import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import { formatTick, niceStep } from "./nice-step";
import type { Palette } from "./palette";
import { clearPanel, linearMap, type PlotRect } from "./plot-frame";
import { clampPx } from "./safe";
import { tickValues } from "./ticks";

/** The map's square on the canvas: a0 x to the right, a0 y up, equal scales. */
export interface LengthMapLayout {
  readonly rect: PlotRect;
  /** a0 → canvas CSS px. */
  toPx(a: Vec2): Vec2;
  /** Canvas CSS px → a0 (unclamped). */
  fromPx(x: number, y: number): Vec2;
}

/** The square plot in a width × height px panel, room for the axis numbers at the left and below. */
export function lengthMapLayout(width: number, height: number, f: MapFrame): LengthMapLayout {
  const side = Math.max(1, Math.min(width - 46, height - 26));
  const left = Math.max(40, (width - side) / 2 + 17);
  const rect: PlotRect = { left, top: 6, right: left + side, bottom: 6 + side };
  const x = linearMap(f.cx - f.half, f.cx + f.half, rect.left, rect.right);
  const y = linearMap(f.cy - f.half, f.cy + f.half, rect.bottom, rect.top);
  return { rect, toPx: (a) => [x.toPx(a[0]), y.toPx(a[1])], fromPx: (px, py) => [x.fromPx(px), y.fromPx(py)] };
}

/** Bands of the shading: the map reads like a contour plot. */
export const BANDS = 9;

/** `#rrggbb` → [r, g, b]. */
function rgb(hex: string): [number, number, number] {
  return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as [number, number, number];
}

/**
 * The shading as RGBA pixels (w × h, row 0 at the top = the frame's largest a0 y): each pixel's
 * length by bilinear interpolation of the n × n grid `values` (values[j·n + i] at gridPoint i, j),
 * then its level (L − min)/(max − min), square-rooted so the bowl's bottom gets the most bands, in
 * BANDS steps from the position colour (the bottom) to the background (the rim). Non-finite
 * values are drawn as the background.
 */
export function shadeLengths(values: ArrayLike<number>, n: number, w: number, h: number, palette: Palette): Uint8ClampedArray {
  let lo = Infinity, hi = -Infinity;
  for (let k = 0; k < n * n; k++) if (Number.isFinite(values[k])) (lo = Math.min(lo, values[k])), (hi = Math.max(hi, values[k]));
  const out = new Uint8ClampedArray(4 * w * h);
  const low = rgb(palette.position), high = rgb(palette.background);
  const span = hi > lo ? hi - lo : 1;
  // the BANDS + 1 colours (band k at level min(1, k / (BANDS − 1)); the last also for non-finite
  // lengths), each pixel then one 32-bit copy: the bytes as if written channel by channel
  const table = new Uint8ClampedArray(4 * (BANDS + 1));
  for (let k = 0; k <= BANDS; k++) {
    const level = Math.min(1, k / (BANDS - 1));
    for (let ch = 0; ch < 3; ch++) table[4 * k + ch] = low[ch] + (high[ch] - low[ch]) * (0.15 + 0.85 * level);
    table[4 * k + 3] = 255;
  }
  const colours = new Uint32Array(table.buffer), pixels = new Uint32Array(out.buffer);
  for (let py = 0; py < h; py++) {
    const gy = (1 - (py + 0.5) / h) * (n - 1);
    const j = Math.min(n - 2, Math.floor(gy)), fy = gy - j;
    for (let px = 0; px < w; px++) {
      const gx = ((px + 0.5) / w) * (n - 1);
      const i = Math.min(n - 2, Math.floor(gx)), fx = gx - i;
      const a = values[j * n + i], b = values[j * n + i + 1], c = values[(j + 1) * n + i], d = values[(j + 1) * n + i + 1];
      const v = (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
      const band = Number.isFinite(v) ? Math.min(BANDS, Math.floor(Math.sqrt(Math.max(0, (v - lo) / span)) * BANDS)) : BANDS;
      pixels[py * w + px] = colours[band];
    }
  }
  return out;
}

/** What {@link drawLengthMap} draws. */
export interface LengthMapOptions {
  width: number;
  height: number;
  palette: Palette;
  frame: MapFrame;
  /** The shading (see shadeLengths) as an image, or null while none is computed. */
  shading: CanvasImageSource | null;
  /** The current a0, marked with the acceleration handle's triangle (clamped to the edge when outside). */
  current: Vec2;
  /** The bottom of the bowl (ring), or null; `exact`: the core's optimum, else the grid's estimate ("≈"). */
  minimum: Vec2 | null;
  exact: boolean;
}

/**
 * Draws the map: the shading in its square, a frame, a0 x and a0 y numbers at nice steps, the
 * bottom as a ring labelled "min" (or "≈ min"), and the current a0 as a triangle labelled "a0".
 */
export function drawLengthMap(ctx: Ctx2D, o: LengthMapOptions): void {
  const { palette, frame } = o;
  const L = lengthMapLayout(o.width, o.height, frame);
  const { rect } = L;
  clearPanel(ctx, Math.max(1, o.width), Math.max(1, o.height), palette);
  if (o.shading) ctx.drawImage(o.shading, rect.left, rect.top, rect.right - rect.left, rect.bottom - rect.top);
  ctx.save();
  ctx.setLineDash([]);
  ctx.strokeStyle = palette.gridMajor;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.rect(rect.left + 0.5, rect.top + 0.5, rect.right - rect.left - 1, rect.bottom - rect.top - 1);
  ctx.stroke();
  ctx.restore();
  const step = niceStep(2 * frame.half, 4);
  const font = uiFont(11);
  const style = { color: palette.textMuted, halo: palette.background, font };
  for (const v of tickValues(frame.cx - frame.half, frame.cx + frame.half, step)) {
    drawLabel(ctx, formatTick(v, step), L.toPx([v, frame.cy])[0], rect.bottom + 4, { ...style, align: "center", baseline: "top" });
  }
  for (const v of tickValues(frame.cy - frame.half, frame.cy + frame.half, step)) {
    drawLabel(ctx, formatTick(v, step), rect.left - 4, L.toPx([frame.cx, v])[1], { ...style, align: "right", baseline: "middle" });
  }
  const inside = (p: Vec2): Vec2 => [clampPx(Math.min(rect.right, Math.max(rect.left, p[0]))), clampPx(Math.min(rect.bottom, Math.max(rect.top, p[1])))];
  if (o.minimum) {
    const [x, y] = inside(L.toPx(o.minimum));
    ctx.save();
    ctx.setLineDash([]);
    ctx.lineWidth = 4;
    ctx.strokeStyle = palette.background;
    ctx.beginPath();
    ctx.arc(x, y, 6, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.lineWidth = 2;
    ctx.strokeStyle = palette.cursor;
    ctx.stroke();
    ctx.restore();
    drawLabel(ctx, o.exact ? "min" : "≈ min", x + 9, y - 2, { color: palette.cursor, halo: palette.background, font: uiFont(11, "600"), baseline: "bottom" });
  }
  const [cx, cy] = inside(L.toPx(o.current));
  ctx.save();
  ctx.setLineDash([]);
  ctx.fillStyle = palette.acceleration;
  ctx.strokeStyle = palette.background;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(cx, cy - 7);
  ctx.lineTo(cx + 6.5, cy + 5);
  ctx.lineTo(cx - 6.5, cy + 5);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  ctx.restore();
  drawLabel(ctx, "a0", cx + 8, cy + 2, { color: palette.acceleration, halo: palette.background, font: uiFont(11, "600"), baseline: "top" });
}
