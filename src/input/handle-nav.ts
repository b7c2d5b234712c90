/**
 * Keys that move the focus between the handle buttons (the arrows move the focused handle
 * itself): Page Down / Page Up the next / previous handle in the Tab order, Home / End the first
 * / last. The index of the handle to focus among `count` (focused: `index`), or null for any other
 * key; at either end the focus stays (no wrap).
 */
export function handleNavIndex(count: number, index: number, key: string): number | null {
  if (count <= 0) return null;
  switch (key) {
    case "PageDown":
      return Math.min(count - 1, index + 1);
    case "PageUp":
      return Math.max(0, index - 1);
    case "Home":
      return 0;
    case "End":
      return count - 1;
    default:
      return null;
  }
}
