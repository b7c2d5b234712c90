// The model's public API: the state, its parsers and the commands that change it.
export type {
  AppState,
  BasisState,
  Figure7State,
  HandleId,
  LimitsState,
  Mode,
  ObstacleState,
  PlayState,
  SixPointsState,
  ViewState,
} from "./state";
export { err, mapResult, ok, withContext, type Result } from "./result";
export {
  DEFAULT_DURATION,
  MAX_COORD,
  MAX_DURATION,
  MAX_KNOTS,
  MAX_LIMIT,
  MAX_OBSTACLES,
  MAX_VIEW,
  MIN_DURATION,
  MIN_INTERVAL,
  MIN_VIEW_SPAN,
  VIEW_MARGIN,
} from "./limits";
export {
  DEFAULT_HANDLES,
  defaultBasis,
  defaultKnots,
  defaultKnotTimes,
  defaultLimits,
  defaultPlay,
  defaultSixTimes,
  defaultState,
} from "./defaults";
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
export {
  parseFigure7,
  parseInterval,
  parseLimits,
  parseObstacle,
  parseObstacles,
  parsePlay,
  parseSixPoints,
} from "./parse-extras";
export { EXERCISE1_POINTS, PRESETS, presetById, type Preset } from "./presets";
export { CHALLENGES, CHALLENGE_TARGET, TARGET_TOLERANCE, reversesAt, type Challenge, type ChallengeResult } from "./challenges";
export { MAX_IMPORT_LENGTH, exportJson, importJson, jsonSyntaxError, type JsonSyntaxError } from "./export-json";
