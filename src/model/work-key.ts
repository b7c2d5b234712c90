import { serializeState } from "./parse-state";
import type { AppState } from "./state";

/**
 * The part of a state that is the reader's work, as text to compare: everything but the view
 * and the t cursor (looking around and reading values is not work). Two states with the same
 * key show the same curve, data and settings.
 */
export function workKey(state: AppState): string {
  const { view: _view, t: _t, ...work } = serializeState(state);
  return JSON.stringify(work);
}
