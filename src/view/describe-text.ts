/**
 * The words for a curve's description (core/describe-curve.ts): a one-line summary, the details
 * as sentences, and the named points the t cursor can jump to. Plain strings, no DOM.
 */

import type { CurveDescription, CurveEnd, CurveSpot, Turn, Vec2 } from "../core/index";

/** The curve as the canvas names it: one segment (ends p0, p1) or a chain (knots 0..n). */
export type CurveKind = "segment" | "piecewise";

/** A description in words: `summary` (one sentence, announced after a change) and `details` (one sentence each). */
export interface DescriptionText {
  summary: string;
  details: string[];
}

/** A place the t cursor can jump to: its time and what it is ("knot 2", "top", "crossing"). */
export interface NamedPoint {
  t: number;
  name: string;
}

/** At most this many turning points (per axis) or segments are listed; the rest are counted. */
export const LIST_MAX = 12;

/** Decimals that show a curve of this size to about 3 significant digits (0..6). */
export function decimalsFor(size: number): number {
  if (!(size > 0) || !Number.isFinite(size)) return 2;
  return Math.min(6, Math.max(0, 2 - Math.floor(Math.log10(size))));
}

/** A number with `decimals` decimals, trailing zeros dropped, the typeset minus (read "minus"), never "−0". */
export function spokenNumber(v: number, decimals: number): string {
  if (!Number.isFinite(v)) return "–";
  const text = String(Number(v.toFixed(decimals)));
  return text === "-0" ? "0" : text.replace("-", "−");
}

/** The eight directions, counter-clockwise from "right" (each 45° wide). */
const COMPASS = ["right", "up and to the right", "up", "up and to the left", "left", "down and to the left", "down", "down and to the right"];

/** A unit vector in words, with its angle in whole degrees (−180..180, counter-clockwise from +x). */
export function headingWords(u: Vec2): string {
  const deg = (Math.atan2(u[1], u[0]) * 180) / Math.PI;
  const word = COMPASS[(Math.round(deg / 45) + 8) % 8];
  return `${word} (${spokenNumber(Math.round(deg), 0)}°)`;
}

/** The sentences and named points of description `d` of a curve of kind `kind` (numbers to ~3 significant digits). */
export function describeText(d: CurveDescription, kind: CurveKind): DescriptionText {
  const size = Math.max(d.extent.right.point[0] - d.extent.left.point[0], d.extent.top.point[1] - d.extent.bottom.point[1]);
  const dec = decimalsFor(size);
  const n = (v: number): string => spokenNumber(v, dec);
  const tDec = decimalsFor(Math.abs(d.end.t - d.start.t));
  const tt = (t: number): string => `t = ${spokenNumber(t, tDec + 1)}`;
  const at = (p: Vec2): string => `(${n(p[0])}, ${n(p[1])})`;
  const place = (s: CurveSpot): string => `${at(s.point)}, ${tt(s.t)}`;
  const chain = d.segments.length > 0;
  const [first, last] = kind === "piecewise" ? ["knot 0", `knot ${Math.max(1, d.segments.length)}`] : ["p0", "p1"];

  if (d.point) {
    return { summary: `The curve is a single point at ${at(d.start.point)}.`, details: [`Every t gives the point ${at(d.start.point)}.`] };
  }

  const what = d.straight ? "Straight line" : chain ? `Chain of ${d.segments.length} segments` : "Curve";
  const closed = d.closed ? ", closed (it ends where it starts)" : "";
  const turnsCount = d.turns.length;
  const features = [
    turnsCount === 0 ? "" : `${turnsCount} turning point${turnsCount === 1 ? "" : "s"}`,
    d.cusps.length === 0 ? "" : `${d.cusps.length} cusp${d.cusps.length === 1 ? "" : "s"}`,
    d.crossing ? `crosses itself at ${at(d.crossing.point)}` : "",
  ].filter(Boolean);
  const summary = `${what} from ${at(d.start.point)} to ${at(d.end.point)}${closed}, length ${n(d.length)}${features.length ? `; ${features.join(", ")}` : ""}.`;

  const end = (e: CurveEnd, verb: string, name: string, moving: string): string => {
    const rest = e.speed === 0 ? " at rest," : "";
    return `${verb} at ${name} ${at(e.point)}${rest} ${e.heading ? `${moving} ${headingWords(e.heading)}` : "without moving"}`;
  };
  const details = [`${end(d.start, "Starts", first, "heading")}; ${end(d.end, "ends", last, "arriving")}.`];
  const { left, right, bottom, top } = d.extent;
  details.push(
    `Extent: x from ${n(left.point[0])} (leftmost point ${place(left)}) to ${n(right.point[0])} (rightmost ${place(right)}); ` +
      `y from ${n(bottom.point[1])} (lowest ${place(bottom)}) to ${n(top.point[1])} (highest ${place(top)}).`,
  );
  for (const axis of ["x", "y"] as const) details.push(turnSentence(d.turns.filter((p) => p.axis === axis), axis, place, d));
  if (!d.straight) {
    details.push(
      d.inflections.length === 0
        ? "No inflections: it bends the same way throughout."
        : `Inflections (the bend changes side): ${list(d.inflections.map(place))}.`,
    );
  }
  details.push(d.cusps.length === 0 ? "No cusps." : `Cusps (it stops and turns back): ${list(d.cusps.map(place))}.`);
  details.push(
    d.crossing
      ? `Crosses itself at ${at(d.crossing.point)}, at ${tt(d.crossing.t0)} and ${tt(d.crossing.t1)}: a loop.`
      : "Does not cross itself.",
  );
  details.push(`Arc length ${n(d.length)}.`);
  for (const s of d.segments.slice(0, LIST_MAX)) {
    const parts = [`${s.turnsX} in x`, `${s.turnsY} in y`];
    const extra = [s.inflections ? `${s.inflections} inflection${s.inflections === 1 ? "" : "s"}` : "", s.cusps ? `${s.cusps} cusp${s.cusps === 1 ? "" : "s"}` : ""].filter(Boolean);
    details.push(
      `Segment ${s.index + 1}, knot ${s.index} to knot ${s.index + 1}: ${at(s.from.point)} to ${at(s.to.point)}, length ${n(s.length)}; turns ${parts.join(", ")}${extra.length ? `; ${extra.join(", ")}` : ""}.`,
    );
  }
  if (d.segments.length > LIST_MAX) details.push(`Segments ${LIST_MAX + 1} to ${d.segments.length}: not listed.`);
  return { summary, details };
}

