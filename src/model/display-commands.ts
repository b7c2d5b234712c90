import { clampToRange } from "./knot-ops";
import { MAX_VIEW } from "./limits";
import type { AppState, BasisState, ViewState } from "./state";
import { clampView } from "./view-span";

/**
 * Changes the basis panel: any of visible, quintic (six booleans; other lengths are ignored),
 * cubic, scaled, derivative (0, 1 or 2; anything else is ignored) and septic. Display only — the
 * curve is unchanged.
 */
export function setBasis(state: AppState, partial: Partial<BasisState>): AppState {
  const quintic =
    partial.quintic !== undefined && partial.quintic.length === 6 ? partial.quintic.map(Boolean) : state.basis.quintic;
  return {
    ...state,
    basis: {
      visible: partial.visible ?? state.basis.visible,
      quintic,
      cubic: partial.cubic ?? state.basis.cubic,
      scaled: partial.scaled ?? state.basis.scaled,
      derivative: partial.derivative === 0 || partial.derivative === 1 || partial.derivative === 2 ? partial.derivative : state.basis.derivative,
      septic: partial.septic ?? state.basis.septic,
    },
  };
}

/** Shows or hides basis function H_index (0..5, the notes' order); other indices return `state`. */
export function toggleBasisFunction(state: AppState, index: number): AppState {
  if (!Number.isInteger(index) || index < 0 || index > 5) return state;
  const quintic = state.basis.quintic.slice();
  quintic[index] = !quintic[index];
  return { ...state, basis: { ...state.basis, quintic } };
}

/** Turns the cubic Hermite comparison overlay on or off. */
export function setCubic(state: AppState, cubic: boolean): AppState {
  return { ...state, basis: { ...state.basis, cubic } };
}

/**
 * Sets the view rectangle. A view that is not finite, exceeds ±MAX_VIEW or is degenerate
 * (xmin ≥ xmax or ymin ≥ ymax) is refused: `state` is returned unchanged. A view too small for
 * its distance from the origin (zoomed in far out) is widened around its centre to the smallest
 * drawable one (see clampView; call it first to learn whether it will be).
 */
export function setView(state: AppState, view: ViewState): AppState {
  const { xmin, xmax, ymin, ymax } = view;
  const within = [xmin, xmax, ymin, ymax].every((x) => Number.isFinite(x) && Math.abs(x) <= MAX_VIEW);
  if (!within || !(xmin < xmax) || !(ymin < ymax)) return state;
  const v = clampView(view).view;
  return { ...state, view: { xmin: v.xmin + 0, xmax: v.xmax + 0, ymin: v.ymin + 0, ymax: v.ymax + 0 } };
}

/** Moves the t cursor, clamped into [t_0, t_last]; NaN returns `state`. */
export function setCursor(state: AppState, t: number): AppState {
  if (Number.isNaN(t)) return state;
  return { ...state, t: clampToRange(state.knots, t) + 0 };
}

/** Shows or hides the c′(t), c″(t) arrows at the cursor. */
export function setArrows(state: AppState, arrows: boolean): AppState {
  return { ...state, arrows };
}

/** Shows or hides the |c′|, |c″|, |c‴| motion plots. */
export function setMotion(state: AppState, motion: boolean): AppState {
  return { ...state, motion };
}
