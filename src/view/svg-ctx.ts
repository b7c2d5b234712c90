import type { Ctx2D } from "./ctx";
import { uiFont } from "./label";
import { approximateTextWidth, fontAttributes, parseFont } from "./svg-font";
import { escapeXml, svgNumber as n } from "./svg-text";

type Paint = string | CanvasGradient | CanvasPattern;

/** The drawing state save() and restore() keep, as on a canvas (the clip included). */
interface DrawState {
  strokeStyle: Paint;
  fillStyle: Paint;
  lineWidth: number;
  lineCap: CanvasLineCap;
  lineJoin: CanvasLineJoin;
  font: string;
  textAlign: CanvasTextAlign;
  textBaseline: CanvasTextBaseline;
  globalAlpha: number;
  lineDashOffset: number;
  dash: number[];
  /** id of the clipPath in effect, or null. */
  clip: string | null;
}

const initialState = (): DrawState => ({
  strokeStyle: "#000000",
  fillStyle: "#000000",
  lineWidth: 1,
  lineCap: "butt",
  lineJoin: "miter",
  font: "10px sans-serif",
  textAlign: "start",
  textBaseline: "alphabetic",
  globalAlpha: 1,
  lineDashOffset: 0,
  dash: [],
  clip: null,
});

/** The checks a canvas makes before it takes a drawing-state value (a rejected value is ignored); the others take any value. */
const CHECKS: Partial<Record<keyof DrawState, (v: number) => boolean>> = {
  lineWidth: (v) => v > 0 && Number.isFinite(v),
  globalAlpha: (v) => v >= 0 && v <= 1,
  lineDashOffset: Number.isFinite,
};

const TAU = 2 * Math.PI;
const ANCHOR: Partial<Record<CanvasTextAlign, string>> = { center: "middle", right: "end", end: "end" };
const BASELINE: Partial<Record<CanvasTextBaseline, string>> = {
  top: "text-before-edge",
  middle: "central",
  bottom: "text-after-edge",
  hanging: "hanging",
  ideographic: "ideographic",
};

const finite = (...xs: number[]): boolean => xs.every(Number.isFinite);

/** The font-family every SvgCtx document names on its root (the UI font's); parsed at first use, not at load. */
let DOCUMENT_FAMILY: string | null = null;

function documentFamily(): string {
  return (DOCUMENT_FAMILY ??= parseFont(uiFont()).family);
}

/**
 * A standalone SVG document: XML declaration, `<svg>` root of width × height px (viewBox from 0, 0,
 * the UI font's family), `<title>`, then `elements` (SvgCtx recordings' elements, or groups of
 * them), one per line.
 */
export function svgDocument(width: number, height: number, title: string, elements: readonly string[]): string {
  const head =
    '<?xml version="1.0" encoding="UTF-8"?>\n' +
    `<svg xmlns="http://www.w3.org/2000/svg" width="${n(width)}" height="${n(height)}" viewBox="0 0 ${n(width)} ${n(height)}" font-family="${escapeXml(documentFamily())}">\n` +
    `<title>${escapeXml(title)}</title>\n`;
  return head + elements.map((e) => e + "\n").join("") + "</svg>\n";
}

/**
 * A recording Ctx2D that turns drawing into SVG elements, in CSS px (y down): each fill or stroke
 * of the current path becomes a <path> (arcs as SVG arcs, full circles as two), fillRect a <rect>,
 * fillText/strokeText a <text> (canvas align and baseline as text-anchor and dominant-baseline),
 * clip a <clipPath> that later elements reference (nested clips intersect). Styles, dashes and
 * globalAlpha become attributes; colours must be strings. Every number goes through svgNumber
 * (finite, ±1e7, 2 decimals), every text through escapeXml; calls with non-finite arguments are
 * ignored as a canvas ignores them. measureText gives only a width, approximate (0.6 em a character);
 * drawImage draws nothing (draw the backdrop itself instead).
 */
export class SvgCtx implements Ctx2D {
  /** The document's font-family (on the root element; text in it names no family of its own). */
  readonly #family = documentFamily();
  #s: DrawState = initialState();
  readonly #stack: DrawState[] = [];
  readonly #body: string[] = [];
  #d: string[] = [];
  /** Whether the path has anything a fill or stroke shows (not just moveTo); it has a current point when `d` isn't empty. */
  #inked = false;
  #cx = 0;
  #cy = 0;
  #sx = 0;
  #sy = 0;
  #clips = 0;

