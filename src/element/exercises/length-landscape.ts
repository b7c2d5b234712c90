import { AccelerationLength, type Knot, type Vec2 } from "../../core/index";
import { setKnotValue } from "../../model/commands";
import { accelerationScale, bottomStep, gridMinimum, gridPoint, mapFrame, shortestSegment, startProbe, type MapFrame, type Probe } from "../../model/length-map";
import { drawLengthMap, lengthMapLayout, shadeLengths } from "../../view/draw-length-map";
import { h, setText } from "../../dom/elements";
import { openByDefault } from "../explain-open";
import type { PanelHost } from "../panel-host";
import { SizedCanvas } from "../sized-canvas";
import { num, vec } from "./format";

/** Grid sides: coarse while a drag changes the landscape, fine at rest. */
const COARSE = 9;
const FINE = 25;
/**
 * Relative accuracy of a fine map's lengths (the core's adaptive arc length: 1e-4 is far finer
 * than the shading's bands, and a wild a0 at the map's rim can cost the adaptive rule 10 ms at
 * 1e-4 and 100 ms at 1e-6; a coarse map's lengths and the frame's scale use the fixed rule of
 * AccelerationLength.roughLength, 13× cheaper than 1e-3, within 1e-2 and, where the speed has no
 * near-cusp, 1e-3); of the bottom; of yours while live, at rest.
 */
const FINE_ACCURACY = 1e-4;
const EXACT = 1e-10;
const YOURS_LIVE = 1e-4;
const YOURS = 1e-7;
/** The map's least half-width, as a share of accelerationScale (the walls rise by a tenth or more over it). */
const FRAME_SHARE = 0.75;
/** The bottom is refined until its probe is this fine, relative to the map's half-width. */
const BOTTOM_TOLERANCE = 1e-8;
/** While a drag changes the landscape, a coarse map at most this often (ms). */
const COARSE_EVERY_MS = 150;
/** Work per idle slice at most (ms): the map is computed between frames, never in one. */
const SLICE_MS = 6;
/**
 * While a drag goes on, a finished map waits for the section's next update (the side column's
 * live tick, every 100 ms: LIVE_READOUT_MS) to be drawn in that frame, so its readout's new text
 * is laid out with the other readouts' instead of in a layout of its own; when no update comes
 * this long (ms; a pointer held still), it is drawn in a task of its own.
 */
const LIVE_SHOW_MS = 120;

/** The map's accessible name, before what it shows. */
const MAP_NAME = "Arc length over a0 (arrow keys move a0, Shift for bigger steps, Home goes to the bottom)";

/**
 * The idle callback, or a timer where there is none (Safari): `work(remaining)`, where
 * `remaining()` is the ms left of the slice — the idle period's, and never more than SLICE_MS.
 * Called by its timeout (the page gave no idle period for 250 ms), the slice is SLICE_MS of its
 * own: the idle period's time left is then 0, and a busy page would starve the map for good.
 */
function idle(work: (remaining: () => number) => void): () => void {
  if (typeof requestIdleCallback === "function") {
    const id = requestIdleCallback((d) => {
      const end = performance.now() + SLICE_MS;
      work(() => Math.min(d.didTimeout ? SLICE_MS : d.timeRemaining(), end - performance.now()));
    }, { timeout: 250 });
    return () => cancelIdleCallback(id);
  }
  const id = setTimeout(() => {
    const end = performance.now() + SLICE_MS;
    work(() => end - performance.now());
  }, 0);
  return () => clearTimeout(id);
}

