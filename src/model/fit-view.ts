import { QuinticSpline, type Knot } from "../core/index";
import { MAX_VIEW, MIN_VIEW_SPAN, REL_VIEW_SPAN, VIEW_MARGIN } from "./limits";
import type { AppState, ViewState } from "./state";

/**
 * The bounding box of the curve through `knots`, its positions, the extra `points`, and (with
 * `handles`) every vector handle p + v, p + a. Non-finite values are skipped; nothing finite
 * gives [−1, 1]².
 */
function contentBounds(knots: readonly Knot[], handles = true, points: readonly (readonly [number, number])[] = []): ViewState {
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  const include = (x: number, y: number): void => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    xmin = Math.min(xmin, x); xmax = Math.max(xmax, x);
    ymin = Math.min(ymin, y); ymax = Math.max(ymax, y);
  };
  for (const [x, y] of points) include(x, y);
  for (const k of knots) {
    include(k.p[0], k.p[1]);
    if (!handles) continue;
    include(k.p[0] + k.v[0], k.p[1] + k.v[1]);
    include(k.p[0] + k.a[0], k.p[1] + k.a[1]);
  }
  try {
    const b = new QuinticSpline(knots).bounds();
    include(b.xmin, b.ymin);
    include(b.xmax, b.ymax);
  } catch {
    // A spline the core refuses still has positions (and handles) to frame.
  }
  if (xmin > xmax) return { xmin: -1, xmax: 1, ymin: -1, ymax: 1 };
  return { xmin, xmax, ymin, ymax };
}

/** The centre of [lo, hi], clamped so that a view of span ≤ MAX_VIEW around it stays within ±MAX_VIEW. */
function centreOf(lo: number, hi: number): number {
  return Math.max(-MAX_VIEW / 2, Math.min(MAX_VIEW / 2, lo / 2 + hi / 2));
}

/** Smallest span around `centre` whose ends are distinct doubles with room to spare. */
function minSpan(centre: number): number {
  return Math.max(MIN_VIEW_SPAN, Math.abs(centre) * REL_VIEW_SPAN);
}

/**
 * A view framing the curve and every handle with a margin of VIEW_MARGIN × the larger span on
 * each side. With `aspect` (canvas width / height, finite and > 0) the shorter side is widened so
 * the view has that aspect. Never degenerate (span ≥ MIN_VIEW_SPAN, relative to the centre's
 * magnitude too) and always finite within ±MAX_VIEW, so extreme data give a view, not NaN.
 */
export function fittedView(knots: readonly Knot[], aspect?: number): ViewState {
  return viewAround(contentBounds(knots), aspect);
}

/**
 * A view framing the curve through `knots` and the given points, but not the handles: for data
 * whose handles lie far from the curve (exercise 1's accelerations run to hundreds), where
 * framing them would shrink the curve to a dot. Same margins and guarantees as fittedView.
 */
export function curveView(knots: readonly Knot[], points: readonly (readonly [number, number])[], aspect?: number): ViewState {
  return viewAround(contentBounds(knots, false, points), aspect);
}

/** The view around bounds `b` with the margin, aspect and clamping rules of fittedView. */
function viewAround(b: ViewState, aspect?: number): ViewState {
  const cx = centreOf(b.xmin, b.xmax);
  const cy = centreOf(b.ymin, b.ymax);
  const margin = VIEW_MARGIN * Math.max(b.xmax - b.xmin, b.ymax - b.ymin);
  let spanX = Math.max(minSpan(cx), b.xmax - b.xmin + 2 * margin);
  let spanY = Math.max(minSpan(cy), b.ymax - b.ymin + 2 * margin);
  if (aspect !== undefined && Number.isFinite(aspect) && aspect > 0) {
    if (spanX / spanY < aspect) spanX = spanY * aspect;
    else spanY = spanX / aspect;
  }
  // Only extreme data (or aspects) reach these clamps; the aspect then gives way.
  spanX = Math.min(MAX_VIEW, Math.max(minSpan(cx), spanX));
  spanY = Math.min(MAX_VIEW, Math.max(minSpan(cy), spanY));
  return { xmin: cx - spanX / 2, xmax: cx + spanX / 2, ymin: cy - spanY / 2, ymax: cy + spanY / 2 };
}