  // The drawing state's properties (all of DrawState but the dash and clip, which have methods),
  // read and written through `s`; see CHECKS.
  declare strokeStyle: Paint;
  declare fillStyle: Paint;
  declare lineWidth: number;
  declare lineCap: CanvasLineCap;
  declare lineJoin: CanvasLineJoin;
  declare font: string;
  declare textAlign: CanvasTextAlign;
  declare textBaseline: CanvasTextBaseline;
  declare globalAlpha: number;
  declare lineDashOffset: number;

  static {
    for (const name of Object.keys(initialState()) as (keyof DrawState)[]) {
      if (name === "dash" || name === "clip") continue;
      const ok = CHECKS[name];
      Object.defineProperty(SvgCtx.prototype, name, {
        get(this: SvgCtx) {
          return this.#s[name];
        },
        set(this: SvgCtx, v: never) {
          if (!ok || ok(v)) (this.#s as unknown as Record<string, unknown>)[name] = v;
        },
      });
    }
  }

  save(): void {
    // A shallow copy: setLineDash replaces the dash array, never changes it in place.
    this.#stack.push({ ...this.#s });
  }

  restore(): void {
    const s = this.#stack.pop();
    if (s) this.#s = s;
  }

  setLineDash(segments: Iterable<number>): void {
    const d = [...segments];
    if (d.every((x) => x >= 0 && Number.isFinite(x))) this.#s.dash = d.length % 2 ? [...d, ...d] : d;
  }

  beginPath(): void {
    this.#d = [];
    this.#inked = false;
  }

  moveTo(x: number, y: number): void {
    if (!finite(x, y)) return;
    this.#d.push(`M${n(x)} ${n(y)}`);
    this.#cx = this.#sx = x;
    this.#cy = this.#sy = y;
  }

  lineTo(x: number, y: number): void {
    if (!finite(x, y)) return;
    if (this.#d.length === 0) return this.moveTo(x, y);
    this.#d.push(`L${n(x)} ${n(y)}`);
    this.#inked = true;
    this.#cx = x;
    this.#cy = y;
  }

  closePath(): void {
    if (this.#d.length === 0) return;
    this.#d.push("Z");
    this.#cx = this.#sx;
    this.#cy = this.#sy;
  }

  rect(x: number, y: number, w: number, h: number): void {
    if (!finite(x, y, w, h)) return;
    this.#d.push(`M${n(x)} ${n(y)}L${n(x + w)} ${n(y)}L${n(x + w)} ${n(y + h)}L${n(x)} ${n(y + h)}Z`);
    this.#inked = true;
    this.#cx = this.#sx = x;
    this.#cy = this.#sy = y;
  }

  /** Canvas arc semantics: a line from the current point to the start, then clockwise (or anticlockwise) from a0 to a1; a sweep ≥ 2π is a full circle. */
  arc(x: number, y: number, r: number, a0: number, a1: number, anticlockwise = false): void {
    if (!finite(x, y, r, a0, a1) || r < 0) return;
    // The sweep in the arc's own direction, reduced into [0, 2π) unless it is a full turn or more.
    const dir = anticlockwise ? -1 : 1;
    const turn = dir * (a1 - a0);
    const sweep = dir * (turn >= TAU ? TAU : ((turn % TAU) + TAU) % TAU);
    const at = (a: number): [number, number] => [x + r * Math.cos(a), y + r * Math.sin(a)];
    const [bx, by] = at(a0);
    if (this.#d.length === 0) this.moveTo(bx, by);
    else if (Math.abs(bx - this.#cx) + Math.abs(by - this.#cy) > 1e-9) this.lineTo(bx, by);
    if (sweep === 0 || r === 0) return;
    const flag = sweep > 0 ? 1 : 0;
    const arcTo = (a: number, large: number): void => {
      const [ex, ey] = at(a);
      this.#d.push(`A${n(r)} ${n(r)} 0 ${large} ${flag} ${n(ex)} ${n(ey)}`);
      this.#cx = ex;
      this.#cy = ey;
    };
    if (Math.abs(sweep) >= TAU) {
      arcTo(a0 + sweep / 2, 0);
      arcTo(a0, 0);
    } else {
      arcTo(a0 + sweep, Math.abs(sweep) > Math.PI ? 1 : 0);
    }
    this.#inked = true;
  }

  fill(): void {
    if (!this.#inked) return;
    this.#body.push(`<path d="${this.#d.join("")}" fill="${this.#paint(this.#s.fillStyle)}"${this.#common()}/>`);
  }

  stroke(): void {
    if (!this.#inked) return;
    this.#body.push(`<path d="${this.#d.join("")}" fill="none"${this.#strokeAttributes()}${this.#common()}/>`);
  }

  fillRect(x: number, y: number, w: number, h: number): void {
    if (!finite(x, y, w, h) || w === 0 || h === 0) return;
    // A negative width or height extends the rectangle left or up, as on a canvas.
    this.#body.push(`<rect x="${n(Math.min(x, x + w))}" y="${n(Math.min(y, y + h))}" width="${n(Math.abs(w))}" height="${n(Math.abs(h))}" fill="${this.#paint(this.#s.fillStyle)}"${this.#common()}/>`);
  }

  fillText(text: string, x: number, y: number): void {
    this.#text(text, x, y, ` fill="${this.#paint(this.#s.fillStyle)}"`);
  }

  strokeText(text: string, x: number, y: number): void {
    this.#text(text, x, y, ` fill="none"${this.#strokeAttributes()}`);
  }

  /** Only the width (the one metric the view reads), approximate: see the class doc. */
  measureText(text: string): TextMetrics {
    return { width: approximateTextWidth(String(text), parseFont(this.#s.font)) } as TextMetrics;
  }

  /** Clips later drawing to the current path (within this save level), intersected with any clip in effect. */
  clip(): void {
    const id = `clip${++this.#clips}`;
    const outer = this.#s.clip ? ` clip-path="url(#${this.#s.clip})"` : "";
    this.#body.push(`<clipPath id="${id}"${outer}><path d="${this.#d.join("")}"/></clipPath>`);
    this.#s.clip = id;
  }

  /** Draws nothing: a recording has no pixels to copy (see the class doc). */
  drawImage(): void {}

  /** The elements recorded so far, one per line. */
  elements(): string[] {
    return [...this.#body];
  }

  /**
   * The recording as a standalone SVG document: XML declaration, `<svg>` root of width × height px
   * (viewBox from 0, 0), `<title>`, then the elements in drawing order.
   */
  document(width: number, height: number, title: string): string {
    return svgDocument(width, height, title, this.#body);
  }

  #paint(p: Paint): string {
    return escapeXml(typeof p === "string" ? p : "#000000");
  }

  #strokeAttributes(): string {
    const s = this.#s;
    let out = ` stroke="${this.#paint(s.strokeStyle)}" stroke-width="${n(s.lineWidth)}"`;
    if (s.lineCap !== "butt") out += ` stroke-linecap="${s.lineCap}"`;
    out += s.lineJoin !== "miter" ? ` stroke-linejoin="${s.lineJoin}"` : ' stroke-miterlimit="10"';
    if (s.dash.some((x) => x > 0)) {
      out += ` stroke-dasharray="${s.dash.map(n).join(" ")}"`;
      if (s.lineDashOffset !== 0) out += ` stroke-dashoffset="${n(s.lineDashOffset)}"`;
    }
    return out;
  }

  /** Opacity and clip, common to every element. */
  #common(): string {
    const s = this.#s;
    return (s.globalAlpha < 1 ? ` opacity="${n(s.globalAlpha)}"` : "") + (s.clip ? ` clip-path="url(#${s.clip})"` : "");
  }

  #text(text: string, x: number, y: number, paint: string): void {
    if (!finite(x, y) || text === "") return;
    const s = this.#s;
    const anchor = ANCHOR[s.textAlign];
    const baseline = BASELINE[s.textBaseline];
    const attrs =
      `x="${n(x)}" y="${n(y)}"${fontAttributes(parseFont(s.font), this.#family)}` +
      (anchor ? ` text-anchor="${anchor}"` : "") +
      (baseline ? ` dominant-baseline="${baseline}"` : "");
    this.#body.push(`<text ${attrs}${paint}${this.#common()}>${escapeXml(String(text))}</text>`);
  }
}
