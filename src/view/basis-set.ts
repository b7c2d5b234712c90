import { CUBIC_BASIS, QUINTIC_BASIS, hermiteBasisTable, hornerDerivative } from "../core/index";
import { basisRole, cubicBasisRole, roleColor, type Palette } from "./palette";

/**
 * The functions the basis plot can show, numbered f: 0–5 the quintic H0..H5 (p0, v0, a0, a1, v1,
 * p1), 6–9 the cubic H0³..H3³ (p0, v0, v1, p1), 10–17 the septic H0⁷..H7⁷ (p0, v0, a0, j0, j1, a1,
 * v1, p1) — each as its power-form row, with its derivatives, range, colour and label spot.
 */
export const FUNCTION_COUNT = 18;

/** The first septic function's number. */
export const SEPTIC_FIRST = 10;

/** The basis (q quintic, c cubic, s septic) and index within it of plot function f. */
export function basisOf(f: number): { kind: "q" | "c" | "s"; i: number } {
  return f < 6 ? { kind: "q", i: f } : f < SEPTIC_FIRST ? { kind: "c", i: f - 6 } : { kind: "s", i: f - SEPTIC_FIRST };
}

/** Power-form coefficients of plot function f. */
function row(f: number): readonly number[] {
  const { kind, i } = basisOf(f);
  return kind === "q" ? QUINTIC_BASIS[i] : kind === "c" ? CUBIC_BASIS[i] : hermiteBasisTable(3)[i];
}

/** The `order`-th derivative (0 the function) of plot function f at τ, by Horner on its row. */
export function functionValue(f: number, order: number, tau: number): number {
  const r = row(f);
  return hornerDerivative(r, 0, r.length - 1, tau, order);
}

const EXTREMA = new Map<number, [number, number]>();

/**
 * [min, max] of plot function f's `order`-th derivative on τ ∈ [0, 1] (201 samples), computed
 * once per function and order, when first asked (the septic's table only once the septic is shown).
 */
export function functionExtrema(f: number, order: number): readonly [number, number] {
  const key = order * FUNCTION_COUNT + f;
  let range = EXTREMA.get(key);
  if (!range) {
    let lo = Infinity, hi = -Infinity;
    for (let k = 0; k <= 200; k++) {
      const v = functionValue(f, order, k / 200);
      (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
    }
    EXTREMA.set(key, (range = [lo, hi]));
  }
  return range;
}

/** The septic's roles: p, v, a at each end, and the jerk (j0, j1) in the middle. */
const SEPTIC_ROLES = ["p", "v", "a", "j", "j", "a", "v", "p"] as const;

/** The colour of plot function f: its datum's role (p, v, a; the septic's jerk in the muted text colour). */
export function functionColor(palette: Palette, f: number): string {
  const { kind, i } = basisOf(f);
  if (kind === "q") return roleColor(palette, basisRole(i));
  if (kind === "c") return roleColor(palette, cubicBasisRole(i));
  const role = SEPTIC_ROLES[i];
  return role === "j" ? palette.textMuted : roleColor(palette, role);
}

/** Where a label goes: at τ, beside the value v, above (up) or below. */
export interface LabelSpot {
  tau: number;
  v: number;
  up: boolean;
}

/** The cubic's labels for the functions themselves, beside their quintic partners, away from them. */
const CUBIC_SPOTS = [[0.28, false], [0.2, false], [0.8, true], [0.72, false]] as const;

const SPOTS = new Map<number, LabelSpot[]>();

/**
 * Where to label each plot function's `order`-th derivative: at its largest |value| on its side,
 * τ ∈ [0.1, 0.38] for the first half of a basis and [0.62, 0.9] for the mirror half (the septic's
 * a little further in, so its labels and the quintic's stay apart), above a peak, below a trough;
 * the cubic's own functions beside their quintic partners, on the side away from them.
 */
export function labelSpots(order: number): readonly LabelSpot[] {
  let spots = SPOTS.get(order);
  if (!spots) {
    spots = Array.from({ length: FUNCTION_COUNT }, (_, f) => {
      const { kind, i } = basisOf(f);
      if (kind === "c" && order === 0) {
        const [tau, up] = CUBIC_SPOTS[i];
        return { tau, v: functionValue(f, 0, tau), up };
      }
      const first = i < (kind === "q" ? 3 : kind === "c" ? 2 : 4);
      const [from, to] = kind === "s" ? (first ? [16, 44] : [56, 84]) : first ? [10, 38] : [62, 90];
      let best = from / 100;
      for (let k = from; k <= to; k++) if (Math.abs(functionValue(f, order, k / 100)) > Math.abs(functionValue(f, order, best)) + 1e-12) best = k / 100;
      const v = functionValue(f, order, best);
      return { tau: best, v, up: v >= 0 };
    });
    SPOTS.set(order, spots);
  }
  return spots;
}
