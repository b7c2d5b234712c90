import { knotsFromHandles } from "../core/index";
import { parseHandlesAttr } from "../model/attributes";
import { encodeHash } from "../model/hash";
import { handleIds, handlePosition } from "../model/handles";
import { serializeState } from "../model/parse-state";
import type { AppState } from "../model/state";

/** The single-file element module an instructor puts next to the course page. */
export const MODULE_FILE = "quintic-hermite-applet.js";

/** Height of an embedded iframe in CSS px when it can't be measured; the height message then sizes it exactly. */
export const IFRAME_HEIGHT = 640;

/** The iframe snippet's `id`: the README's resize script finds the frame by it. */
export const IFRAME_ID = "qh-frame";

/** How the iframe snippet frames the applet: its height in CSS px and the `controls` the frame's URL asks for. */
export interface IframeOptions {
  /** The frame's height attribute (CSS px; rounded up, at least 1); default IFRAME_HEIGHT. */
  height?: number;
  /** `full` (the default: not in the URL), `minimal` or `none`. */
  controls?: "full" | "minimal" | "none";
}

/** An HTML attribute value quoted and escaped (single quotes when the value holds double quotes). */
export function quoteAttr(value: string): string {
  const amp = value.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
  if (amp.includes('"') && !amp.includes("'")) return `'${amp}'`;
  return `"${amp.replace(/"/g, "&quot;")}"`;
}

/** The `handles` attribute text for a segment: q0..q5 as "x,y" pairs (shortest round-trip numbers). */
export function handlesAttr(state: AppState): string {
  return handleIds(state)
    .slice(0, 6)
    .map((id) => handlePosition(state, id).map((x) => String(x + 0)).join(","))
    .join(" ");
}

/** The `basis` attribute text, or null when all six functions show (the default). */
export function basisAttr(state: AppState): string | null {
  const on = state.basis.quintic.flatMap((shown, i) => (shown ? [String(i)] : []));
  if (on.length === 6) return null;
  return on.length === 0 ? "none" : on.join(" ");
}

/**
 * Whether the short attributes (handles or knots, basis, cubic) carry `s` (serialized): no
 * hidden chain, obstacles, limits, figure 7, six points, interval or scaled weights, and handles that read back (large sums
 * p + v past ±MAX_COORD don't) to within 1e-9. They frame the curve, not `s.view`.
 */
export function isPlainCurve(s: AppState): boolean {
  if (s.chain || s.obstacles.length || s.limits.speed !== null || s.limits.acceleration !== null || s.figure7 || s.sixPoints) return false;
  if (s.interval[0] !== 0 || s.interval[1] !== 1 || s.basis.scaled) return false;
  if (s.mode !== "segment") return true;
  const q = parseHandlesAttr(handlesAttr(s));
  if (!q.ok) return false;
  const back = knotsFromHandles(q.value);
  return back.every((k, i) => (["p", "v", "a"] as const).every((f) => k[f].every((x, j) => Math.abs(x - s.knots[i][f][j]) <= 1e-9)));
}

/**
 * The element attributes that reproduce `state`: for a plain curve (isPlainCurve) `handles` in
 * segment mode or `knots` (JSON) in piecewise mode, plus `basis` and `cubic` when not the
 * defaults; else `state`, the whole state as JSON (view, obstacles, limits, figure 7, interval, …).
 */
export function elementAttributes(state: AppState): [name: string, value: string][] {
  const s = serializeState(state);
  if (!isPlainCurve(s)) return [["state", JSON.stringify(s)]];
  const attrs: [string, string][] =
    s.mode === "segment" ? [["handles", handlesAttr(s)]] : [["knots", JSON.stringify(s.knots)]];
  const basis = basisAttr(s);
  if (basis !== null) attrs.push(["basis", basis]);
  if (s.basis.cubic) attrs.push(["cubic", ""]);
  return attrs;
}

/** The copy-paste element snippet: the module script tag and the configured element tag. */
export function elementSnippet(state: AppState, moduleSrc: string = MODULE_FILE): string {
  const attrs = elementAttributes(state)
    .map(([name, value]) => (value === "" ? ` ${name}` : ` ${name}=${quoteAttr(value)}`))
    .join("");
  return `<script type="module" src=${quoteAttr(moduleSrc)}></script>\n<quintic-hermite-applet${attrs}></quintic-hermite-applet>`;
}

/** The standalone page's URL for `state` in embed mode: `?embed` (no page chrome), `&controls=…` unless full, and the state hash. */
export function embedUrl(pageUrl: string, state: AppState, controls: IframeOptions["controls"] = "full"): string {
  const url = new URL(pageUrl);
  url.search = controls === "full" ? "?embed" : `?embed&controls=${controls}`;
  url.hash = encodeHash(state);
  return url.href;
}

/** The page's URL that reopens `state` (the hash replaced, the query kept). */
export function shareUrl(pageUrl: string, state: AppState): string {
  const url = new URL(pageUrl);
  url.hash = encodeHash(state);
  return url.href;
}

/** The copy-paste iframe snippet for `state`: `id="qh-frame"` (see IFRAME_ID), the embed URL, full width, the given height. */
export function iframeSnippet(pageUrl: string, state: AppState, options: IframeOptions = {}): string {
  const src = quoteAttr(embedUrl(pageUrl, state, options.controls));
  const height = Number.isFinite(options.height) ? Math.max(1, Math.ceil(options.height!)) : IFRAME_HEIGHT;
  return `<iframe id="${IFRAME_ID}" src=${src} title="Quintic Hermite applet" width="100%" height="${height}" loading="lazy"></iframe>`;
}
