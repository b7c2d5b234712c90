import { setCursor } from "../model/commands";
import type { CommitKind } from "../model/commit";
import type { AppState } from "../model/state";
import { basisScore, curveScore, type TraceScore } from "../view/audio-trace";
import { visibleView, type Viewport } from "../view/viewport";
import type { QuinticSpline } from "../core/index";

/** What the audio trace reads from and asks of the applet. */
export interface SoundHost {
  state(): AppState;
  spline(): QuinticSpline;
  viewport(): Viewport;
  commit(next: AppState, kind: CommitKind): void;
  say(message: string): void;
}

/** Levels (0..1, before the volume): the tone, the tone outside the view, the buzz below y = 0, the hiss outside, a knot's click. */
const LEVEL = { tone: 0.5, toneOutside: 0.2, buzz: 0.12, hiss: 0.25, click: 0.6 };

/** A second of white noise from a fixed seed (the hiss outside the view: the same every time). */
function noise(ctx: BaseAudioContext): AudioBuffer {
  const buffer = ctx.createBuffer(1, ctx.sampleRate, ctx.sampleRate);
  const data = buffer.getChannelData(0);
  let seed = 0x2545f491;
  for (let i = 0; i < data.length; i++) {
    seed = (seed * 1664525 + 1013904223) >>> 0;
    data[i] = seed / 2 ** 31 - 1;
  }
  return buffer;
}

/**
 * Schedules `score` on `ctx` from time `at` (s, the context's clock) at `volume` (0..1): per
 * sweep a sine tone whose frequency and stereo pan ramp from step to step, a square-wave buzz
 * (same pitch) while y < 0 and a hiss while the point is outside the view; a short click at each
 * of the score's clicks. Works on an AudioContext and an OfflineAudioContext alike.
 */
export function scheduleScore(ctx: BaseAudioContext, score: TraceScore, volume: number, at: number): void {
  const master = ctx.createGain();
  master.gain.value = Math.max(0, Math.min(1, volume));
  master.connect(ctx.destination);
  const hissBuffer = noise(ctx);
  for (const { steps } of score.sweeps) {
    if (steps.length < 2) continue;
    const begin = at + steps[0].time, end = at + steps[steps.length - 1].time;
    const pan = ctx.createStereoPanner();
    pan.connect(master);
    const gains = [ctx.createGain(), ctx.createGain(), ctx.createGain()];
    const [toneGain, buzzGain, hissGain] = gains;
    for (const g of gains) {
      g.gain.setValueAtTime(0, at);
      g.connect(pan);
    }
    const tone = ctx.createOscillator();
    const buzz = ctx.createOscillator();
    buzz.type = "square";
    const hiss = ctx.createBufferSource();
    hiss.buffer = hissBuffer;
    hiss.loop = true;
    tone.connect(toneGain);
    buzz.connect(buzzGain);
    hiss.connect(hissGain);
    tone.frequency.setValueAtTime(steps[0].frequency, begin);
    buzz.frequency.setValueAtTime(steps[0].frequency, begin);
    pan.pan.setValueAtTime(steps[0].pan, begin);
    let last = [-1, -1, -1];
    for (const s of steps) {
      const when = at + s.time;
      if (s !== steps[0]) {
        tone.frequency.linearRampToValueAtTime(s.frequency, when);
        buzz.frequency.linearRampToValueAtTime(s.frequency, when);
        pan.pan.linearRampToValueAtTime(s.pan, when);
      }
      const levels = [s.outside ? LEVEL.toneOutside : LEVEL.tone, s.below ? LEVEL.buzz : 0, s.outside ? LEVEL.hiss : 0];
      levels.forEach((v, i) => {
        // a few ms to change level: no click where the sound changes
        if (v !== last[i]) gains[i].gain.setTargetAtTime(v, when, 0.005);
      });
      last = levels;
    }
    for (const g of gains) g.gain.setTargetAtTime(0, end, 0.01);
    for (const node of [tone, buzz, hiss]) {
      node.start(begin);
      node.stop(end + 0.1);
    }
  }
  for (const c of score.clicks) {
    const when = at + c;
    const click = ctx.createOscillator();
    click.type = "triangle";
    click.frequency.value = 1760;
    const g = ctx.createGain();
    g.gain.setValueAtTime(0, when);
    g.gain.linearRampToValueAtTime(LEVEL.click, when + 0.002);
    g.gain.exponentialRampToValueAtTime(0.001, when + 0.03);
    click.connect(g).connect(master);
    click.start(when);
    click.stop(when + 0.04);
  }
}

