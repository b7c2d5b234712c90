/**
 * Follows which of `targets` are scrolled out of view (by the page or a scrolling ancestor) in
 * `away`, and calls `entered(target)` for each that comes into view; null (nothing followed,
 * `away` stays empty) where there is no IntersectionObserver.
 */
export function followOutOfView(targets: Iterable<Element>, away: Set<Element>, entered: (target: Element) => void): IntersectionObserver | null {
  if (typeof IntersectionObserver === "undefined") return null;
  const observer = new IntersectionObserver((entries) => {
    for (const e of entries) e.isIntersecting ? (away.delete(e.target), entered(e.target)) : away.add(e.target);
  });
  for (const t of targets) observer.observe(t);
  return observer;
}
