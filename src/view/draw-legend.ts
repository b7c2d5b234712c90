import type { Ctx2D } from "./ctx";
import { traceHandleShape } from "./draw-handles";
import { drawLabel, uiFont } from "./label";
import { roleColor, type Palette, type Role } from "./palette";

/** Options for {@link drawLegend}. */
export interface LegendOptions {
  /** Show the dashed cubic entry. */
  cubic: boolean;
  /** Piecewise mode: entries name pᵢ, vᵢ, aᵢ instead of p0, p1 … */
  piecewise?: boolean;
  /** Top-left corner in CSS px. Default (10, 10). */
  x?: number;
  y?: number;
}

interface Entry {
  text: string;
  role?: Role;
  line?: { color: string; dash: number[]; width: number };
}

/** The legend's entries (text and swatch), in drawing order. */
export function legendEntries(palette: Palette, opts: LegendOptions): { text: string; color: string }[] {
  return entries(palette, opts).map((e) => ({
    text: e.text,
    color: e.line ? e.line.color : roleColor(palette, e.role ?? "p"),
  }));
}

function entries(palette: Palette, opts: LegendOptions): Entry[] {
  const pw = opts.piecewise;
  const out: Entry[] = [
    { text: pw ? "position (pᵢ)" : "position (p0, p1)", role: "p" },
    { text: pw ? "velocity (vᵢ)" : "velocity (v0, v1)", role: "v" },
    { text: pw ? "acceleration (aᵢ)" : "acceleration (a0, a1)", role: "a" },
    { text: "quintic curve", line: { color: palette.curve, dash: [], width: 3 } },
  ];
  if (opts.cubic) out.push({ text: "cubic (same p, v)", line: { color: palette.cubic, dash: [7, 5], width: 1.75 } });
  return out;
}

/** Draws a small legend box (handle shapes, curve and optional dashed cubic) at a corner. */
export function drawLegend(ctx: Ctx2D, palette: Palette, opts: LegendOptions): void {
  const list = entries(palette, opts);
  const x0 = opts.x ?? 10;
  const y0 = opts.y ?? 10;
  const rowH = 19;
  const font = uiFont(12);
  ctx.save();
  ctx.font = font;
  let textW = 0;
  for (const e of list) {
    const w = ctx.measureText(e.text).width;
    if (Number.isFinite(w) && w > textW) textW = w;
  }
  const w = Math.min(Math.ceil(textW) + 46, 260);
  const h = list.length * rowH + 10;
  ctx.globalAlpha = 0.9;
  ctx.fillStyle = palette.background;
  ctx.fillRect(x0, y0, w, h);
  ctx.globalAlpha = 1;
  ctx.strokeStyle = palette.gridMajor;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.rect(x0 + 0.5, y0 + 0.5, w - 1, h - 1);
  ctx.stroke();
  list.forEach((e, i) => {
    const cy = y0 + 5 + rowH * i + rowH / 2;
    const sx = x0 + 18;
    if (e.role) {
      traceHandleShape(ctx, e.role, sx, cy, 5);
      ctx.fillStyle = roleColor(palette, e.role);
      ctx.fill();
    } else if (e.line) {
      ctx.strokeStyle = e.line.color;
      ctx.lineWidth = e.line.width;
      ctx.setLineDash(e.line.dash);
      ctx.beginPath();
      ctx.moveTo(sx - 10, cy);
      ctx.lineTo(sx + 10, cy);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    drawLabel(ctx, e.text, x0 + 34, cy, { color: palette.text, halo: palette.background, font, baseline: "middle" });
  });
  ctx.restore();
}