/** The map being computed or shown: its data's key, frame, grid, cells done and the bottom found. */
interface MapJob {
  key: string;
  /** Set by the first slice (its length costs an arc length: never in a frame). */
  frame: MapFrame | null;
  /** Where the frame is centred, and the a0 it must contain. */
  centre: Vec2;
  current: Vec2;
  /** The segment's duration h. */
  h: number;
  n: number;
  values: Float64Array;
  cells: number;
  fine: boolean;
  length: AccelerationLength;
  /** The bottom: the grid's estimate, refined (fine maps) until its probe is BOTTOM_TOLERANCE fine. */
  probe: Probe | null;
  /** Refinement steps so far (a guard: at most 60). */
  steps: number;
  minimum: Vec2 | null;
  minLength: number;
}

/** A complete map: its frame set. */
type ShownMap = MapJob & { frame: MapFrame };

/** The segment's data except a0, as a key: the landscape depends on these alone. */
function dataKey(segment: number, k0: Knot, k1: Knot): string {
  return [segment, k0.t, k0.p, k0.v, k1.t, k1.p, k1.v, k1.a].join(",");
}

/**
 * Exercise 5's landscape: the segment's arc length over a0 as a shaded map (a bowl with one
 * bottom), the bottom (the grid's lowest point refined by refineStep: shortestAcceleration's a0,
 * see tests/unit/model/length-map.test.ts) and the current a0 marked. Computed off the frame, one
 * length at a time in idle slices: a coarse 9 × 9 map at most every 150 ms while a drag changes
 * the landscape (each drawn at the next live update: see LIVE_SHOW_MS), a fine 25 × 25 one and
 * its refined bottom at rest; dragging a0 itself only moves its marker (drawn in idle moments).
 * Press or drag on the map to set a0; the map is a focusable slider for the keyboard (arrows move
 * a0 by a grid step, Shift by five, Home to the bottom). Collapsible (see openByDefault).
 */
export class LengthLandscape {
  readonly root: HTMLDetailsElement;
  // a 2-D control of its own keys (a slider has one dimension): its name carries the readout
  readonly #canvas = h("canvas", { class: "plot length-map", role: "application", tabindex: "0", "aria-roledescription": "map", "aria-label": MAP_NAME });
  readonly #plot: SizedCanvas;
  readonly #readout = h("p", { class: "readout map-readout" });
  readonly #shading = document.createElement("canvas");
  /** The map shown (complete), and the data key and a0 whose map could not be computed (not tried again until either changes). */
  #job: ShownMap | null = null;
  #failed = "";
  #cancel: (() => void) | null = null;
  #lastCoarse = -Infinity;
  #later: ReturnType<typeof setTimeout> | null = null;
  #drawPending = false;
  /** A finished map waiting for the next live update (see LIVE_SHOW_MS). */
  #showLater: ReturnType<typeof setTimeout> | null = null;
  #connected = false;

  /** `tolerance`: within this fraction of the bottom's length, yours counts as the shortest (exercise 5's 0.1 %). */
  constructor(
    private readonly host: PanelHost,
    private readonly tolerance: number,
  ) {
    this.#plot = new SizedCanvas(this.#canvas, () => this.#requestDraw());
    this.root = h("details", { class: "explain landscape" }, [
      h("summary", { text: "Length over a0: the landscape" }),
      h("p", { class: "ex-note", text: "Each point of the map is an a0; its shade, the curve's length with it (darker: shorter). The bowl has one bottom: the shortest curve." }),
      this.#canvas,
      this.#readout,
    ]);
    this.root.addEventListener("toggle", () => this.update());
    this.#wirePointer();
    this.#canvas.addEventListener("keydown", (ev) => this.#onKey(ev));
  }

  /** Keeps the map in step with the state (call every frame the section updates; cheap when nothing changed). */
  update(): void {
    this.#refresh(true);
  }

