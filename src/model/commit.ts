/**
 * How a state change is committed and reported — the one list of kinds:
 * - `input`: part of a gesture under way (a drag, a scrub, playback): the state changes and an
 *   `input` event fires; no undo step (the gesture's end records one).
 * - `change`: an edit is complete: one undo step (unless the change is itself an undo or redo,
 *   or changes only the view and the t cursor, see sameEdits) and a `change` event.
 * - `silent`: a change that is no edit (a pan or zoom, a fit, setState, an attribute): no event;
 *   whether it is an undo step is the caller's to say.
 */
export type CommitKind = "input" | "change" | "silent";

/** What a student looks with, not what they made: changing only these is no undo step. */
const VIEWING = new Set<string>(["view", "t"]);

/**
 * Whether `a` and `b` hold the same edits: every field but the view and the t cursor the same
 * object or value (commands share what they leave unchanged, so this is a reference check).
 * A `change` between such states (Fit, a cursor moved by the slider, a scrub) is no undo step.
 */
export function sameEdits(a: object, b: object): boolean {
  if (a === b) return true;
  const ra = a as Record<string, unknown>, rb = b as Record<string, unknown>;
  for (const key of Object.keys(ra)) if (!VIEWING.has(key) && ra[key] !== rb[key]) return false;
  return Object.keys(rb).every((key) => key in ra);
}
