// Every command takes a state and returns a new one (never mutating its input; unchanged parts
// are shared). They live in small files by concern; this module gathers them.
export { moveHandle, setHandlePosition, setKnotValue } from "./edit-handles";
export { setMode, toPiecewise } from "./mode";
export {
  addSegment,
  appendKnotAt,
  removeKnot,
  removeSegment,
  setKnotTime,
  spaceKnots,
  splitSegment,
  type Spacing,
} from "./knot-commands";
export { setArrows, setBasis, setCubic, setCursor, setMotion, setView, toggleBasisFunction } from "./display-commands";
export { fitView, fittedView } from "./fit-view";
export {
  addObstacle,
  figure7Splines,
  moveObstacle,
  removeObstacle,
  resizeObstacle,
  setComb,
  setFigure7,
  setFigure7Value,
  obstacleAt,
  openState,
  syncFigure7,
  setLimits,
  setPlay,
} from "./motion-commands";
export {
  clearSixPoints,
  loadSixPoints,
  scaledData,
  setInterval,
  setSixPoints,
  setTimeInterval,
  shortestAccelerationCommand,
  type ScaledData,
  type ShortestAccelerationResult,
} from "./exercise-commands";
