// The model's public API: the state, its parsers and the commands that change it.
export type { AppState, BasisState, HandleId, Mode, ViewState } from "./state";
export { err, mapResult, ok, withContext, type Result } from "./result";
export { MAX_COORD, MAX_KNOTS, MAX_VIEW, MIN_VIEW_SPAN, VIEW_MARGIN } from "./limits";
export { DEFAULT_HANDLES, defaultBasis, defaultKnots, defaultKnotTimes, defaultState } from "./defaults";
export { parseState, parseView, serializeState } from "./parse-state";
export { parseKnots } from "./parse-knots";
export { decodeHash, encodeHash, MAX_HASH_LENGTH } from "./hash";
export * from "./attributes";
export { parseNumberInput } from "./number-input";
export {
  handleIds,
  handleLabel,
  handlePosition,
  handleRole,
  knotHandlePosition,
  sameHandle,
  segmentHandleNumber,
} from "./handles";
export * from "./commands";
export * from "./history";
