import type { Vec2 } from "../../core/index";
import { CHALLENGE_TARGET, CHALLENGES, type Challenge, type ChallengeResult } from "../../model/challenges";
import type { AppState } from "../../model/state";
import { h, setText } from "../../dom/elements";
import type { ChallengeMarks } from "../challenge-progress";
import type { PanelHost } from "../panel-host";
import { subsection, type ExerciseSection } from "./section";

interface Item {
  challenge: Challenge;
  box: HTMLInputElement;
  tick: HTMLElement;
  detail: HTMLElement;
  li: HTMLElement;
  start: HTMLButtonElement;
  /** The curve, limits and obstacles when the student pressed Start (null: not started). */
  from: Snapshot | null;
  /** The curve at `from` counts as the student's (it met the challenge at Start, or a restored copy said so). */
  counts: boolean;
  /** Met at Start: said in a short note while the curve is as it was then. */
  metAtStart: boolean;
}

type Snapshot = Pick<AppState, "knots" | "limits" | "obstacles" | "interval">;

const snapshot = (s: AppState): Snapshot => ({ knots: s.knots, limits: s.limits, obstacles: s.obstacles, interval: s.interval });
/** Whether the challenge's inputs differ between two snapshots (the arrays are shared while unchanged). */
const differs = (a: Snapshot, b: Snapshot): boolean =>
  a.knots !== b.knots || a.limits !== b.limits || a.obstacles !== b.obstacles || a.interval !== b.interval;

/** Checks slower than this (ms) are deferred until the curve settles. */
const COSTLY_MS = 4;
/** How long the curve must be still before deferred checks run (ms). */
const SETTLE_MS = 200;

/**
 * The notes' interactive challenges: title, hint, a Start button, a tick (a disabled checkbox,
 * checked when done, plus "✓ done" text) and the check's one-line detail; a count "2 of 6 done".
 * A challenge counts only once started, for a curve the student changed since or one that
 * already met it at Start (done at once, with a short note); a preset chosen after Start that
 * happens to satisfy it does not tick it (see `rebase`). The checks run only when the knots,
 * limits, obstacles or interval changed, on the curve in the applet's time (exercise 3's
 * interval: times and limits in t). The progress (started, and whether the curve counts) is kept
 * with the applet's saved work through `host.progress`.
 */
export class ChallengesSection implements ExerciseSection {
  readonly root: HTMLElement;
  readonly #count = h("p", { class: "readout ex-count" });
  readonly #items: Item[];
  #shown: Snapshot | null = null;
  /** Curves a preset or an imported file gave (by their knots arrays): Undo back to one doesn't count either. */
  readonly #given = new WeakSet<object>();

  constructor(private readonly host: PanelHost) {
    this.#items = CHALLENGES.map((challenge) => {
      const box = h("input", { type: "checkbox", disabled: true, "aria-describedby": `ex-ch-${challenge.id}-hint` });
      const tick = h("span", { class: "ex-tick", text: "not yet" });
      const detail = h("p", { class: "readout ex-detail" });
      const start = h("button", { type: "button", text: "Start", "aria-label": `Start: ${challenge.title}` });
      const li = h("li", { class: "ex-challenge" }, [
        h("label", { class: "check ex-challenge-title" }, [box, h("span", { text: challenge.title })]),
        start,
        tick,
        h("p", { class: "ex-note", id: `ex-ch-${challenge.id}-hint`, text: challenge.hint }),
        detail,
      ]);
      const item: Item = { challenge, box, tick, detail, li, start, from: null, counts: false, metAtStart: false };
      start.addEventListener("click", () => this.#begin(item));
      return item;
    });
    this.root = subsection("Challenges", "ex-challenges", null, [this.#count, h("ul", { class: "ex-list" }, this.#items.map((i) => i.li))]);
    host.progress?.attach({ read: () => this.#marks(), apply: (m) => this.#applyMarks(m), rebase: () => this.rebase() });
  }

  /**
   * Starts (or restarts) a challenge from the curve as it is now; its target appears on the
   * canvas. A curve that already meets it counts: the student needn't break it to start over.
   */
  #begin(item: Item): void {
    const s = this.host.state();
    item.from = snapshot(s);
    item.counts = item.metAtStart = this.#result(item, s, this.host.timeSpline()).done;
    setText(item.start, "Restart");
    this.#shown = null;
    // A new state object (same data, no history, no event) asks for a frame: the target is drawn.
    this.host.commit({ ...s }, "silent");
    this.host.progress?.changed();
  }

  /** The curve was replaced for the student (a preset, an imported file, Reset): each started challenge starts over from it. */
  rebase(): void {
    const s = this.host.state();
    for (const item of this.#items) {
      if (item.from) item.from = snapshot(s);
      item.counts = item.metAtStart = false;
    }
    this.#given.add(s.knots);
    this.#shown = null;
  }

  /** Whether the curve `s` counts as the student's for a started challenge (changed since Start, or counted at Start). */
  #counts(item: Item, s: AppState): boolean {
    const f = item.from;
    if (!f) return false;
    return differs(f, s) ? !this.#given.has(s.knots) : item.counts;
  }

  /** The progress to keep: the started challenges and whether the curve counts for each. */
  #marks(): ChallengeMarks {
    const s = this.host.state();
    const marks: ChallengeMarks = {};
    for (const item of this.#items) if (item.from) marks[item.challenge.id] = { own: this.#counts(item, s) };
    return marks;
  }

  /** Shows kept progress: those challenges started from the curve as it is now, the others not. */
  #applyMarks(marks: ChallengeMarks): void {
    const s = this.host.state();
    for (const item of this.#items) {
      const m = marks[item.challenge.id];
      item.from = m ? snapshot(s) : null;
      item.counts = m?.own ?? false;
      item.metAtStart = false;
      setText(item.start, m ? "Restart" : "Start");
    }
    this.#shown = null;
  }

