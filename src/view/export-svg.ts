import { curvatureComb, parabolaAt, QuinticSpline, sampleTimes, type Vec2 } from "../core/index";
import type { AppState } from "../model/state";
import { lightPalette, type Palette } from "./palette";

/** Options of exportSvg. */
export interface SvgOptions {
  /** Draw the grid and axes (default true). */
  grid?: boolean;
  /** Draw handle labels (default true). */
  labels?: boolean;
  /** Document title (default "Quintic Hermite curve"). */
  title?: string;
  /** Colours (default lightPalette). */
  palette?: Readonly<Palette>;
}

/** Screen coordinates are clamped to this magnitude (px) so that far-away data stay drawable. */
const MAX_PX = 1e7;

/** A number for SVG: finite (non-finite → 0), clamped to ±MAX_PX, at most 2 decimals, no exponent, no "-0". */
export function svgNumber(x: number): string {
  if (!Number.isFinite(x)) return "0";
  const c = Math.max(-MAX_PX, Math.min(MAX_PX, x));
  const r = Math.round(c * 100) / 100;
  return r === 0 ? "0" : String(r);
}

/** Text escaped for SVG/XML content and attribute values: & < > " '. */
export function escapeXml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => (c === "&" ? "&amp;" : c === "<" ? "&lt;" : c === ">" ? "&gt;" : c === '"' ? "&quot;" : "&#39;"));
}

