/**
 * Bounds that keep every state drawable: coordinates, vectors and knot times are finite and at
 * most `MAX_COORD` in magnitude, so sums, products with h and h² and canvas transforms stay finite.
 */
export const MAX_COORD = 1e9;

/** The view rectangle's coordinates are at most this in magnitude (a chain's curve may reach past MAX_COORD). */
export const MAX_VIEW = 1e12;

/** Most knots a chain may hold (999 segments); longer arrays are rejected before they are read. */
export const MAX_KNOTS = 1000;

/** Smallest width or height of a fitted view, in world units. */
export const MIN_VIEW_SPAN = 1e-6;

/**
 * Smallest drawable width or height of a view relative to its distance from the origin: a span
 * below REL_VIEW_SPAN × max(|min|, |max|) leaves too few doubles per pixel to draw (see clampView).
 */
export const REL_VIEW_SPAN = 1e-9;

/** Smallest drawable width or height of any view, in world units (the viewport's own floor). */
export const MIN_DRAWN_SPAN = 1e-9;

/** Fraction of the content's larger span added on every side by fitView. */
export const VIEW_MARGIN = 0.08;

/** Shortest and longest playback duration, in seconds; the default. */
export const MIN_DURATION = 0.5;
export const MAX_DURATION = 120;
export const DEFAULT_DURATION = 4;

/** Most obstacles a state may hold. */
export const MAX_OBSTACLES = 100;

/** Largest speed or acceleration limit (larger limits could never be reached by drawable data). */
export const MAX_LIMIT = 1e12;

/** Shortest exercise-3 interval t1 − t0 (so v/h and a/h² stay finite for any stored data). */
export const MIN_INTERVAL = 1e-9;
