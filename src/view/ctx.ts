/**
 * The slice of CanvasRenderingContext2D the view draws through (d3-shape's context pattern), so
 * a unit test can pass a recording fake. All coordinates are CSS px: the caller sets
 * `ctx.setTransform(dpr, 0, 0, dpr, 0, 0)` once before drawing.
 */
export type Ctx2D = Pick<
  CanvasRenderingContext2D,
  | "save"
  | "restore"
  | "beginPath"
  | "moveTo"
  | "lineTo"
  | "closePath"
  | "arc"
  | "rect"
  | "fill"
  | "stroke"
  | "fillRect"
  | "drawImage"
  | "fillText"
  | "strokeText"
  | "measureText"
  | "setLineDash"
  | "lineDashOffset"
  | "clip"
  | "strokeStyle"
  | "fillStyle"
  | "lineWidth"
  | "lineCap"
  | "lineJoin"
  | "font"
  | "textAlign"
  | "textBaseline"
  | "globalAlpha"
>;
