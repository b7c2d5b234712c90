/**
 * Coalesces redraw requests into at most one callback per animation frame, and none when
 * nothing asked for one. `request()` is cheap to call on every pointer move.
 */
export class FrameScheduler {
  private pending = 0;
  /** Frames actually drawn (for tests and benchmarks). */
  frames = 0;

  constructor(private readonly draw: () => void) {}

  /** Ask for one draw at the next animation frame (idempotent until it runs). */
  request(): void {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.frames++;
      this.draw();
    });
  }

  /** Draw now if a frame is pending (e.g. before taking a screenshot or on disconnect). */
  flush(): void {
    if (!this.pending) return;
    cancelAnimationFrame(this.pending);
    this.pending = 0;
    this.frames++;
    this.draw();
  }

  /** Drop a pending frame. */
  cancel(): void {
    if (this.pending) cancelAnimationFrame(this.pending);
    this.pending = 0;
  }
}
