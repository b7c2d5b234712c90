import { describeCurve, type CurveDescription, type PiecewiseCurve } from "../core/index";
import { describeText, namedPoints, type CurveKind, type DescriptionText, type NamedPoint } from "../view/describe-text";

/** A curve's description: the facts, the words and the named points (times in the curve's t). */
export interface CurveFacts {
  facts: CurveDescription;
  text: DescriptionText;
  named: NamedPoint[];
}

/** One description per curve object (the applet's curves are cached per knots: a new curve, a new description). */
const cache = new WeakMap<PiecewiseCurve, { kind: CurveKind; facts: CurveFacts | null }>();

/**
 * The description of `curve` (a few ms for a long chain: call it at rest, never in a drag frame),
 * computed once per curve and kind; null when the curve is beyond what the core can measure
 * (a length past the double range).
 */
export function curveFacts(curve: PiecewiseCurve, kind: CurveKind): CurveFacts | null {
  const hit = cache.get(curve);
  if (hit && hit.kind === kind) return hit.facts;
  let facts: CurveFacts | null = null;
  try {
    const d = describeCurve(curve);
    facts = { facts: d, text: describeText(d, kind), named: namedPoints(d, curve.knots.map((k) => k.t), kind) };
  } catch {
    facts = null;
  }
  cache.set(curve, { kind, facts });
  return facts;
}

/** The description of `curve` if it was computed already (cheap: for per-frame readouts), else undefined. */
export function knownFacts(curve: PiecewiseCurve): CurveFacts | null | undefined {
  return cache.get(curve)?.facts;
}
