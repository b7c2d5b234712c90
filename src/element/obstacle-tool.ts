import type { Vec2 } from "../core/index";
import { addObstacle, moveObstacle } from "../model/motion-commands";
import type { AppState } from "../model/state";
import type { WorldRect } from "../view/draw-overlays";

/** What the tool asks of the applet. */
export interface ObstacleHost {
  state(): AppState;
  commit(next: AppState, kind: "input" | "change" | "silent"): void;
  /** Shows a message (e.g. why an obstacle could not be added). */
  say(message: string): void;
}

type Gesture =
  | { kind: "draw"; pointerId: number; start: Vec2; end: Vec2 }
  | { kind: "move"; pointerId: number; index: number; last: Vec2 };

/**
 * Obstacles on the canvas, by pointer: while armed ("Draw obstacle"), dragging on empty
 * canvas draws a rectangle (world units); otherwise pressing inside an obstacle selects it and
 * dragging moves it. The selected one is removed with Delete (see the applet's key handling).
 */
export class ObstacleTool {
  armed = false;
  selected: number | null = null;
  private gesture: Gesture | null = null;

  constructor(private readonly host: ObstacleHost) {}

  /** The rectangle being drawn, for the preview overlay. */
  get draft(): WorldRect | null {
    const g = this.gesture;
    return g?.kind === "draw" ? rectOf(g.start, g.end) : null;
  }

  /** Whether this pointer belongs to an obstacle gesture. */
  owns(pointerId: number): boolean {
    return this.gesture?.pointerId === pointerId;
  }

  /** A press on empty canvas (no handle under it) at world point `p`; true when the tool takes it. */
  down(pointerId: number, p: Vec2): boolean {
    if (this.armed) {
      this.gesture = { kind: "draw", pointerId, start: p, end: p };
      return true;
    }
    const index = obstacleAt(this.host.state(), p);
    this.selected = index;
    if (index === null) return false;
    this.gesture = { kind: "move", pointerId, index, last: p };
    return true;
  }

  move(p: Vec2): void {
    const g = this.gesture;
    if (!g) return;
    if (g.kind === "draw") {
      g.end = p;
      return;
    }
    this.host.commit(moveObstacle(this.host.state(), g.index, p[0] - g.last[0], p[1] - g.last[1]), "input");
    g.last = p;
  }

  up(): void {
    const g = this.gesture;
    this.gesture = null;
    if (!g) return;
    if (g.kind === "move") {
      this.host.commit(this.host.state(), "change");
      return;
    }
    this.armed = false;
    const r = rectOf(g.start, g.end);
    if (!(r.xmax > r.xmin && r.ymax > r.ymin)) return;
    const next = addObstacle(this.host.state(), r);
    if (!next.ok) {
      this.host.say(next.error);
      return;
    }
    this.selected = next.value.obstacles.length - 1;
    this.host.commit(next.value, "change");
  }

  cancel(): void {
    this.gesture = null;
  }
}

/** The topmost obstacle containing world point `p`, or null. */
export function obstacleAt(state: AppState, p: Vec2): number | null {
  for (let i = state.obstacles.length - 1; i >= 0; i--) {
    const r = state.obstacles[i];
    if (p[0] >= r.xmin && p[0] <= r.xmax && p[1] >= r.ymin && p[1] <= r.ymax) return i;
  }
  return null;
}

function rectOf(a: Vec2, b: Vec2): WorldRect {
  return { xmin: Math.min(a[0], b[0]), xmax: Math.max(a[0], b[0]), ymin: Math.min(a[1], b[1]), ymax: Math.max(a[1], b[1]) };
}