  /** update()'s work; `drawing` false (a timer's restart of the coarse map): the drawing is left to the next update. */
  #refresh(drawing: boolean): void {
    openByDefault(this.root);
    if (!this.#visible()) return;
    if (!this.#connected) {
      this.#connected = true;
      this.#plot.connect();
    }
    const seg = this.#segment();
    if (!seg) return;
    const key = dataKey(seg.segment, seg.k0, seg.k1);
    const live = this.host.live();
    const target = this.#pending ?? this.#job;
    if (`${key}|${seg.k0.a}` === this.#failed) {
      // no map for these data: nothing to try again until they change
    } else if (!target || target.key !== key) {
      if (live) this.#startCoarse(key, seg.k0, seg.k1);
      else this.#start(key, seg.k0, seg.k1, true);
    } else if (!live && (!target.fine || (this.#job !== null && target === this.#job && !this.#within(this.#job.frame, seg.k0.a)))) {
      // at rest: the fine map after a drag's coarse ones, or a new frame when a0 left the map
      this.#start(key, seg.k0, seg.k1, true);
    }
    if (!drawing) return;
    // a finished map waiting for a live update is drawn in its frame (see LIVE_SHOW_MS); a marker's move, in an idle moment
    if (live && this.#showLater !== null) {
      clearTimeout(this.#showLater);
      this.#showLater = null;
      this.#draw();
    } else this.#requestDraw();
  }

  /** Exercise 5's segment of the current state (see shortestSegment), or null where it has none. */
  #segment(): ReturnType<typeof shortestSegment> | null {
    try {
      return shortestSegment(this.host.state());
    } catch {
      return null;
    }
  }

  /** Open, and its Exercises section open: else the map waits (and costs nothing). */
  #visible(): boolean {
    const fold = this.root.closest<HTMLDetailsElement>("details.fold");
    if (fold && !fold.open) {
      if (!fold.dataset.mapWatch) {
        fold.dataset.mapWatch = "1";
        fold.addEventListener("toggle", () => this.update());
      }
      return false;
    }
    return this.root.open && this.root.isConnected;
  }

  #within(f: MapFrame, a: Vec2): boolean {
    return Math.abs(a[0] - f.cx) <= f.half && Math.abs(a[1] - f.cy) <= f.half;
  }

