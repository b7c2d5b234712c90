import { serializeState } from "../model/parse-state";
import type { AppState } from "../model/state";

/**
 * The element's `input` or `change` event: bubbles, composed, its `detail` a copy of `state` (as
 * getState gives) made when first read and then kept — a long chain's drag sends one `input` per
 * move, and copying 200 knots for each cost about 1 % of the main thread where nobody read them.
 * `state` is the element's immutable state of that moment, so a late read sees the same state.
 */
export function stateEvent(kind: "input" | "change", state: AppState): CustomEvent<AppState> {
  const ev = new CustomEvent<AppState>(kind, { bubbles: true, composed: true });
  let copy: AppState | undefined;
  Object.defineProperty(ev, "detail", { get: () => (copy ??= serializeState(state)), enumerable: true });
  return ev;
}
