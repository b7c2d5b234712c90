/**
 * The explaining views (end conditions, the exact power form, exercise 5's map) are collapsible:
 * open by default where the side column stands beside the canvas (it scrolls there, so an open
 * view costs the applet no height), closed by default where it runs below the canvas (a course
 * column, a phone: the applet must stay about a screen tall) and always on `controls="minimal"`.
 * `openByDefault(details)` decides once per view — reading the layout in an idle moment after the
 * applet has started, never in a frame — and after that the reader's choice stands.
 */
const decided = new WeakSet<HTMLDetailsElement>();

/** Layout reads left before the view is given up on (an applet kept out of view, hidden). */
const TRIES = 20;

export function openByDefault(details: HTMLDetailsElement): void {
  if (decided.has(details)) return;
  const root = details.getRootNode();
  if (!(root instanceof ShadowRoot)) return;
  decided.add(details);
  if (root.host.getAttribute("controls") === "minimal") return;
  let tries = TRIES;
  const decide = (): void => {
    const side = details.closest<HTMLElement>(".side");
    const stage = side?.parentElement?.querySelector<HTMLElement>(".stage");
    const s = side?.getBoundingClientRect(), g = stage?.getBoundingClientRect();
    if (!s || !g || s.width === 0 || g.width === 0) {
      if (--tries > 0) later(decide);
      return;
    }
    // beside: the column starts above the stage's bottom (below it, it starts at or under it)
    if (s.top < g.bottom - 1 && !details.open) details.open = true;
  };
  later(decide);
}

function later(fn: () => void): void {
  if (typeof requestIdleCallback === "function") requestIdleCallback(fn, { timeout: 500 });
  else setTimeout(fn, 50);
}
