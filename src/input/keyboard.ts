import type { Vec2 } from "./types";

/** Modifier keys that scale a keyboard step. */
export interface StepMods {
  readonly shift: boolean;
  readonly alt: boolean;
}

/** m × 10^k computed so that the result is the double nearest the decimal (0.1, not 0.1000…01). */
function decimal(m: number, k: number): number {
  return k < 0 ? m / 10 ** -k : m * 10 ** k;
}

/** `span / 100` rounded (geometrically) to the nearest 1, 2 or 5 × 10^k, as [mantissa, k]. */
function nice(span: number): [m: number, k: number] {
  const s = Number.isFinite(span) && span > 0 ? span : 1;
  const raw = s / 100;
  let k = Math.floor(Math.log10(raw));
  const f = raw / 10 ** k;
  // Geometric midpoints between 1, 2, 5 and 10.
  let m = f < Math.SQRT2 ? 1 : f < Math.sqrt(10) ? 2 : f < Math.sqrt(50) ? 5 : 10;
  if (m === 10) {
    m = 1;
    k += 1;
  }
  return [m, k];
}

/**
 * The arrow-key step for a view `viewSpanWorld` wide: ≈ 1/100 of it, rounded to 1, 2 or 5 × 10^k
 * so coordinates stay round (a 10-unit view → 0.1). Shift ×10, Alt ÷10 (both: ×1).
 * A non-finite or non-positive span counts as 1.
 */
export function keyStepSize(mods: StepMods, viewSpanWorld: number): number {
  const [m, k] = nice(viewSpanWorld);
  return decimal(m, k + (mods.shift ? 1 : 0) - (mods.alt ? 1 : 0));
}

/**
 * The world displacement for an arrow key (`KeyboardEvent.key`), one step of
 * `keyStepSize(mods, viewSpanWorld)`; ArrowUp is +y (world y points up). Null for other keys.
 */
export function keyStep(key: string, mods: StepMods, viewSpanWorld: number): Vec2 | null {
  const d = keyStepSize(mods, viewSpanWorld);
  switch (key) {
    case "ArrowUp":
      return [0, d];
    case "ArrowDown":
      return [0, -d];
    case "ArrowRight":
      return [d, 0];
    case "ArrowLeft":
      return [-d, 0];
    default:
      return null;
  }
}

/**
 * `value` rounded to the nearest multiple of `step` (> 0), cleaned of binary noise
 * (0.1 × 3 gives 0.3, not 0.30000000000000004) by rounding to 15 significant digits.
 * Returns `value` unchanged for a non-finite or non-positive step.
 */
export function snapToStep(value: number, step: number): number {
  if (!(step > 0) || !Number.isFinite(step)) return value;
  const snapped = Math.round(value / step) * step;
  return snapped === 0 ? 0 : Number(snapped.toPrecision(15));
}

/**
 * `pos` moved by an arrow key, the moved coordinate snapped to the step so that handles
 * dragged to odd values land back on round numbers (it always moves at least half a step
 * the right way); the other coordinate is untouched. Null for other keys.
 */
export function keyMove(pos: Vec2, key: string, mods: StepMods, viewSpanWorld: number): Vec2 | null {
  const d = keyStep(key, mods, viewSpanWorld);
  if (d === null) return null;
  const size = keyStepSize(mods, viewSpanWorld);
  return d[0] !== 0
    ? [snapToStep(pos[0] + d[0], size), pos[1]]
    : [pos[0], snapToStep(pos[1] + d[1], size)];
}
