// DOM helpers shared by the element (src/element) and the standalone page (src/embed): build elements without innerHTML, write text and flags only when they change.
/** Attributes and properties for `h`: strings become attributes, `text` sets textContent. */
export type Props = Record<string, string | number | boolean | undefined>;

/**
 * Creates an element without innerHTML: string/number props become attributes (true → "",
 * false/undefined → omitted), `text` becomes textContent. Children are appended in order.
 */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  children: (Node | string)[] = [],
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (value === undefined || value === false) continue;
    if (key === "text") el.textContent = String(value);
    else el.setAttribute(key, value === true ? "" : String(value));
  }
  for (const child of children) el.append(child);
  return el;
}

/** Sets textContent only when it differs (avoids layout and screen-reader churn). */
export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/**
 * Sets `hidden` or `disabled` only when it differs: writing the same value still reflects to
 * the attribute, which invalidates style and relayouts the tree on every frame.
 */
export function setFlag(el: HTMLElement & { disabled?: boolean }, flag: "hidden" | "disabled", on: boolean): void {
  if (el[flag] !== on) el[flag] = on;
}
