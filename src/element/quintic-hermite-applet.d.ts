// Typings for <quintic-hermite-applet> (dist/quintic-hermite-applet.d.ts, next to the module).
// Self-contained: copy both files into a project and `import "./quintic-hermite-applet.js"`.

/** A point or vector [x, y]. */
export type QuinticHermiteVec2 = readonly [x: number, y: number];

/** One knot of the curve: time t, position p, velocity v, acceleration a; optionally the jerk j (the septic comparison's, absent = [0, 0]). */
export interface QuinticHermiteKnot {
  t: number;
  p: QuinticHermiteVec2;
  v: QuinticHermiteVec2;
  a: QuinticHermiteVec2;
  j?: QuinticHermiteVec2;
  /** Not read by the applet (the degree-9 core's snap); never in getState. */
  s?: QuinticHermiteVec2;
}

/** The applet's whole state as plain JSON (version 1); what getState returns and setState takes. */
export interface QuinticHermiteState {
  version: 1;
  /** One segment (q0..q5, knots at t = 0 and 1) or a C² chain of segments. */
  mode: "segment" | "piecewise";
  /** Segment mode: exactly two knots at t = 0, 1. Piecewise: two or more, t strictly increasing. */
  knots: QuinticHermiteKnot[];
  /** The chain kept while editing one segment of it (segment mode), else null. */
  chain: QuinticHermiteKnot[] | null;
  /**
   * Basis panel shown; H0..H5 each shown (the notes' order p0, v0, a0, a1, v1, p1); cubic overlay;
   * scaled: with an interval ≠ [0, 1], plot the weights in t (h·H1, h²·H2, …); derivative: the plot
   * shows H (0), H′ (1) or H″ (2); septic: the degree-7 (C³) comparison overlay. scaled, derivative
   * and septic are optional in setState.
   */
  basis: { visible: boolean; quintic: boolean[]; cubic: boolean; scaled: boolean; derivative: 0 | 1 | 2; septic: boolean };
  /** The world rectangle shown (equal scale on both axes, centred). */
  view: { xmin: number; xmax: number; ymin: number; ymax: number };
  /** The t cursor, within [knots[0].t, knots[last].t]. */
  t: number;
  /** Piecewise mode: show the |c′|, |c″|, |c‴| plots. */
  motion: boolean;
  /** Play: seconds for t to run from start to end; loop or stop at the end. */
  play: { duration: number; loop: boolean };
  /** Show the curvature comb on the curve. */
  comb: boolean;
  /** Draw c′(t) and c″(t) as arrows at the cursor (optional in setState). */
  arrows: boolean;
  /**
   * Figure 7: three quintic paths (t = 0 → 1) whose points control a moving parabola, or null.
   * In segment mode paths[1] is the curve itself (it follows q0..q5); paths[0] and paths[2] have
   * handles of their own, named "p0(0)", "p0′(0)", "p0″(0)", … "p2″(1)".
   */
  figure7: { paths: [QuinticHermiteKnot, QuinticHermiteKnot][] } | null;
  /** Exercise 1: six points and their times, or null. */
  sixPoints: { points: QuinticHermiteVec2[]; times: number[] } | null;
  /** Exercise 3: the time interval [t0, t1] the segment is read on (knots stay at 0 and 1). */
  interval: [number, number];
  /** Optional maximum speed and acceleration (null: none). */
  limits: { speed: number | null; acceleration: number | null };
  /** Rectangular obstacles in world units. */
  obstacles: { xmin: number; ymin: number; xmax: number; ymax: number }[];
}

/** Events: `input` while a handle moves, `change` when an edit ends; detail is the new state. */
export interface QuinticHermiteAppletEventMap extends HTMLElementEventMap {
  input: CustomEvent<QuinticHermiteState>;
  change: CustomEvent<QuinticHermiteState>;
}

/**
 * <quintic-hermite-applet>. Attributes (all optional, live): handles, knots, mode, basis, cubic,
 * septic, readonly, locked, controls, view, theme, state (a whole state as getState gives it, JSON). A bad attribute value shows a message inside the
 * element (role="alert") and the value is ignored: the applet stays as it was.
 */
export declare class QuinticHermiteApplet extends HTMLElement {
  /** The attributes the element reads. */
  static readonly observedAttributes: string[];
  /** A deep copy of the current state. */
  getState(): QuinticHermiteState;
  /** Replaces the state; throws an Error naming the bad field and changes nothing when invalid. */
  setState(state: QuinticHermiteState | unknown, options?: { history?: "push" | "reset" }): void;
  /** Re-frames the view on the curve and all handles. */
  fit(): void;
  /** Undoes the last edit, if any. */
  undo(): void;
  /** Redoes the last undone edit, if any. */
  redo(): void;
  /** Draws a pending frame now (for screenshots and tests); returns the frames drawn so far. */
  flush(): number;
  addEventListener<K extends keyof QuinticHermiteAppletEventMap>(
    type: K,
    listener: (this: QuinticHermiteApplet, ev: QuinticHermiteAppletEventMap[K]) => unknown,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof QuinticHermiteAppletEventMap>(
    type: K,
    listener: (this: QuinticHermiteApplet, ev: QuinticHermiteAppletEventMap[K]) => unknown,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

/** Defines the element under `name` (default "quintic-hermite-applet") unless already defined. */
export declare function defineQuinticHermiteApplet(name?: string): void;

declare global {
  interface HTMLElementTagNameMap {
    "quintic-hermite-applet": QuinticHermiteApplet;
  }
}
