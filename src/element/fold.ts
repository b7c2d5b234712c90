import { h } from "../dom/elements";

/** sessionStorage key prefix of a remembered section state. */
const KEY = "qh-fold:";

/**
 * Wraps a side panel in a collapsible section: `<details class="fold">` whose `<summary>` holds
 * the panel's own h3 (moved, so a caption the panel rewrites stays live), or a new h3 `name`.
 * `open` is the default; the reader's choice is remembered (see Folds).
 */
export function fold(name: string, content: HTMLElement[], open: boolean): HTMLDetailsElement {
  const head = content[content.length - 1].querySelector<HTMLElement>(":scope > h3") ?? h("h3", { text: name });
  const details = h("details", { class: "fold" }, [h("summary", {}, [head]), ...content]);
  details.dataset.name = name;
  details.open = open;
  return details;
}

/**
 * Remembers which sections a reader opened, per applet (by the element's id, else its position
 * among the page's applets) for the tab's session; restores them on connect.
 */
export class Folds {
  constructor(private readonly folds: HTMLDetailsElement[], private readonly side: HTMLElement) {
    for (const f of folds) f.addEventListener("toggle", () => this.#store(f));
  }

  #key(f: HTMLDetailsElement): string | null {
    const host = (this.side.getRootNode() as ShadowRoot).host;
    if (!host?.isConnected) return null;
    const id = host.id || String([...document.querySelectorAll(host.localName)].indexOf(host));
    return `${KEY}${location.pathname}#${id}:${f.dataset.name}`;
  }

  #store(f: HTMLDetailsElement): void {
    const key = this.#key(f);
    try {
      if (key) sessionStorage.setItem(key, f.open ? "1" : "0");
    } catch {
      /* storage may be off (sandboxed frame, privacy mode): the choice lasts for the page */
    }
  }

  /** Opens or closes each section as the reader last left it in this tab. */
  restore(): void {
    for (const f of this.folds) {
      const key = this.#key(f);
      let v: string | null = null;
      try {
        v = key ? sessionStorage.getItem(key) : null;
      } catch {
        v = null;
      }
      if (v !== null && f.open !== (v === "1")) f.open = v === "1";
    }
  }
}
