/** Zoom per CSS px of wheel delta: exp(−deltaY × this). A 100 px mouse notch zooms ≈ 14 %. */
export const WHEEL_ZOOM_RATE = 0.0015;

/** The largest zoom factor (and smallest, its reciprocal) one wheel event may produce. */
export const WHEEL_ZOOM_MAX = 2;

/**
 * CSS px per `WheelEvent.deltaMode` unit: pixel, line, page. Firefox reports lines for mouse
 * wheels; the line and page sizes are conventional guesses (cf. d3-zoom's wheel delta).
 */
const DELTA_PX: Record<0 | 1 | 2, number> = { 0: 1, 1: 20, 2: 400 };

/**
 * The zoom factor (> 1 zooms in) for one wheel event: exp(−deltaY·rate) with deltaY in px,
 * clamped to [1/WHEEL_ZOOM_MAX, WHEEL_ZOOM_MAX]. Scrolling down (deltaY > 0) zooms out.
 * `ctrlKey`: a trackpad pinch arrives as a wheel with Ctrl and small deltas, so it is sped
 * up ×10 (as d3-zoom does). A non-finite delta gives 1.
 */
export function wheelZoomFactor(deltaY: number, deltaMode: 0 | 1 | 2, ctrlKey = false): number {
  if (!Number.isFinite(deltaY)) return 1;
  const px = deltaY * (DELTA_PX[deltaMode] ?? 1) * (ctrlKey ? 10 : 1);
  const lnMax = Math.log(WHEEL_ZOOM_MAX);
  const e = Math.max(-lnMax, Math.min(lnMax, -px * WHEEL_ZOOM_RATE));
  return Math.exp(e);
}

/**
 * Whether a wheel event zooms the view (and should be preventDefault-ed): only with Ctrl or ⌘
 * held (a trackpad pinch arrives with Ctrl), as map embeds do; a plain wheel scrolls the page.
 */
export function shouldZoom(ctrlKey: boolean, metaKey = false): boolean {
  return ctrlKey || metaKey;
}
