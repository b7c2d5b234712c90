import type { AppState } from "../model/state";

/** What frameFit needs of the applet element: its state API and a frame drawn now. */
interface Measurable extends HTMLElement {
  setState(state: unknown, options?: { history?: "push" | "reset" }): void;
  flush(): number;
}

/**
 * The height (CSS px, rounded up) the embed page (`?embed`: the applet alone, edge to edge) needs
 * in an iframe `column` px wide (the snippet's width="100%" of the column; the frame's border lies
 * outside that): a hidden copy of
 * the applet with `attributes` and `state`, started and drawn at that width on this page (its
 * styles are the frame's), measured and removed. Null when it can't be measured (no element, no
 * layout).
 */
export function frameFit(state: AppState, column: number, attributes: [string, string][] = []): number | null {
  const Element = customElements.get("quintic-hermite-applet");
  if (!Element) return null;
  const box = document.createElement("div");
  box.setAttribute("aria-hidden", "true");
  box.inert = true;
  box.style.cssText = `position:absolute;left:0;top:0;width:${Math.max(1, column)}px;visibility:hidden;pointer-events:none;contain:layout`;
  const copy = new Element() as Measurable;
  for (const [name, value] of attributes) copy.setAttribute(name, value);
  box.append(copy);
  document.body.append(box);
  try {
    copy.setState(state, { history: "reset" });
    copy.flush();
    const height = Math.ceil(copy.getBoundingClientRect().height);
    return height > 0 ? height : null;
  } finally {
    box.remove();
  }
}
