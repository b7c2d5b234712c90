/**
 * Undo/redo as an immutable value: every operation returns a new HistoryValue and never changes
 * its argument; the History class below wraps one for imperative callers. `present` is the
 * state on screen. A mark brackets a gesture (a drag, a slider scrub): beginMark remembers the
 * present, replace updates it without new entries, commitMark records the whole gesture as one
 * entry, cancelMark restores the remembered state.
 */
export interface HistoryValue<S> {
  readonly past: readonly S[];
  readonly present: S;
  readonly future: readonly S[];
  /** Most undo entries kept; the oldest are dropped. */
  readonly limit: number;
  /** The present when the open gesture began, or null when none is open. */
  readonly mark: S | null;
}

/** Default number of undo steps kept. */
export const HISTORY_LIMIT = 1000;

/** A history holding only `present`. */
export function createHistory<S>(present: S, limit: number = HISTORY_LIMIT): HistoryValue<S> {
  return { past: [], present, future: [], limit: Math.max(1, Math.floor(limit)), mark: null };
}

function trim<S>(past: readonly S[], limit: number): readonly S[] {
  return past.length > limit ? past.slice(past.length - limit) : past;
}

/**
 * Makes `state` the present as one undoable step (clears redo). Pushing the present itself is a
 * no-op. Inside a gesture this is the same as `replace`.
 */
export function push<S>(h: HistoryValue<S>, state: S): HistoryValue<S> {
  if (state === h.present) return h;
  if (h.mark !== null) return replace(h, state);
  return { ...h, past: trim([...h.past, h.present], h.limit), present: state, future: [] };
}

/** Makes `state` the present without an undo entry (during a gesture, or for display-only changes). */
export function replace<S>(h: HistoryValue<S>, state: S): HistoryValue<S> {
  return state === h.present ? h : { ...h, present: state };
}

/** Whether undo would change anything (an open gesture counts: undo ends it first). */
export function canUndo<S>(h: HistoryValue<S>): boolean {
  return h.past.length > 0 || (h.mark !== null && h.mark !== h.present);
}

/** Whether redo would change anything. */
export function canRedo<S>(h: HistoryValue<S>): boolean {
  return h.future.length > 0 && h.mark === null;
}

/** Steps back one entry; an open gesture is committed first, so undo reverts it. */
export function undo<S>(h: HistoryValue<S>): HistoryValue<S> {
  const c = commitMark(h);
  if (c.past.length === 0) return c;
  return {
    ...c,
    past: c.past.slice(0, -1),
    present: c.past[c.past.length - 1],
    future: [c.present, ...c.future],
  };
}

/** Steps forward one entry (nothing to redo while a gesture is open). */
export function redo<S>(h: HistoryValue<S>): HistoryValue<S> {
  if (h.future.length === 0 || h.mark !== null) return h;
  return { ...h, past: trim([...h.past, h.present], h.limit), present: h.future[0], future: h.future.slice(1) };
}

/** Opens a gesture: remembers the present. An already open gesture is kept (its start is not moved). */
export function beginMark<S>(h: HistoryValue<S>): HistoryValue<S> {
  return h.mark !== null ? h : { ...h, mark: h.present };
}

/** Closes the gesture as one undo entry (none if nothing changed). No gesture open: returns `h`. */
export function commitMark<S>(h: HistoryValue<S>): HistoryValue<S> {
  const mark = h.mark;
  if (mark === null) return h;
  if (mark === h.present) return { ...h, mark: null };
  return { ...h, past: trim([...h.past, mark], h.limit), future: [], mark: null };
}

/** Abandons the gesture (Escape): the present goes back to the state at beginMark, no entry. */
export function cancelMark<S>(h: HistoryValue<S>): HistoryValue<S> {
  const mark = h.mark;
  if (mark === null) return h;
  return { ...h, present: mark, mark: null };
}

