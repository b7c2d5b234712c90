import type { Knot, Vec2 } from "../core/index";
import { clampToRange, fromUnit, localTau, toUnit } from "./knot-ops";
import { syncFigure7 } from "./motion-commands";
import type { AppState, Mode } from "./state";

function same(a: Vec2, b: Vec2): boolean {
  return a[0] === b[0] && a[1] === b[1];
}

/**
 * The chain's knot `ck` updated from the unit segment's knot `sk` (interval length h). A vector
 * the user did not change (sk's equals ck's mapped to the unit interval) keeps ck's exact value,
 * so switching modes back and forth is exact instead of accumulating rounding from ·h and /h.
 */
function mergeIntoChain(sk: Knot, ck: Knot, h: number): Knot {
  const unit = toUnit(ck, sk.t, h);
  const back = fromUnit(sk, ck.t, h);
  return {
    t: ck.t,
    p: sk.p,
    v: same(unit.v, sk.v) ? ck.v : back.v,
    a: same(unit.a, sk.a) ? ck.a : back.a,
  };
}

/**
 * Switches between editing one segment and editing the chain, losing nothing.
 * piecewise → segment: the knots are kept whole in `chain`; the segment is the chain's first
 * segment mapped to [0, 1] (v·h, a·h² with h = t1 − t0, so the same curve); the cursor maps to
 * τ = (t − t0)/h, clamped to [0, 1].
 * segment → piecewise: the chain comes back with its first segment replaced by the (edited)
 * segment mapped to [t0, t1] (v/h, a/h²); with no chain, the segment's two knots (t = 0, 1) become
 * the chain. The cursor maps to t0 + τh. The view is unchanged: both show the same curve.
 * Figure 7's middle path follows the segment (syncFigure7).
 */
export function setMode(state: AppState, mode: Mode): AppState {
  if (state.mode === mode) return state;
  if (mode === "segment") {
    const [k0, k1] = state.knots;
    const h = k1.t - k0.t;
    const knots = [toUnit(k0, 0, h), toUnit(k1, 1, h)];
    return syncFigure7({ ...state, mode, knots, chain: state.knots.slice(), t: localTau(state.knots, 0, state.t) });
  }
  const chain = state.chain;
  if (chain === null) return { ...state, mode, chain: null };
  const [c0, c1] = chain;
  const h = c1.t - c0.t;
  const knots = [mergeIntoChain(state.knots[0], c0, h), mergeIntoChain(state.knots[1], c1, h), ...chain.slice(2)];
  return { ...state, mode, knots, chain: null, t: clampToRange(knots, c0.t + state.t * h) };
}

/** The state in piecewise mode (itself if it already is); see setMode. */
export function toPiecewise(state: AppState): AppState {
  return setMode(state, "piecewise");
}

/**
 * Replaces the curve: `knots` in `mode` (no chain kept), the cursor clamped into the new knots'
 * range; figure 7's middle path follows a segment (syncFigure7).
 */
export function replaceCurve(state: AppState, mode: Mode, knots: Knot[]): AppState {
  return syncFigure7({ ...state, mode, chain: null, knots, t: clampToRange(knots, state.t) });
}
