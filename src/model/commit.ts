/**
 * How a state change is committed and reported — the one list of kinds:
 * - `input`: part of a gesture under way (a drag, a scrub, playback): the state changes and an
 *   `input` event fires; no undo step (the gesture's end records one).
 * - `change`: an edit is complete: one undo step (unless the change is itself an undo or redo)
 *   and a `change` event.
 * - `silent`: a change that is no edit (a pan or zoom, a fit, setState, an attribute): no event;
 *   whether it is an undo step is the caller's to say.
 */
export type CommitKind = "input" | "change" | "silent";
