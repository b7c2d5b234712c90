import { h } from "./elements";

/** A button of a note: its text, and what it does. */
export interface NoteAction {
  text: string;
  run: () => void;
}

/** What saved-work code says to the reader: a message with optional buttons, or nothing. */
export interface Notice {
  show(message: string, actions?: NoteAction[]): void;
  hide(): void;
}

/**
 * A one-line note about saved work inside `root` (which gives its role, e.g. status): a message
 * and up to a few buttons (class `buttonClass`), or hidden. Rewritten only when it changes, so a
 * screen reader announces it once.
 */
export class WorkNote implements Notice {
  #shown = "";
  /** The message and button texts shown, to skip rewriting the same note. */
  #key = "";

  readonly #buttonClass: string;

  constructor(readonly root: HTMLElement, buttonClass: string) {
    this.#buttonClass = buttonClass;
  }

  /** The message shown ("" when hidden). */
  get message(): string {
    return this.#shown;
  }

  show(message: string, actions: NoteAction[] = []): void {
    const key = [message, ...actions.map((a) => a.text)].join("\n");
    if (!this.root.hidden && key === this.#key) return;
    this.#shown = message;
    this.#key = key;
    const buttons = actions.map((a) => {
      const b = h("button", { type: "button", class: this.#buttonClass, text: a.text });
      b.addEventListener("click", () => a.run());
      return b;
    });
    this.root.replaceChildren(h("span", { text: message }), ...buttons.flatMap((b) => [" ", b]));
    this.root.hidden = false;
  }

  hide(): void {
    if (this.root.hidden && this.#shown === "") return;
    this.#shown = "";
    this.#key = "";
    this.root.hidden = true;
    this.root.replaceChildren();
  }
}
