import { isPrinting, onPrintChange, PRINT_DPR } from "./print-media";

/**
 * A canvas whose backing store follows its CSS box × devicePixelRatio (via ResizeObserver),
 * so drawing stays sharp on high-DPI screens. `onResize` is called when the size changes. While
 * the page prints, it follows the print layout's box (re-measured when printing starts and ends:
 * no ResizeObserver runs then) at PRINT_DPR or more.
 */
export class SizedCanvas {
  /** CSS px size of the canvas box. */
  width = 0;
  height = 0;
  dpr = 1;
  #observer: ResizeObserver | null = null;
  #unprint: (() => void) | null = null;

  constructor(readonly canvas: HTMLCanvasElement, private readonly onResize: () => void) {}

  /**
   * Starts observing; call when the element is connected. With `measureNow` false the first size
   * comes from the ResizeObserver alone (a canvas whose column waits to be laid out: reading its
   * size now would lay the column out).
   */
  connect(measureNow = true): void {
    if (this.#observer) return;
    this.#observer = new ResizeObserver(() => this.measure());
    this.#observer.observe(this.canvas);
    // A deck rescales its slides on a window resize: the box stays, its on-screen scale changes.
    globalThis.addEventListener?.("resize", this.#remeasure);
    this.#unprint = onPrintChange(this.#remeasure);
    if (measureNow) this.measure();
  }

  readonly #remeasure = (): void => this.measure();

  /** Stops observing; call when the element is disconnected. */
  disconnect(): void {
    this.#observer?.disconnect();
    this.#observer = null;
    globalThis.removeEventListener?.("resize", this.#remeasure);
    this.#unprint?.();
    this.#unprint = null;
  }

  /** Re-reads the CSS size and device pixel ratio; resizes the backing store when they changed. */
  measure(): void {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    // Crisp at the on-screen scale: a slide scaled up by a CSS transform or zoom needs more pixels.
    const shown = this.canvas.getBoundingClientRect().width;
    const scale = w > 0 && shown > 0 ? shown / w : 1;
    const screen = Math.min(4, Math.max(1, (globalThis.devicePixelRatio || 1) * Math.max(1, scale)));
    const printing = isPrinting();
    const dpr = printing ? Math.max(PRINT_DPR, screen) : screen;
    // Printed, Chromium draws a canvas drawn for print as vector graphics, and squeezes the picture
    // when the backing store is larger than the box × dpr (a 582.75 px box with 583 × 2 rows printed
    // 565 px tall): so the box's own fractional size (its used width and height), rounded down.
    const used = printing ? getComputedStyle(this.canvas) : null;
    const px = (css: number, exact: string | undefined): number => Math.max(1, used ? Math.floor((parseFloat(exact ?? "") || css) * dpr) : Math.round(css * dpr));
    const [bw, bh] = [px(w, used?.width), px(h, used?.height)];
    if (w === this.width && h === this.height && dpr === this.dpr && bw === this.canvas.width && bh === this.canvas.height) return;
    this.width = w;
    this.height = h;
    this.dpr = dpr;
    this.canvas.width = bw;
    this.canvas.height = bh;
    this.onResize();
  }

  /** A 2D context with the CSS-px transform set, or null when the canvas has no size. */
  context(): CanvasRenderingContext2D | null {
    if (this.width <= 0 || this.height <= 0) return null;
    const ctx = this.canvas.getContext("2d");
    if (!ctx) return null;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    return ctx;
  }

  /**
   * Pointer position in CSS px relative to the canvas content box (borders subtracted), mapped
   * through the on-screen scale: a CSS transform or zoom on an ancestor (a slide deck) scales
   * getBoundingClientRect but not the canvas's own box, so divide by their ratio.
   */
  pointer(ev: { clientX: number; clientY: number }): [number, number] {
    const c = this.canvas;
    const rect = c.getBoundingClientRect();
    const sx = c.offsetWidth > 0 && rect.width > 0 ? rect.width / c.offsetWidth : 1;
    const sy = c.offsetHeight > 0 && rect.height > 0 ? rect.height / c.offsetHeight : 1;
    return [(ev.clientX - rect.left) / sx - c.clientLeft, (ev.clientY - rect.top) / sy - c.clientTop];
  }
}