/** A "nice" grid step (1, 2 or 5 × 10^k) giving about 10 lines over `span`. */
function gridStep(span: number): number {
  const raw = span / 10;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

/**
 * The drawing as a standalone SVG document (UTF-8 text, `<svg xmlns=…>` root, width × height px,
 * clamped to 1..10000; non-finite sizes give 800 × 600). The world `state.view` is fitted with equal
 * scale on both axes, centred, y up — as on the canvas. Content, back to front: background; grid
 * and axes (option `grid`); obstacles; figure 7's paths and its parabola at state.t; the curve as
 * one path (per segment max(8, min(200, ⌈4000 / segments⌉)) samples); the curvature comb if
 * `state.comb`; exercise 1's six points; handle arrows (v, a) with heads; handles as circle (p),
 * square (v), triangle (a) in their role colours; labels (q0..q5 in segment mode, p0/v0/a0… in
 * piecewise mode; option `labels`); the cursor point c(state.t). Built by string concatenation:
 * every number goes through `svgNumber` (finite, ±1e7 px), every text through `escapeXml`.
 * `spline` must be `new QuinticSpline(state.knots)`.
 */
export function exportSvg(state: AppState, spline: QuinticSpline, width: number, height: number, options: SvgOptions = {}): string {
  const W = Number.isFinite(width) ? Math.max(1, Math.min(10000, Math.round(width))) : 800;
  const H = Number.isFinite(height) ? Math.max(1, Math.min(10000, Math.round(height))) : 600;
  const pal = options.palette ?? lightPalette;
  const v = state.view;
  const vw = v.xmax - v.xmin, vh = v.ymax - v.ymin;
  const k = Math.min(W / vw, H / vh);
  const ox = (W - k * vw) / 2, oy = (H - k * vh) / 2;
  const X = (x: number): number => ox + (x - v.xmin) * k;
  const Y = (y: number): number => H - (oy + (y - v.ymin) * k);
  const n = svgNumber;
  const out: string[] = [];
  const title = options.title ?? "Quintic Hermite curve";
  out.push('<?xml version="1.0" encoding="UTF-8"?>\n');
  out.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="system-ui, sans-serif">\n`);
  out.push(`<title>${escapeXml(title)}</title>\n`);
  out.push(`<rect x="0" y="0" width="${W}" height="${H}" fill="${escapeXml(pal.background)}"/>\n`);

  if (options.grid ?? true) {
    const step = gridStep(Math.max(vw, vh));
    const lines: string[] = [];
    if (Number.isFinite(step) && step > 0) {
      const x0 = Math.ceil(v.xmin / step), x1 = Math.floor(v.xmax / step);
      const y0 = Math.ceil(v.ymin / step), y1 = Math.floor(v.ymax / step);
      if (x1 - x0 <= 200 && y1 - y0 <= 200) {
        for (let i = x0; i <= x1; i++) lines.push(`M${n(X(i * step))} 0V${H}`);
        for (let j = y0; j <= y1; j++) lines.push(`M0 ${n(Y(j * step))}H${W}`);
      }
    }
    if (lines.length > 0) out.push(`<path d="${lines.join("")}" stroke="${escapeXml(pal.grid)}" stroke-width="1" fill="none"/>\n`);
    const axes: string[] = [];
    if (v.xmin <= 0 && 0 <= v.xmax) axes.push(`M${n(X(0))} 0V${H}`);
    if (v.ymin <= 0 && 0 <= v.ymax) axes.push(`M0 ${n(Y(0))}H${W}`);
    if (axes.length > 0) out.push(`<path d="${axes.join("")}" stroke="${escapeXml(pal.axis)}" stroke-width="1" fill="none"/>\n`);
  }

  for (const o of state.obstacles) {
    out.push(
      `<rect x="${n(X(o.xmin))}" y="${n(Y(o.ymax))}" width="${n((o.xmax - o.xmin) * k)}" height="${n((o.ymax - o.ymin) * k)}" fill="${escapeXml(pal.warning)}" fill-opacity="0.18" stroke="${escapeXml(pal.warning)}" stroke-width="1.5"/>\n`,
    );
  }

  const polyline = (pts: ArrayLike<number>): string => {
    const parts: string[] = [];
    for (let i = 0; 2 * i + 1 < pts.length; i++) parts.push(`${i === 0 ? "M" : "L"}${n(X(pts[2 * i]))} ${n(Y(pts[2 * i + 1]))}`);
    return parts.join("");
  };

  if (state.figure7 !== null) {
    try {
      const paths = state.figure7.paths.map((p) => new QuinticSpline(p));
      for (const p of paths) {
        const ts = sampleTimes(p, 100);
        out.push(`<path d="${polyline(p.sample(ts, new Float64Array(2 * ts.length)))}" stroke="${escapeXml(pal.cubic)}" stroke-width="1.5" stroke-dasharray="5 4" fill="none"/>\n`);
      }
      const tt = Math.min(1, Math.max(0, state.t));
      out.push(`<path d="${polyline(parabolaAt(paths, tt, 101))}" stroke="${escapeXml(pal.cursor)}" stroke-width="2.5" fill="none"/>\n`);
    } catch {
      // a figure 7 the core refuses is not drawn
    }
  }

  const per = Math.max(8, Math.min(200, Math.ceil(4000 / spline.segmentCount)));
  const ts = sampleTimes(spline, per);
  const curve = spline.sample(ts, new Float64Array(2 * ts.length));
  out.push(`<path d="${polyline(curve)}" stroke="${escapeXml(pal.curve)}" stroke-width="2.5" stroke-linejoin="round" fill="none"/>\n`);

  if (state.comb) {
    const unit = curvatureComb(spline, Math.min(per, 64), 1);
    let longest = 0;
    for (let i = 0; i < unit.length; i += 4) longest = Math.max(longest, Math.hypot(unit[i + 2] - unit[i], unit[i + 3] - unit[i + 1]));
    if (longest > 0 && Number.isFinite(longest)) {
      const teeth = curvatureComb(spline, Math.min(per, 64), (0.15 * Math.max(vw, vh)) / longest);
      const d: string[] = [];
      const tips: number[] = [];
      for (let i = 0; i < teeth.length; i += 4) {
        d.push(`M${n(X(teeth[i]))} ${n(Y(teeth[i + 1]))}L${n(X(teeth[i + 2]))} ${n(Y(teeth[i + 3]))}`);
        tips.push(teeth[i + 2], teeth[i + 3]);
      }
      out.push(`<path d="${d.join("")}${polyline(tips)}" stroke="${escapeXml(pal.focus)}" stroke-width="1" fill="none"/>\n`);
    }
  }

  if (state.sixPoints !== null) {
    for (const p of state.sixPoints.points) {
      out.push(`<circle cx="${n(X(p[0]))}" cy="${n(Y(p[1]))}" r="4" fill="none" stroke="${escapeXml(pal.text)}" stroke-width="1.5"/>\n`);
    }
  }

  const arrow = (from: Vec2, to: Vec2, color: string): void => {
    const ax = X(from[0]), ay = Y(from[1]), bx = X(to[0]), by = Y(to[1]);
    const len = Math.hypot(bx - ax, by - ay);
    out.push(`<line x1="${n(ax)}" y1="${n(ay)}" x2="${n(bx)}" y2="${n(by)}" stroke="${escapeXml(color)}" stroke-width="2"/>\n`);
    if (!(len > 1) || !Number.isFinite(len)) return;
    const ux = (bx - ax) / len, uy = (by - ay) / len, s = 9;
    const pts = [
      [bx, by],
      [bx - s * ux - 0.5 * s * uy, by - s * uy + 0.5 * s * ux],
      [bx - s * ux + 0.5 * s * uy, by - s * uy - 0.5 * s * ux],
    ];
    out.push(`<polygon points="${pts.map((p) => `${n(p[0])},${n(p[1])}`).join(" ")}" fill="${escapeXml(color)}"/>\n`);
  };
  const segment = state.mode === "segment";
  const handles: { kind: "p" | "v" | "a"; at: Vec2; label: string }[] = [];
  state.knots.forEach((kn, i) => {
    const pv: Vec2 = [kn.p[0] + kn.v[0], kn.p[1] + kn.v[1]];
    const pa: Vec2 = [kn.p[0] + kn.a[0], kn.p[1] + kn.a[1]];
    arrow(kn.p, pv, pal.velocity);
    arrow(kn.p, pa, pal.acceleration);
    handles.push({ kind: "p", at: kn.p, label: segment ? `q${3 * i}` : `p${i}` });
    handles.push({ kind: "v", at: pv, label: segment ? `q${3 * i + 1}` : `v${i}` });
    handles.push({ kind: "a", at: pa, label: segment ? `q${3 * i + 2}` : `a${i}` });
  });
  const r = 7;
  for (const h of handles) {
    const x = X(h.at[0]), y = Y(h.at[1]);
    const stroke = `stroke="${escapeXml(pal.background)}" stroke-width="2"`;
    if (h.kind === "p") {
      out.push(`<circle cx="${n(x)}" cy="${n(y)}" r="${r}" fill="${escapeXml(pal.position)}" ${stroke}/>\n`);
    } else if (h.kind === "v") {
      const s = 0.9 * r;
      out.push(`<rect x="${n(x - s)}" y="${n(y - s)}" width="${n(2 * s)}" height="${n(2 * s)}" fill="${escapeXml(pal.velocity)}" ${stroke}/>\n`);
    } else {
      const s = 1.25 * r;
      out.push(
        `<polygon points="${n(x)},${n(y - s)} ${n(x + 0.866 * s)},${n(y + 0.5 * s)} ${n(x - 0.866 * s)},${n(y + 0.5 * s)}" fill="${escapeXml(pal.acceleration)}" ${stroke}/>\n`,
      );
    }
  }
  if (options.labels ?? true) {
    for (const h of handles) {
      out.push(
        `<text x="${n(X(h.at[0]) + 10)}" y="${n(Y(h.at[1]) - 10)}" font-size="12.5" font-weight="600" fill="${escapeXml(pal.text)}">${escapeXml(h.label)}</text>\n`,
      );
    }
  }
  const c = spline.point(Math.min(spline.end, Math.max(spline.start, state.t)));
  out.push(`<circle cx="${n(X(c[0]))}" cy="${n(Y(c[1]))}" r="5" fill="${escapeXml(pal.cursor)}" stroke="${escapeXml(pal.background)}" stroke-width="1.5"/>\n`);
  out.push("</svg>\n");
  return out.join("");
}
