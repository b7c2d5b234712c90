import type { Vec2 } from "../core/index";
import type { ViewState } from "../model/state";

/**
 * A mapping between world coordinates (y up) and CSS pixels (y down) for a canvas of
 * `width` × `height` CSS px, with equal scale on both axes. Device pixels = CSS px × dpr.
 */
export interface Viewport {
  readonly width: number;
  readonly height: number;
  readonly dpr: number;
  /** CSS px per world unit (same on both axes). */
  readonly scale: number;
  /** CSS px position of the world origin. */
  readonly originX: number;
  readonly originY: number;
}

/** Fits `view` into a width × height CSS px canvas, centred, equal scale; degenerate views are widened. */
export function viewportFromView(view: ViewState, width: number, height: number, dpr = 1): Viewport {
  const w = Math.max(1, width);
  const h = Math.max(1, height);
  const spanX = Math.max(view.xmax - view.xmin, 1e-9);
  const spanY = Math.max(view.ymax - view.ymin, 1e-9);
  const scale = Math.min(w / spanX, h / spanY);
  const cx = (view.xmin + view.xmax) / 2;
  const cy = (view.ymin + view.ymax) / 2;
  return { width: w, height: h, dpr, scale, originX: w / 2 - cx * scale, originY: h / 2 + cy * scale };
}

/** World point → CSS px (y down). */
export function toScreen(vp: Viewport, p: Vec2): Vec2 {
  return [vp.originX + p[0] * vp.scale, vp.originY - p[1] * vp.scale];
}

/** CSS px → world point (y up). */
export function toWorld(vp: Viewport, s: Vec2): Vec2 {
  return [(s[0] - vp.originX) / vp.scale, (vp.originY - s[1]) / vp.scale];
}

/** The world rectangle actually visible in the viewport (at least the view it was made from). */
export function visibleView(vp: Viewport): ViewState {
  const [xmin, ymax] = toWorld(vp, [0, 0]);
  const [xmax, ymin] = toWorld(vp, [vp.width, vp.height]);
  return { xmin, xmax, ymin, ymax };
}

/** The view moved so that content follows a pointer moved by (dx, dy) CSS px. */
export function panView(vp: Viewport, dx: number, dy: number): ViewState {
  const v = visibleView(vp);
  const wx = dx / vp.scale;
  const wy = dy / vp.scale;
  return { xmin: v.xmin - wx, xmax: v.xmax - wx, ymin: v.ymin + wy, ymax: v.ymax + wy };
}

/** The view zoomed by `factor` (> 1 zooms in) keeping the world point under `anchor` (CSS px) fixed. */
export function zoomView(vp: Viewport, factor: number, anchor: Vec2): ViewState {
  const v = visibleView(vp);
  const [ax, ay] = toWorld(vp, anchor);
  const f = 1 / factor;
  return {
    xmin: ax + (v.xmin - ax) * f,
    xmax: ax + (v.xmax - ax) * f,
    ymin: ay + (v.ymin - ay) * f,
    ymax: ay + (v.ymax - ay) * f,
  };
}

/** A canvas size as a cache key: "width×height@dpr" (CSS px, device pixel ratio). */
export function sizeKey(width: number, height: number, dpr: number): string {
  return `${width}x${height}@${dpr}`;
}

/** Everything a viewport maps by, as one cache key (size, dpr, scale, origin): equal keys draw alike. */
export function viewportKey(vp: Viewport): string {
  return `${sizeKey(vp.width, vp.height, vp.dpr)}:${vp.scale}:${vp.originX}:${vp.originY}`;
}
