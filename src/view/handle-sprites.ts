import type { Knot } from "../core/index";
import type { HandleId } from "../model/state";
import type { HandleSprite } from "./draw-handles";
import { toScreen, type Viewport } from "./viewport";

const SUB = "₀₁₂₃₄₅₆₇₈₉";

/** Default handle label: q0..q5 in segment mode (q0 = p0, q1 = p0+v0, q2 = p0+a0, q3 = p1, …), else p₀, v₀, a₀, … */
export function defaultHandleLabel(id: HandleId, segmentMode: boolean): string {
  if (segmentMode) return `q${id.knot * 3 + (id.kind === "p" ? 0 : id.kind === "v" ? 1 : 2)}`;
  const sub = String(id.knot).replace(/\d/g, (d) => SUB[Number(d)]);
  return `${id.kind}${sub}`;
}

/** Options for {@link handleSprites}. */
export interface SpriteOptions {
  segmentMode: boolean;
  hovered?: HandleId | null;
  focused?: HandleId | null;
  active?: HandleId | null;
  isLocked?: (id: HandleId) => boolean;
  label?: (id: HandleId) => string;
}

const same = (a: HandleId | null | undefined, b: HandleId): boolean => !!a && a.knot === b.knot && a.kind === b.kind;

/**
 * Screen sprites for every knot's three handles: p at p, v at p + v, a at p + a (world vectors,
 * as in the notes' q1 = p0 + v0), in order p, v, a per knot.
 */
export function handleSprites(knots: readonly Knot[], vp: Viewport, o: SpriteOptions): HandleSprite[] {
  const out: HandleSprite[] = [];
  knots.forEach((k, i) => {
    const ps = toScreen(vp, k.p);
    for (const kind of ["p", "v", "a"] as const) {
      const id: HandleId = { knot: i, kind };
      const w = kind === "p" ? k.p : kind === "v" ? ([k.p[0] + k.v[0], k.p[1] + k.v[1]] as const) : ([k.p[0] + k.a[0], k.p[1] + k.a[1]] as const);
      out.push({
        id,
        kind,
        screen: toScreen(vp, w),
        from: kind === "p" ? undefined : ps,
        label: o.label ? o.label(id) : defaultHandleLabel(id, o.segmentMode),
        hovered: same(o.hovered, id),
        focused: same(o.focused, id),
        active: same(o.active, id),
        locked: o.isLocked ? o.isLocked(id) : false,
      });
    }
  });
  return out;
}