/**
 * The state with its view fitted to the curve and handles (see fittedView) and the extra
 * `points`; with figure 7 in segment mode, to the other control points' paths and handles too.
 */
export function fitView(state: AppState, aspect?: number, points: readonly (readonly [number, number])[] = []): AppState {
  const curves = state.figure7 !== null && state.mode === "segment" ? [state.knots, ...state.figure7.paths] : [state.knots];
  const all = curves.map((knots, i) => contentBounds(knots, true, i === 0 ? points : []));
  const b = all.reduce((u, v) => ({ xmin: Math.min(u.xmin, v.xmin), xmax: Math.max(u.xmax, v.xmax), ymin: Math.min(u.ymin, v.ymin), ymax: Math.max(u.ymax, v.ymax) }));
  return { ...state, view: viewAround(b, aspect) };
}

/**
 * `view` grown just enough to hold the curve through `knots` and its handles with fittedView's
 * margin (Add segment: the new segment comes into view); `view` itself when they already fit.
 */
export function viewIncluding(view: ViewState, knots: readonly Knot[]): ViewState {
  const b = fittedView(knots);
  if (b.xmin >= view.xmin && b.xmax <= view.xmax && b.ymin >= view.ymin && b.ymax <= view.ymax) return view;
  return { xmin: Math.min(view.xmin, b.xmin), xmax: Math.max(view.xmax, b.xmax), ymin: Math.min(view.ymin, b.ymin), ymax: Math.max(view.ymax, b.ymax) };
}

/**
 * `view` shifted so that point `p` is inside `visible` (the rectangle on screen) by at least 5 %
 * of its size — an arrow key walking a handle off the canvas makes the view follow; `view`
 * itself when `p` is already well inside, or not finite.
 */
export function viewFollowing(view: ViewState, visible: ViewState, p: readonly [number, number]): ViewState {
  const shift = (x: number, lo: number, hi: number): number => {
    const m = (hi - lo) / 20;
    return !Number.isFinite(x) ? 0 : x < lo + m ? x - lo - m : x > hi - m ? x - hi + m : 0;
  };
  const dx = shift(p[0], visible.xmin, visible.xmax);
  const dy = shift(p[1], visible.ymin, visible.ymax);
  if (dx === 0 && dy === 0) return view;
  const [cx, cy] = [Math.max(-MAX_VIEW - view.xmin, Math.min(MAX_VIEW - view.xmax, dx)), Math.max(-MAX_VIEW - view.ymin, Math.min(MAX_VIEW - view.ymax, dy))];
  return { xmin: view.xmin + cx, xmax: view.xmax + cx, ymin: view.ymin + cy, ymax: view.ymax + cy };
}

/**
 * fitView (of the curve, handles and extra `points`) for a canvas of `width` × `height` CSS px
 * that also keeps `pad` px free on every side (room for the handles' labels): fitted to the inner
 * box, then grown by the pad at that scale. Extreme data that leave no room fall back to the plain fit.
 */
export function fitViewPadded(state: AppState, width: number, height: number, pad: number, points: readonly (readonly [number, number])[] = []): AppState {
  const p = Math.min(pad, width / 4, height / 4);
  const v = fitView(state, (width - 2 * p) / (height - 2 * p), points).view;
  const k = (v.xmax - v.xmin) / (width - 2 * p);
  const [cx, cy, w, h] = [(v.xmin + v.xmax) / 2, (v.ymin + v.ymax) / 2, (k * width) / 2, (k * height) / 2];
  if (!(k > 0 && 2 * Math.max(w, h) <= MAX_VIEW && Math.abs(cx) + w <= MAX_VIEW && Math.abs(cy) + h <= MAX_VIEW)) return fitView(state, width / height, points);
  return { ...state, view: { xmin: cx - w, xmax: cx + w, ymin: cy - h, ymax: cy + h } };
}