  /** A coarse map now, or in COARSE_EVERY_MS when one was started less than that ago (the map being computed is dropped). */
  #startCoarse(key: string, k0: Knot, k1: Knot): void {
    const wait = this.#lastCoarse + COARSE_EVERY_MS - performance.now();
    if (wait > 0) {
      this.#drop();
      this.#later ??= setTimeout(() => ((this.#later = null), this.#refresh(false)), wait);
      return;
    }
    this.#lastCoarse = performance.now();
    this.#start(key, k0, k1, false);
  }

  /** Stops computing the pending map, if any (the one shown stays). */
  #drop(): void {
    this.#cancel?.();
    this.#cancel = null;
    this.#pending = null;
  }

  /**
   * Starts computing a map, shown once complete (the last one stays until then), around the last
   * bottom (or the current a0) and wide enough for the current a0: the grid one length at a time,
   * then (fine) the bottom refined one probe per slice.
   */
  #start(key: string, k0: Knot, k1: Knot, fine: boolean): void {
    this.#drop();
    let length: AccelerationLength;
    try {
      length = new AccelerationLength(k0, k1, "a0");
    } catch {
      this.#job = null;
      this.#failed = `${key}|${k0.a}`;
      return;
    }
    const n = fine ? FINE : COARSE;
    const centre = this.#job?.minimum ?? k0.a;
    const job: MapJob = { key, frame: null, centre, current: k0.a, h: k1.t - k0.t, n, values: new Float64Array(n * n), cells: 0, fine, length, probe: null, steps: 0, minimum: null, minLength: NaN };
    const step = (remaining: () => number): void => {
      this.#cancel = null;
      if (this.#pending !== job) return;
      try {
        if (!this.#work(job, remaining)) {
          this.#cancel = idle(step);
          return;
        }
      } catch {
        this.#pending = null; // a length past the double range: no map for these data
        this.#failed = `${key}|${k0.a}`;
        return;
      }
      this.#pending = null;
      if (job.frame === null) return;
      const shown: ShownMap = { ...job, frame: job.frame };
      this.#job = shown;
      this.#paintShading(shown);
      if (!this.host.live()) this.#requestDraw();
      else this.#showLater ??= setTimeout(() => ((this.#showLater = null), this.#draw()), LIVE_SHOW_MS);
    };
    this.#pending = job;
    this.#cancel = idle(step);
  }

  /** Does some of `job` while `remaining()` allows; true once it is complete. */
  #work(job: MapJob, remaining: () => number): boolean {
    const { n } = job;
    if (job.frame === null) {
      const { centre } = job;
      job.frame = mapFrame(centre, job.current, FRAME_SHARE * accelerationScale(job.length.roughLength(centre[0], centre[1]), job.h));
    }
    const frame = job.frame;
    while (job.cells < n * n) {
      if (remaining() <= 1) return false;
      const i = job.cells % n, j = Math.floor(job.cells / n);
      const [x, y] = gridPoint(frame, n, i, j);
      job.values[job.cells++] = job.fine ? job.length.length(x, y, FINE_ACCURACY) : job.length.roughLength(x, y);
    }
    const half = frame.half;
    if (job.probe === null) {
      job.probe = startProbe(job.length, gridMinimum(job.values, n, frame).a, half / (n - 1), half);
      if (remaining() <= 1) return false;
    }
    while (job.fine && job.probe.spacing > BOTTOM_TOLERANCE * half && job.steps < 60) {
      if (remaining() <= 1) return false;
      job.probe = bottomStep(job.length, job.probe, half);
      job.steps++;
    }
    job.minimum = job.probe.a;
    job.minLength = job.fine ? job.length.length(job.probe.a[0], job.probe.a[1], EXACT) : job.probe.length;
    return true;
  }

  /** The map being computed, shown once complete. */
  #pending: MapJob | null = null;

  #paintShading(job: ShownMap): void {
    const L = lengthMapLayout(this.#plot.width, this.#plot.height, job.frame);
    // a coarse map (mid-drag) at two thirds of the resolution (4/9 of the pixels), smoothed when drawn: its 9 × 9 lengths
    // hold no more, and shading it was a third of the map's work while dragging
    const side = Math.max(8, Math.round((L.rect.right - L.rect.left) / (job.fine ? 2 : 3)));
    if (this.#shading.width !== side) this.#shading.width = side;
    if (this.#shading.height !== side) this.#shading.height = side;
    const ctx = this.#shading.getContext("2d");
    if (!ctx) return;
    const image = ctx.createImageData(side, side);
    image.data.set(shadeLengths(job.values, job.n, side, side, this.host.palette()));
    ctx.putImageData(image, 0, 0);
  }

  /** Redraws the map in the next idle moment (marker moves, a finished map, a resize). */
  #requestDraw(): void {
    if (this.#drawPending) return;
    this.#drawPending = true;
    idle(() => {
      this.#drawPending = false;
      this.#draw();
    });
  }

  /** What the last draw showed (the map, a0, palette, size, live): a draw that would show the same again is skipped. */
  #drawn: unknown[] = [];

  /**
   * Draws the map and writes its readout — unless they would show what they show already: a drag
   * of anything but a0 leaves both as they are until its next coarse map is complete (a readout's
   * text change lays out the whole side column).
   */
  #draw(): void {
    const job = this.#job;
    const ctx = this.#plot.context();
    const seg = this.#segment();
    if (!ctx || !seg) return;
    const palette = this.host.palette();
    const shown = [job, ...seg.k0.a, palette, this.#plot.width, this.#plot.height, this.host.live()];
    if (shown.every((v, i) => v === this.#drawn[i])) return;
    if (job && palette !== this.#drawn[3]) this.#paintShading(job);
    this.#drawn = shown;
    const current = seg.k0.a;
    const frame = job?.frame ?? { cx: current[0], cy: current[1], half: 1 };
    drawLengthMap(ctx, { width: this.#plot.width, height: this.#plot.height, palette, frame, shading: job ? this.#shading : null, current, minimum: job?.minimum ?? null, exact: !!job?.fine });
    this.#say(job, seg.k0);
  }

  #say(job: ShownMap | null, k0: Knot): void {
    const live = this.host.live();
    if (!job || !job.minimum) {
      setText(this.#readout, "Computing the map…");
      return;
    }
    let mine = NaN;
    try {
      mine = job.length.length(k0.a[0], k0.a[1], live ? YOURS_LIVE : YOURS);
    } catch {
      mine = NaN;
    }
    const more = 100 * (mine / job.minLength - 1);
    const bottom = `${job.fine ? "Bottom of the bowl" : "≈ Bottom (coarse, while you drag)"}: a0 = ${vec(job.minimum)}, length ${num(job.minLength, 6)}.`;
    const yours = `Yours: a0 = ${vec(k0.a)}, length ${num(mine, live ? 4 : 6)}${Number.isFinite(more) ? `, ${more <= 100 * this.tolerance ? `within ${num(100 * this.tolerance, 3)} % of the shortest` : `${num(more, 2)} % longer`}` : ""}.`;
    setText(this.#readout, `${bottom} ${yours}`);
    const name = `${MAP_NAME}. ${yours} ${bottom}`;
    if (this.#canvas.getAttribute("aria-label") !== name) this.#canvas.setAttribute("aria-label", name);
  }

  /** Sets a0 (the segment's start acceleration) to `a`; "input" while scrubbing, "change" at the end. */
  #setA0(a: Vec2, kind: "input" | "change"): void {
    if (this.host.readonly()) return;
    const s = this.host.state();
    const { segment } = shortestSegment(s);
    if (this.host.isLocked({ knot: segment, kind: "a" })) return;
    this.host.commit(setKnotValue(s, segment, "a", a), kind);
  }

  #wirePointer(): void {
    let active = -1;
    const at = (ev: PointerEvent): Vec2 | null => {
      const job = this.#job;
      if (!job) return null;
      const [x, y] = this.#plot.pointer(ev);
      const L = lengthMapLayout(this.#plot.width, this.#plot.height, job.frame);
      const r = L.rect;
      return L.fromPx(Math.min(r.right, Math.max(r.left, x)), Math.min(r.bottom, Math.max(r.top, y)));
    };
    this.#canvas.addEventListener("pointerdown", (ev) => {
      const a = ev.button === 0 ? at(ev) : null;
      if (!a) return;
      active = ev.pointerId;
      this.#canvas.setPointerCapture(ev.pointerId);
      this.#setA0(a, "input");
    });
    this.#canvas.addEventListener("pointermove", (ev) => {
      const a = ev.pointerId === active ? at(ev) : null;
      if (a) this.#setA0(a, "input");
    });
    const end = (ev: PointerEvent): void => {
      if (ev.pointerId !== active) return;
      active = -1;
      this.#setA0(shortestSegment(this.host.state()).k0.a, "change");
    };
    this.#canvas.addEventListener("pointerup", end);
    this.#canvas.addEventListener("pointercancel", end);
  }

  #onKey(ev: KeyboardEvent): void {
    const job = this.#job;
    if (!job) return;
    const a = shortestSegment(this.host.state()).k0.a;
    const step = ((2 * job.frame.half) / (job.n - 1)) * (ev.shiftKey ? 5 : 1);
    const moves: Record<string, Vec2> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    if (ev.key === "Home" && job.minimum) {
      ev.preventDefault();
      this.#setA0(job.minimum, "change");
    } else if (moves[ev.key]) {
      ev.preventDefault();
      this.#setA0([a[0] + moves[ev.key][0], a[1] + moves[ev.key][1]], "change");
    }
  }
}
