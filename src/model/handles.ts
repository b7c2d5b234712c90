import type { Knot, Vec2 } from "../core/index";
import type { AppState, HandleId } from "./state";

const KINDS = ["p", "v", "a"] as const;
const KIND_NAMES = { p: "position", v: "velocity", a: "acceleration" } as const;

/** Figure 7's paths with handles of their own: p0(t)'s and p2(t)'s (p1(t)'s path is the curve). */
export const FIGURE7_SIDE_PATHS = [0, 2] as const;

/**
 * Every handle in tab order: knot 0's p, v, a, then knot 1's, … (segment mode: q0..q5); with
 * figure 7 in segment mode, then p0(t)'s path's six handles and p2(t)'s.
 */
export function handleIds(state: AppState): HandleId[] {
  const ids: HandleId[] = [];
  for (let knot = 0; knot < state.knots.length; knot++) {
    for (const kind of KINDS) ids.push({ knot, kind });
  }
  if (state.figure7 !== null && state.mode === "segment") {
    for (const path of FIGURE7_SIDE_PATHS) for (const knot of [0, 1]) for (const kind of KINDS) ids.push({ knot, kind, path });
  }
  return ids;
}

/** The knot a handle belongs to: one of the curve's knots or of a figure-7 path (undefined if gone). */
export function handleKnot(state: AppState, id: HandleId): Knot | undefined {
  return id.path === undefined ? state.knots[id.knot] : state.figure7?.paths[id.path]?.[id.knot];
}

/** The world point where `knot`'s handle of `kind` is drawn: p, p + v or p + a. */
export function knotHandlePosition(knot: Knot, kind: HandleId["kind"]): Vec2 {
  if (kind === "p") return knot.p;
  const d = kind === "v" ? knot.v : knot.a;
  return [knot.p[0] + d[0], knot.p[1] + d[1]];
}

/** The world point of handle `id` (its knot must exist in `state`). */
export function handlePosition(state: AppState, id: HandleId): Vec2 {
  return knotHandlePosition(handleKnot(state, id)!, id.kind);
}

/** Where handle `id`'s arrow starts: its knot's position (for a position handle, itself). */
export function handleAnchor(state: AppState, id: HandleId): Vec2 {
  return handleKnot(state, id)!.p;
}

/** The handle's segment-mode number: q0..q5 = knot 0's p, v, a, knot 1's p, v, a. */
export function segmentHandleNumber(id: HandleId): number {
  return id.knot * 3 + KINDS.indexOf(id.kind);
}

/**
 * The name shown and spoken for a handle: "q0".."q5" in segment mode, "knot 2 velocity" in
 * piecewise mode; a figure-7 path handle is its control point's value, derivative or second
 * derivative at t = 0 or 1: "p0(0)", "p2′(1)", "p0″(0)".
 */
export function handleLabel(state: AppState, id: HandleId): string {
  if (id.path !== undefined) return controlPointLabel(id.path, id.knot, id.kind);
  return state.mode === "segment" ? `q${segmentHandleNumber(id)}` : `knot ${id.knot} ${KIND_NAMES[id.kind]}`;
}

/** Figure 7: control point p`path`(t)'s value, derivative or second derivative at t = `knot`: "p0(0)", "p2′(1)", "p1″(0)". */
export function controlPointLabel(path: number, knot: number, kind: HandleId["kind"]): string {
  return `p${path}${kind === "v" ? "′" : kind === "a" ? "″" : ""}(${knot})`;
}

/**
 * The Hermite data of segment `segment` named as the canvas labels them, in the notes' order
 * p0, v0, a0, p1, v1, a1: one segment "p0" … "a1"; a chain's segment i its knots' "p{i}" …
 * "a{i+1}"; figure 7's segment (control point p1(t)'s path) "p1(0)", "p1′(0)", "p1″(0)",
 * "p1(1)", "p1′(1)", "p1″(1)", as its other paths' handles are named (see handleLabel).
 */
export function segmentDataNames(state: AppState, segment = 0): [string, string, string, string, string, string] {
  const at = (knot: number, kind: HandleId["kind"]): string => {
    if (state.mode === "segment" && state.figure7 !== null) return controlPointLabel(1, knot, kind);
    return `${kind}${state.mode === "segment" ? knot : segment + knot}`;
  };
  return [at(0, "p"), at(0, "v"), at(0, "a"), at(1, "p"), at(1, "v"), at(1, "a")];
}

/** What a segment handle controls: "position p0", "velocity at p0", "acceleration at p1", … (figure 7: "velocity of the parabola's control point p2 at t = 0"). */
export function handleRole(id: HandleId): string {
  if (id.path !== undefined) return controlPointRole(id, id.path);
  const p = `p${id.knot}`;
  return id.kind === "p" ? `position ${p}` : `${KIND_NAMES[id.kind]} at ${p}`;
}

/** A figure-7 handle's role on control point p`path`(t)'s path; the segment's own handles are p1(t)'s (path 1). */
export function controlPointRole(id: HandleId, path: number): string {
  return `${KIND_NAMES[id.kind]} of the parabola's control point p${path} at t = ${id.knot}`;
}

/**
 * A stable string key for a handle: "p0", "v3", "a1" — for the curve's own handles also the
 * label the `locked` attribute takes; figure-7 path handles ("v1.path0") can't be locked by label.
 */
export function handleKey(id: HandleId): string {
  return id.path === undefined ? `${id.kind}${id.knot}` : `${id.kind}${id.knot}.path${id.path}`;
}

/**
 * The handle named by `label`: "q0".."q5" (segment numbering) or pN / vN / aN (knot N's position,
 * velocity, acceleration; N a non-negative integer without leading zeros). Null if not a label.
 */
export function handleIdFromLabel(label: string): HandleId | null {
  const m = /^([qpva])(0|[1-9]\d{0,5})$/.exec(label);
  if (m === null) return null;
  const n = Number(m[2]);
  if (m[1] === "q") return n <= 5 ? { knot: Math.floor(n / 3), kind: KINDS[n % 3] } : null;
  return { knot: n, kind: m[1] as HandleId["kind"] };
}

/** Whether the two ids name the same handle. */
export function sameHandle(a: HandleId, b: HandleId): boolean {
  return a.knot === b.knot && a.kind === b.kind && a.path === b.path;
}