/** The Web Audio constructor, where the browser has one. */
function audioContextClass(): (new () => AudioContext) | undefined {
  const g = globalThis as { AudioContext?: new () => AudioContext; webkitAudioContext?: new () => AudioContext };
  return g.AudioContext ?? g.webkitAudioContext;
}

/**
 * "Hear curve" and "Hear basis functions": plays a score (view/audio-trace.ts) and, for the
 * curve, sweeps the t cursor with it (not under prefers-reduced-motion: the sound plays, the
 * cursor stays). Starts only when asked; stops at its end, on stop() (Escape), and when the
 * applet leaves the page, is hidden or its page is.
 */
export class SoundTrace {
  #ctx: AudioContext | null = null;
  #frame = 0;
  #startedAt = 0;
  #score: TraceScore | null = null;
  #sweepsSaid = 0;
  /** What is playing: the curve, the basis functions, or nothing. */
  playing: "curve" | "basis" | null = null;
  readonly #reduced = globalThis.matchMedia?.("(prefers-reduced-motion: reduce)") ?? null;

  /** A hidden page (another tab, a minimised window) is silenced. */
  readonly #onHidden = (): void => void (document.visibilityState === "hidden" && this.stop());

  constructor(private readonly host: SoundHost, private readonly root: HTMLElement, private readonly onChange: () => void) {}

  /** Plays the curve over `seconds` (t from start to end, the cursor along) or the shown basis functions (`seconds` each). */
  start(kind: "curve" | "basis", seconds: number, volume: number): void {
    this.stop();
    const Ctx = audioContextClass();
    if (!Ctx) return this.host.say("Sound is not available in this browser.");
    const s = this.host.state();
    const shown = s.basis.quintic.flatMap((on, i) => (on ? [i] : []));
    const score = kind === "curve" ? curveScore(this.host.spline(), visibleView(this.host.viewport()), seconds) : basisScore(shown.length ? shown : [0, 1, 2, 3, 4, 5], Math.max(1, seconds / 4));
    const ctx = new Ctx();
    void ctx.resume?.();
    // a moment's lead so the first step isn't already past when the graph starts
    scheduleScore(ctx, score, volume, ctx.currentTime + 0.05);
    this.#ctx = ctx;
    this.#score = score;
    this.playing = kind;
    this.#sweepsSaid = 0;
    this.#startedAt = performance.now() + 50;
    this.host.say(kind === "curve" ? `Hearing the curve: ${seconds} s. Escape stops.` : "Hearing the basis functions. Escape stops.");
    this.#frame = requestAnimationFrame(this.#tick);
    document.addEventListener("visibilitychange", this.#onHidden);
    this.onChange();
  }

  /** Stops the sound (and the cursor's sweep) if any is playing. */
  stop(): void {
    if (this.playing === null) return;
    cancelAnimationFrame(this.#frame);
    document.removeEventListener("visibilitychange", this.#onHidden);
    const ctx = this.#ctx;
    this.#ctx = null;
    // an OfflineAudioContext (tests) has no close()
    void (ctx as { close?: () => Promise<void> } | null)?.close?.().catch(() => undefined);
    const swept = this.playing === "curve" && !this.#reduced?.matches;
    this.playing = null;
    this.#score = null;
    if (swept) this.host.commit(this.host.state(), "change");
    this.onChange();
  }

  readonly #tick = (now: number): void => {
    const score = this.#score;
    if (!score || this.playing === null) return;
    // gone from the page, or hidden (display: none, a closed ancestor): silence
    if (!this.root.isConnected || (this.root as { checkVisibility?: () => boolean }).checkVisibility?.() === false) return this.stop();
    const elapsed = Math.max(0, (now - this.#startedAt) / 1000);
    if (this.playing === "curve" && !this.#reduced?.matches) {
      const spline = this.host.spline();
      const u = score.seconds > 0 ? Math.min(1, elapsed / score.seconds) : 1;
      this.host.commit(setCursor(this.host.state(), spline.start + u * (spline.end - spline.start)), "input");
    }
    if (this.playing === "basis") {
      while (this.#sweepsSaid < score.sweeps.length && elapsed >= score.sweeps[this.#sweepsSaid].steps[0].time) this.host.say(score.sweeps[this.#sweepsSaid++].label);
    }
    if (elapsed >= score.seconds + 0.1) return this.stop();
    this.#frame = requestAnimationFrame(this.#tick);
  };
}
