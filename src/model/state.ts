import type { Knot } from "../core/index";

/** Which curve the applet edits: one quintic segment (q0..q5) or a C² chain of segments. */
export type Mode = "segment" | "piecewise";

/** What the basis-function panel and the comparison overlay show. Toggling changes only display. */
export interface BasisState {
  /** The whole basis panel is shown. */
  visible: boolean;
  /** H0..H5 each shown (six booleans, the notes' order p0, v0, a0, a1, v1, p1). */
  quintic: boolean[];
  /** Overlay the cubic Hermite basis (H0³..H3³) and the cubic curve (same p, v) for comparison. */
  cubic: boolean;
}

/** The world rectangle to show; the canvas fits it with equal scale on both axes, centred. */
export interface ViewState {
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}

/**
 * The applet's whole state as plain JSON (version 1). Everything on screen derives from it.
 * - segment mode: `knots` holds exactly two knots, at t = 0 and t = 1.
 * - piecewise mode: `knots` holds two or more knots with t strictly increasing.
 * `chain` keeps the piecewise chain while in segment mode, so switching modes loses nothing:
 * on switching back, its first segment is replaced by the (edited) segment.
 */
export interface AppState {
  version: 1;
  mode: Mode;
  knots: Knot[];
  chain: Knot[] | null;
  basis: BasisState;
  view: ViewState;
  /** The t cursor (global t), within [knots[0].t, knots[last].t]. */
  t: number;
  /** Piecewise mode: show the |c′|, |c″|, |c‴| plots along the chain. */
  motion: boolean;
}

/** Identifies one draggable handle: knot index and which of its three handles. */
export interface HandleId {
  knot: number;
  kind: "p" | "v" | "a";
}