/** A memory budget for a history: `weigh(newer, older)` is what `newer` costs beyond what it shares with `older` (null: nothing to share). */
export interface HistoryBudget<S> {
  weigh(newer: S, older: S | null): number;
  max: number;
}

/**
 * Drops the oldest undo entries until the whole history (past, present, future) weighs at most
 * `budget.max`; the present and the redo entries are always kept.
 */
export function trimToBudget<S>(h: HistoryValue<S>, budget: HistoryBudget<S>): HistoryValue<S> {
  const all = [...h.past, h.present, ...h.future];
  // Sharing only lowers the weight: when nothing shared is already within budget, keep all.
  let alone = 0;
  for (const s of all) alone += budget.weigh(s, null);
  if (alone <= budget.max) return h;
  const cost = all.map((s, i) => budget.weigh(s, i > 0 ? all[i - 1] : null));
  let total = cost.reduce((a, b) => a + b, 0);
  let drop = 0;
  while (total > budget.max && drop < h.past.length) {
    total -= cost[drop];
    drop++;
    // The new oldest entry now shares with nothing: it carries its whole weight.
    if (drop < all.length) {
      total += budget.weigh(all[drop], null) - cost[drop];
      cost[drop] = budget.weigh(all[drop], null);
    }
  }
  return drop === 0 ? h : { ...h, past: h.past.slice(drop) };
}

/**
 * A mutable holder of a HistoryValue for the element: the same rules, with methods. `undo` and
 * `redo` return the new present, or null when there was nothing to do. With a `budget`, entries
 * are also dropped, oldest first, when the history outweighs it (see trimToBudget).
 */
export class History<S> {
  #h: HistoryValue<S>;

  constructor(present: S, limit: number = HISTORY_LIMIT, private readonly budget: HistoryBudget<S> | null = null) {
    this.#h = createHistory(present, limit);
  }

  /** The current immutable value (for tests and inspection). */
  get value(): HistoryValue<S> {
    return this.#h;
  }

  /** The state on screen according to the history. */
  get present(): S {
    return this.#h.present;
  }

  /** Whether undo would change anything. */
  get canUndo(): boolean {
    return canUndo(this.#h);
  }

  /** Whether redo would change anything. */
  get canRedo(): boolean {
    return canRedo(this.#h);
  }

  /** Whether a gesture is open (between beginMark and commitMark or cancelMark). */
  get marking(): boolean {
    return this.#h.mark !== null;
  }

  /** Records `state` as one undoable step (see push). */
  push(state: S): void {
    this.#h = push(this.#h, state);
    if (this.budget && this.#h.mark === null) this.#h = trimToBudget(this.#h, this.budget);
  }

  /** Sets the present without an undo entry (see replace). */
  replace(state: S): void {
    this.#h = replace(this.#h, state);
  }

  /** Forgets all entries and any open gesture; `state` becomes the only one. */
  reset(state: S): void {
    this.#h = createHistory(state, this.#h.limit);
  }

  /** Steps back; the new present, or null if there was nothing to undo. */
  undo(): S | null {
    if (!canUndo(this.#h)) return null;
    this.#h = undo(this.#h);
    return this.#h.present;
  }

  /** Steps forward; the new present, or null if there was nothing to redo. */
  redo(): S | null {
    if (!canRedo(this.#h)) return null;
    this.#h = redo(this.#h);
    return this.#h.present;
  }

  /** Opens a gesture (drag start). */
  beginMark(): void {
    this.#h = beginMark(this.#h);
  }

  /** Closes the gesture as one entry (drag end). */
  commitMark(): void {
    this.#h = commitMark(this.#h);
    if (this.budget) this.#h = trimToBudget(this.#h, this.budget);
  }

  /** Abandons the gesture (Escape); returns the restored state, or null if none was open. */
  cancelMark(): S | null {
    if (this.#h.mark === null) return null;
    this.#h = cancelMark(this.#h);
    return this.#h.present;
  }
}
