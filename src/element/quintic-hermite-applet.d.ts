// Typings for <quintic-hermite-applet> (dist/quintic-hermite-applet.d.ts, next to the script).
// Self-contained: copy both files into a project and `import "./quintic-hermite-applet.js"`, or
// install the package and `import "quintic-hermite-applet"`. The script exports nothing at run
// time (it registers the element): the class is a type here; customElements.get gives it.
// JSX for React: quintic-hermite-applet/react; Vue's GlobalComponents: quintic-hermite-applet/vue.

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

/** The applet's events (bubbling, composed); detail is the new state. */
export interface QuinticHermiteAppletEventMap extends Omit<HTMLElementEventMap, "input" | "change"> {
  /** While a handle moves (a drag, a scrub, playback): the state so far. */
  input: CustomEvent<QuinticHermiteState>;
  /** When an edit ends (a drag let go, a value typed, undo): the new state; one undo step. */
  change: CustomEvent<QuinticHermiteState>;
}

/**
 * What each attribute takes as a property (all optional): text as in the attribute, or a value
 * (pairs, lists, objects). The frameworks' typings (quintic-hermite-applet/react, /vue) use it.
 */
export interface QuinticHermiteAppletProperties {
  /** Six "x,y" pairs q0..q5, e.g. "0,0 1,0.5 0.5,2 4,1 5,0 3.5,-1", or six [x, y] pairs. */
  handles?: string | readonly QuinticHermiteVec2[] | null;
  /** A chain's knots, t increasing (implies piecewise): JSON text or the array itself. */
  knots?: string | readonly QuinticHermiteKnot[] | null;
  /** "segment" or "piecewise". */
  mode?: "segment" | "piecewise" | null;
  /** "all", "none" (no plot) or indices 0–5 of the H functions shown: "0 1 5" or [0, 1, 5]. */
  basis?: string | readonly number[] | null;
  /** Overlay the cubic Hermite comparison. */
  cubic?: boolean | null;
  /** Overlay the septic (degree 7, C³) comparison. */
  septic?: boolean | null;
  /** Nothing can be dragged or edited. */
  readonly?: boolean | null;
  /** Labels of handles that cannot move (q0..q5, or pN/vN/aN): "q0 q3" or ["q0", "q3"]. */
  locked?: string | readonly string[] | null;
  /** "full", "minimal" or "none" (canvas only). */
  controls?: "full" | "minimal" | "none" | null;
  /** "xmin xmax ymin ymax" or [xmin, xmax, ymin, ymax] (default: fitted to the curve). */
  view?: string | readonly number[] | null;
  /** "light", "dark" or "auto" (the reader's system); default: the page's color-scheme. */
  theme?: "light" | "dark" | "auto" | null;
  /** A whole state as getState() gives it: JSON text or the object. */
  state?: string | QuinticHermiteState | null;
  /** "on" (the default: the reader's work is kept in this browser per page and applet) or "off". */
  remember?: "on" | "off" | null;
}

/**
 * <quintic-hermite-applet>. Attributes (all optional, live): handles, knots, mode, basis, cubic,
 * septic, readonly, locked, controls, view, theme, state (a whole state as getState gives it, JSON),
 * remember ("on", the default: the reader's work is kept in the browser per page and applet;
 * "off"). A bad attribute value shows a message inside the
 * element (role="alert") and the value is ignored: the applet stays as it was.
 * Each attribute is also a property of the same name: reading gives the attribute's text (null
 * when absent; cubic, septic and readonly true or false), writing sets the attribute (null removes it;
 * a property set before the script loaded is taken up when the element is defined).
 * @cssprop --qh-aspect - The canvas's aspect ratio (width / height) where the applet is over 760 px wide. Default: 4 / 3.
 * @cssprop --qh-aspect-narrow - The canvas's aspect ratio where the applet is 760 px wide or less. Default: 2 / 1 (4 / 3 at 560 px or less).
 */
declare class QuinticHermiteApplet extends HTMLElement {
  /** The attributes the element reads. */
  static readonly observedAttributes: string[];
  get handles(): string | null;
  set handles(value: QuinticHermiteAppletProperties["handles"]);
  get knots(): string | null;
  set knots(value: QuinticHermiteAppletProperties["knots"]);
  get mode(): string | null;
  set mode(value: QuinticHermiteAppletProperties["mode"]);
  get basis(): string | null;
  set basis(value: QuinticHermiteAppletProperties["basis"]);
  get cubic(): boolean;
  set cubic(value: QuinticHermiteAppletProperties["cubic"] | string);
  get septic(): boolean;
  set septic(value: QuinticHermiteAppletProperties["septic"] | string);
  get readonly(): boolean;
  set readonly(value: QuinticHermiteAppletProperties["readonly"] | string);
  get locked(): string | null;
  set locked(value: QuinticHermiteAppletProperties["locked"]);
  get controls(): string | null;
  set controls(value: QuinticHermiteAppletProperties["controls"]);
  get view(): string | null;
  set view(value: QuinticHermiteAppletProperties["view"]);
  get theme(): string | null;
  set theme(value: QuinticHermiteAppletProperties["theme"]);
  get state(): string | null;
  set state(value: QuinticHermiteAppletProperties["state"]);
  get remember(): string | null;
  set remember(value: QuinticHermiteAppletProperties["remember"]);
  /** A deep copy of the current state. */
  getState(): QuinticHermiteState;
  /** Replaces the state; throws an Error naming the bad field and changes nothing when invalid. */
  setState(state: QuinticHermiteState, options?: { history?: "push" | "reset" }): void;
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

export type { QuinticHermiteApplet };

declare global {
  interface HTMLElementTagNameMap {
    "quintic-hermite-applet": QuinticHermiteApplet;
  }
}
