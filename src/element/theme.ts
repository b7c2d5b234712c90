import { darkPalette, forcedPalette, lightPalette, type Palette, type SystemColors } from "../view/palette";
import type { Theme } from "../model/attributes";
import { isPrinting, onPrintChange } from "./print-media";

/**
 * The applet's colours: the `theme` attribute's choice (light, dark, or auto — the reader's
 * system scheme, followed live while connected), as a palette for the canvas and as CSS custom
 * properties on the shadow root's top element for the controls. Printed, it is light (paper).
 */
export class ThemeColors {
  #query: MediaQueryList | null = null;
  /** Forced colours (Windows High Contrast): the canvases then draw in the user's system colours. */
  #forcedQuery: MediaQueryList | null = null;
  #forced: Palette | null = null;
  /** The host page's scheme (pageTheme), read when the colours are applied, not per frame. */
  #page: Theme = "light";
  /** Between connect and disconnect: apply() reads the page's scheme (a style recalc) only then. */
  #connected = false;
  #unprint: (() => void) | null = null;

  constructor(private readonly root: HTMLElement, private readonly theme: () => Theme | null, private readonly onChange: () => void) {}

  /** Starts following the system scheme and applies the colours. */
  connect(): void {
    this.#query = globalThis.matchMedia?.("(prefers-color-scheme: dark)") ?? null;
    this.#query?.addEventListener("change", this.onChange);
    this.#forcedQuery = globalThis.matchMedia?.("(forced-colors: active)") ?? null;
    this.#forcedQuery?.addEventListener("change", this.onChange);
    this.#connected = true;
    this.#unprint = onPrintChange(this.onChange);
    this.apply();
  }

  /** Stops following the system scheme. */
  disconnect(): void {
    this.#query?.removeEventListener("change", this.onChange);
    this.#query = null;
    this.#forcedQuery?.removeEventListener("change", this.onChange);
    this.#forcedQuery = null;
    this.#connected = false;
    this.#unprint?.();
    this.#unprint = null;
  }

  /**
   * Whether the dark palette is in use. No `theme` attribute: the host page's own colour scheme
   * decides (see pageTheme, as of the last apply), so a light course page gets a light applet
   * whatever the OS says. Never while printing.
   */
  get dark(): boolean {
    if (isPrinting()) return false;
    const theme = this.theme() ?? this.#page;
    return theme === "dark" || (theme === "auto" && !!this.#query?.matches);
  }

  /** The canvas palette in use. */
  get palette(): Palette {
    return this.#forced ?? (this.dark ? darkPalette : lightPalette);
  }

  /**
   * Writes the palette onto the root element as CSS custom properties and toggles its `dark`
   * class; does nothing until connect (an applet waiting to start forces no style recalc).
   */
  apply(): void {
    if (!this.#connected) return;
    this.#page = pageTheme(this.root);
    this.#forced = this.#forcedQuery?.matches ? forcedPalette(systemColors(this.root)) : null;
    const p = this.palette;
    const dark = this.dark;
    this.root.classList.toggle("dark", dark);
    const vars: Record<string, string> = {
      "--qh-bg": p.background,
      "--qh-canvas": p.background,
      "--qh-fg": p.text,
      "--qh-muted": p.textMuted,
      "--qh-position": p.position,
      "--qh-velocity": p.velocity,
      "--qh-acceleration": p.acceleration,
      "--qh-focus": p.focus,
      "--qh-warning": p.warning,
      "--qh-septic": p.septic,
      "--qh-accent": p.focus,
      "--qh-border": dark ? "#3a4350" : "#d5dae1",
      "--qh-border-strong": dark ? "#5b6675" : "#9aa4b1",
      "--qh-panel": dark ? "#181c22" : "#f6f8fa",
      "--qh-alert-bg": dark ? "#3b1d1d" : "#fff1f0",
    };
    for (const [k, v] of Object.entries(vars)) this.root.style.setProperty(k, v);
  }
}

/** The system colours as resolved inside `root` (a probe exempt from forced colours, so its own colour is the one asked for). */
function systemColors(root: HTMLElement): SystemColors {
  const probe = document.createElement("span");
  probe.style.cssText = "position:absolute;forced-color-adjust:none";
  root.append(probe);
  const read = (name: string): string => {
    probe.style.color = name;
    return getComputedStyle(probe).color;
  };
  const c = { canvas: read("Canvas"), canvasText: read("CanvasText"), grayText: read("GrayText"), highlight: read("Highlight"), linkText: read("LinkText"), activeText: read("ActiveText") };
  probe.remove();
  return c;
}

/**
 * The theme the page asks for at `el`: its computed `color-scheme`, else its
 * `<meta name="color-scheme">`, else light (what a browser shows a page that says nothing).
 * "light" or "dark" alone, or "auto" when the page offers both (it follows the system).
 */
export function pageTheme(el: Element): Theme {
  const css = el.isConnected ? getComputedStyle(el).colorScheme : "";
  const said = /light|dark/.test(css) ? css : (document.querySelector<HTMLMetaElement>('meta[name="color-scheme"]')?.content ?? "");
  const light = /light/.test(said);
  const dark = /dark/.test(said);
  return dark ? (light ? "auto" : "dark") : "light";
}
