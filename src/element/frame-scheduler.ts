import { onPrintChange } from "./print-media";

/**
 * The applet's one animation-frame loop: coalesces redraw requests into at most one draw per
 * frame, and none when nothing asked for one. `request()` is cheap to call on every pointer
 * move. An animation (playback) registers a tick that runs at the start of each frame, before
 * the draw, for as long as it keeps asking for frames. Paused (the element is disconnected),
 * nothing runs, and requests wait for resume(). While it runs, printing draws a pending frame at
 * once (no animation frame comes while a page prints; the canvases have just been re-measured:
 * they subscribe first, see print-media.ts).
 */
export class FrameScheduler {
  #pending = 0;
  #paused = false;
  #waiting = false;
  #tick: ((now: number) => void) | null = null;
  #unprint: (() => void) | null = null;
  /** Frames actually drawn (for tests and benchmarks). */
  frames = 0;

  constructor(private readonly draw: () => void) {}

  /** Ask for one draw at the next animation frame (idempotent until it runs). */
  request(): void {
    if (this.#paused) {
      this.#waiting = true;
      return;
    }
    if (this.#pending) return;
    this.#pending = requestAnimationFrame((now) => {
      this.#pending = 0;
      this.frames++;
      // The tick commits its step, which asks for the next frame: the loop goes on by itself.
      this.#tick?.(now);
      this.draw();
    });
  }

  /** Runs `tick(now)` at the start of every frame from the next on (null: stop). */
  animate(tick: ((now: number) => void) | null): void {
    this.#tick = tick;
    if (tick) this.request();
  }

  /** Draw now if a frame is pending (e.g. before taking a screenshot); an animation goes on at the next frame. */
  flush(): void {
    if (!this.#pending) return;
    cancelAnimationFrame(this.#pending);
    this.#pending = 0;
    this.frames++;
    this.draw();
    if (this.#tick) this.request();
  }

  /** Drops a pending frame and runs nothing until resume(). */
  pause(): void {
    if (this.#pending) {
      cancelAnimationFrame(this.#pending);
      this.#waiting = true;
    }
    this.#pending = 0;
    this.#paused = true;
    this.#unprint?.();
    this.#unprint = null;
  }

  /** Runs again; a frame asked for while paused is drawn next. */
  resume(): void {
    this.#paused = false;
    if (this.#waiting || this.#tick) this.request();
    this.#waiting = false;
    this.#unprint ??= onPrintChange(() => this.flush());
  }
}
