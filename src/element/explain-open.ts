/**
 * The explaining views (end conditions, the exact power form, exercise 5's map) are collapsible:
 * open by default, closed by default on `controls="minimal"` (a slide or a course column, where
 * the applet must stay short). `openByDefault(details)` decides once, the first time it is called
 * with the details in the applet's shadow root; after that the reader's choice stands.
 */
const decided = new WeakSet<HTMLDetailsElement>();

export function openByDefault(details: HTMLDetailsElement): void {
  if (decided.has(details)) return;
  const root = details.getRootNode();
  if (!(root instanceof ShadowRoot)) return;
  decided.add(details);
  details.open = root.host.getAttribute("controls") !== "minimal";
}
