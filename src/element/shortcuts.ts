import { h } from "../dom/elements";
import { checkbox, toolButton, type Layout } from "./layout";
import { readerPref, setReaderPref } from "./reader-pref";

/** localStorage key: "1" when the reader turned single-key shortcuts off (WCAG 2.1.4), for every applet. */
const OFF_KEY = "qh-shortcuts-off";

/** Whether the reader turned the single-key shortcuts off (remembered where storage allows; else for the page; read when first asked, not at load). */
let off: boolean | null = null;

function shortcutsOff(): boolean {
  return (off ??= readerPref(OFF_KEY));
}

/** The single-key shortcuts, in the order the list shows them: key (as KeyboardEvent.key), how it reads, what it does. */
export const SHORTCUTS: readonly { key: string; label: string; what: string }[] = [
  { key: "?", label: "?", what: "this list" },
  { key: "h", label: "H", what: "Hear curve (again: stop)" },
  { key: "H", label: "Shift+H", what: "Hear the basis functions, each H_i as a sweep" },
  { key: "d", label: "D", what: "the description of the curve" },
  { key: "q", label: "Q", what: "the handles (then Page Up / Page Down for the previous / next handle)" },
  { key: "t", label: "T", what: "the t slider (Page Up / Page Down: the previous / next named point)" },
  { key: "f", label: "F", what: "Fit: frame the curve and its handles" },
  { key: "p", label: "P", what: "Play / Pause" },
  { key: "k", label: "K", what: "a chain: a new knot at the t cursor (as a double click on the curve)" },
  { key: "e", label: "E", what: "Exercises: the presets" },
  { key: "1", label: "1", what: "Exercise 1: through six points" },
  { key: "3", label: "3", what: "Exercise 3: time interval" },
  { key: "5", label: "5", what: "Exercise 5: shortest curve" },
];

/** The keys that need a focused part (not shortcuts, listed in the same dialog). */
const CONTEXT_KEYS: readonly [string, string][] = [
  ["On a handle", "arrows move it (Shift: ×10, Alt: ÷10); Page Up / Page Down: previous / next handle; Home / End: first / last; Delete: remove a chain's knot"],
  ["On the canvas", "arrows pan, + and − zoom; click a handle, then click where it should go (Escape puts it down)"],
  ["On the t slider", "arrows step; Home / End: start / end; Page Up / Page Down: previous / next knot, extreme, turning point, cusp or crossing"],
  ["Anywhere", "Ctrl+Z undo, Ctrl+Shift+Z redo, Escape cancels a drag or stops the sound"],
];

/** What the shortcuts do, given by the applet. */
export interface ShortcutActions {
  /** Brings every panel up to date, closed ones too (builds the Exercises sections). */
  flush(): void;
  /** Starts or stops the audio trace. */
  hear(kind: "curve" | "basis"): void;
  /** Piecewise mode: splits the segment at the t cursor. */
  split(): void;
}

/** Whether a key typed at this target is the control's own (text, lists, a dialog): no shortcut then. */
function ownsKeys(target: EventTarget | undefined): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (target.closest("dialog")) return true;
  return target instanceof HTMLInputElement && !["checkbox", "radio", "range", "button"].includes(target.type);
}

/**
 * Single-key shortcuts inside the applet (none with Ctrl, Alt or ⌘; none while a text field or
 * list has the focus) and the "Keyboard shortcuts" dialog that lists them, with the keys of each
 * focused part, and a checkbox that turns them off (WCAG 2.1.4, remembered for every applet).
 * Each shortcut opens its section if closed and moves the focus, or presses a toolbar button.
 */
export class Shortcuts {
  /** The list, built the first time it opens (a closed dialog has no reader and no size). */
  #dialog: HTMLDialogElement | null = null;
  readonly #enabled = checkbox("Single-key shortcuts (letters, digits, ?)");
  #opener: HTMLElement | null = null;

  readonly #root: HTMLElement;

  constructor(private readonly layout: Layout, private readonly actions: ShortcutActions) {
    this.#root = layout.root;
    this.#root.addEventListener("keydown", (ev) => this.#onKey(ev));
  }

