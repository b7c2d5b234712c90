import { playbackElapsed, playbackT } from "../core/index";
import { setCursor } from "../model/commands";
import type { PanelHost } from "./panel-host";

/**
 * "Play": runs the t cursor from start to end over state.play.duration seconds (looping if
 * state.play.loop), one step per animation frame of the applet's frame loop (`animate`),
 * starting from where the cursor is. Under prefers-reduced-motion nothing moves by itself: Play
 * is unavailable and the t slider remains.
 */
export class Player {
  #active = false;
  #startedAt = 0;
  readonly #reduced = globalThis.matchMedia?.("(prefers-reduced-motion: reduce)") ?? null;

  constructor(
    private readonly host: PanelHost,
    private readonly onChange: () => void,
    private readonly animate: (tick: ((now: number) => void) | null) => void,
  ) {}

  /** Whether the cursor is being played. */
  get playing(): boolean {
    return this.#active;
  }

  /** Whether the reader asked for reduced motion (then Play does nothing). */
  get reducedMotion(): boolean {
    return !!this.#reduced?.matches;
  }

  /** Starts (from the cursor; from the start if the cursor is at the end) or stops playing. */
  toggle(): void {
    if (this.playing) this.stop();
    else this.start();
  }

  start(): void {
    if (this.playing || this.reducedMotion) return;
    const s = this.host.state();
    const spline = this.host.spline();
    const t = s.t >= spline.end ? spline.start : s.t;
    this.#startedAt = performance.now() - 1000 * playbackElapsed(t, spline.start, spline.end, s.play.duration);
    this.#active = true;
    this.animate(this.#tick);
    this.onChange();
  }

  stop(): void {
    if (!this.playing) return;
    this.#finish();
  }

  #finish(): void {
    this.#active = false;
    this.animate(null);
    this.host.commit(this.host.state(), "change");
    this.onChange();
  }

  readonly #tick = (now: number): void => {
    const s = this.host.state();
    const spline = this.host.spline();
    const { t, done } = playbackT((now - this.#startedAt) / 1000, spline.start, spline.end, s.play.duration, s.play.loop);
    this.host.commit(setCursor(s, t), "input");
    if (done) this.#finish();
  };
}