  /** The points the started challenges ask the curve to reach (drawn on the canvas). */
  targets(): Vec2[] {
    return this.#items.some((i) => i.from && i.challenge.id === "target") ? [CHALLENGE_TARGET] : [];
  }

  /** How long the checks took last time (ms). */
  #lastCost = 0;
  #timer: ReturnType<typeof setTimeout> | null = null;

  update(): void {
    const s = this.host.state();
    if (this.#shown && !differs(this.#shown, s)) return;
    // Cheap checks run every frame. Costly ones (a long chain's self-intersection test) wait
    // until the curve has been still for a moment, so a drag never carries them in its frames.
    if (this.#lastCost > COSTLY_MS) this.#settleThenCheck();
    else this.#check();
  }

  /** Runs the checks once the curve has been still for SETTLE_MS and no gesture is going on. */
  #settleThenCheck(): void {
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = setTimeout(() => {
      this.#timer = null;
      if (this.host.live()) return this.#settleThenCheck();
      this.#checkInSteps();
    }, SETTLE_MS);
  }

  /** All checks now, in this task. */
  #check(): void {
    const s = this.host.state();
    const started = performance.now();
    this.#shown = snapshot(s);
    const spline = this.host.timeSpline();
    let done = 0;
    for (const item of this.#items) if (this.#show(item, s, spline)) done++;
    setText(this.#count, `${done} of ${this.#items.length} done`);
    this.#lastCost = performance.now() - started;
  }

  /**
   * The costly checks one per task (a long chain's took 35–160 ms together, one long frame):
   * each result shows as it comes; a change in between starts over once the curve settles.
   */
  #checkInSteps(): void {
    const s = this.host.state();
    this.#shown = snapshot(s);
    const spline = this.host.timeSpline();
    let i = 0;
    let done = 0;
    let cost = 0;
    const next = (): void => {
      this.#timer = null;
      const now = this.host.state();
      if (differs(now, s)) return this.update();
      if (this.host.live()) return this.#settleThenCheck(); // a gesture began: wait for it
      const started = performance.now();
      if (this.#show(this.#items[i++], s, spline)) done++;
      cost += performance.now() - started;
      if (i < this.#items.length) {
        this.#timer = setTimeout(next, 0);
        return;
      }
      setText(this.#count, `${done} of ${this.#items.length} done`);
      this.#lastCost = cost;
    };
    next();
  }

  /** One challenge's check on `s` (never throws). */
  #result(item: Item, s: AppState, spline: ReturnType<PanelHost["timeSpline"]>): ChallengeResult {
    try {
      return item.challenge.check(s, spline);
    } catch {
      return { done: false, detail: "Could not be checked for this curve." };
    }
  }

  /** Runs one challenge's check and shows its result; true when it is done. */
  #show(item: Item, s: AppState, spline: ReturnType<PanelHost["timeSpline"]>): boolean {
    const result = this.#result(item, s, spline);
    const f = item.from;
    const counts = this.#counts(item, s);
    const done = result.done && counts;
    const note = done && item.metAtStart && !differs(f!, s) ? "✓ done: already met at Start" : "✓ done";
    if (item.box.checked !== done) item.box.checked = done;
    setText(item.tick, done ? note : !f ? "not started" : result.done && !counts ? "already met: change the curve" : "not yet");
    item.li.classList.toggle("ex-done", done);
    setText(item.detail, result.detail);
    return done;
  }
}