/** "a, b and c", or the first LIST_MAX and a count of the rest. */
function list(items: string[]): string {
  const shown = items.slice(0, LIST_MAX);
  if (items.length > LIST_MAX) return `${shown.join("; ")}; and ${items.length - LIST_MAX} more`;
  return shown.length <= 1 ? shown.join("") : `${shown.slice(0, -1).join("; ")} and ${shown[shown.length - 1]}`;
}

/** The turning points on one axis in a sentence; none: which way the coordinate goes. */
function turnSentence(turns: Turn[], axis: "x" | "y", place: (s: CurveSpot) => string, d: CurveDescription): string {
  if (turns.length === 0) {
    const delta = d.end.point[axis === "x" ? 0 : 1] - d.start.point[axis === "x" ? 0 : 1];
    const way = delta > 0 ? (axis === "x" ? "x only grows (left to right)" : "y only grows (upwards)") : delta < 0 ? (axis === "x" ? "x only falls (right to left)" : "y only falls (downwards)") : `${axis} stays the same`;
    return `No turning points in ${axis}: ${way}.`;
  }
  const word = (p: Turn): string => (axis === "x" ? (p.kind === "max" ? "rightmost" : "leftmost") : p.kind === "max" ? "top" : "bottom");
  return `Turning points in ${axis}: ${list(turns.map((p) => `${word(p)} at ${place(p)}`))}.`;
}

/**
 * The places the t cursor jumps to, by t: the ends, the knots (`knotTimes`), the extremes,
 * turning points, inflections, cusps and both times of the crossing; names at one t are joined.
 */
export function namedPoints(d: CurveDescription, knotTimes: readonly number[], kind: CurveKind): NamedPoint[] {
  const all: NamedPoint[] = [];
  knotTimes.forEach((t, i) => all.push({ t, name: kind === "piecewise" ? `knot ${i}` : i === 0 ? "start, p0" : "end, p1" }));
  const { left, right, bottom, top } = d.extent;
  all.push({ t: left.t, name: "leftmost point" }, { t: right.t, name: "rightmost point" }, { t: bottom.t, name: "lowest point" }, { t: top.t, name: "highest point" });
  for (const p of d.turns) all.push({ t: p.t, name: `turning point in ${p.axis}` });
  for (const p of d.inflections) all.push({ t: p.t, name: "inflection" });
  for (const p of d.cusps) all.push({ t: p.t, name: "cusp" });
  if (d.crossing) all.push({ t: d.crossing.t0, name: "crossing" }, { t: d.crossing.t1, name: "crossing" });
  all.sort((a, b) => a.t - b.t);
  const close = 1e-9 * Math.max(1, Math.abs(d.end.t - d.start.t));
  const out: NamedPoint[] = [];
  for (const p of all) {
    const prev = out[out.length - 1];
    if (prev && p.t - prev.t <= close) {
      if (!prev.name.split(", ").includes(p.name)) prev.name += `, ${p.name}`;
    } else out.push({ ...p });
  }
  return out;
}