  #build(): HTMLDialogElement {
    const close = toolButton("Close");
    const rows = (pairs: readonly [string, string][]): HTMLTableRowElement[] => pairs.map(([k, v]) => h("tr", {}, [h("th", { scope: "row", text: k }), h("td", { text: v })]));
    const dialog = h("dialog", { class: "shortcuts", "aria-labelledby": "shortcuts-title" }, [
      h("h2", { id: "shortcuts-title", text: "Keyboard shortcuts" }),
      h("table", {}, [h("caption", { class: "sr-only", text: "Single keys, while the focus is in the applet" }), h("tbody", {}, rows(SHORTCUTS.map((s) => [s.label, s.what])))]),
      h("h3", { text: "Keys of the focused part" }),
      h("table", {}, [h("tbody", {}, rows(CONTEXT_KEYS))]),
      this.#enabled.label,
      h("div", { class: "ex-buttons" }, [close]),
    ]);
    this.#enabled.input.addEventListener("change", () => this.#remember(!this.#enabled.input.checked));
    close.addEventListener("click", () => dialog.close());
    dialog.addEventListener("close", () => this.#opener?.isConnected && this.#opener.focus({ preventScroll: false }));
    this.#root.append(dialog);
    return dialog;
  }

  #remember(value: boolean): void {
    off = value;
    setReaderPref(OFF_KEY, value);
  }

  /** Opens the list (focus inside; Escape or Close returns it where it was). */
  open(): void {
    const dialog = (this.#dialog ??= this.#build());
    if (dialog.open) return;
    this.#opener = deepActive(this.#root);
    this.#enabled.input.checked = !shortcutsOff();
    dialog.showModal();
  }

  #onKey(ev: KeyboardEvent): void {
    if (ev.defaultPrevented || ev.ctrlKey || ev.metaKey || ev.altKey || ev.isComposing || shortcutsOff()) return;
    if (ownsKeys(ev.composedPath()[0])) return;
    const key = SHORTCUTS.find((s) => s.key === ev.key)?.key;
    if (key === undefined) return;
    ev.preventDefault();
    const a = this.actions;
    if (key === "?") this.open();
    else if (key === "h" || key === "H") a.hear(key === "h" ? "curve" : "basis");
    else if (key === "d") this.#focusIn("Description and sound", ".describe-summary");
    else if (key === "t") this.#focusIn("Cursor", 'input[aria-label="t"]');
    else if (key === "e") this.#focusIn("Exercises", ".ex-presets select");
    else if (key === "1" || key === "3" || key === "5") this.#focusIn("Exercises", `.${{ 1: "ex-six", 3: "ex-interval", 5: "ex-shortest" }[key]} :is(input, button, select):not(:disabled)`);
    else if (key === "k") this.layout.piecewiseToggle.checked && a.split();
    else if (key === "q") this.#press(this.layout.stage.querySelector<HTMLElement>("button.handle:not(.obstacle)"), false);
    else this.#press(key === "f" ? this.layout.fit : this.layout.play, true);
  }

  /** Opens the side section `name` (a closed one is built first) and focuses its first `selector`. */
  #focusIn(name: string, selector: string): void {
    const fold = this.layout.side.querySelector<HTMLDetailsElement>(`details.fold[data-name="${name}"]`);
    if (!fold || fold.hidden) return;
    fold.open = true;
    this.actions.flush();
    this.#press(fold.querySelector<HTMLElement>(selector), false);
  }

  /** Focuses `el` (and clicks it, for a button), scrolling it into view. */
  #press(el: HTMLElement | null, click: boolean): void {
    if (!el || (el as HTMLButtonElement).disabled) return;
    if (click) el.click();
    else {
      el.focus({ preventScroll: true });
      el.scrollIntoView({ block: "nearest" });
    }
  }
}

/** The focused element inside `root`'s tree, else null. */
function deepActive(root: HTMLElement): HTMLElement | null {
  const shadow = root.getRootNode() as ShadowRoot | Document;
  const el = shadow.activeElement;
  return el instanceof HTMLElement && root.contains(el) ? el : null;
}
