/** A point or displacement as an `[x, y]` pair (core's type, re-exported for the input layer). */
export type { Vec2 } from "../core/vec";
