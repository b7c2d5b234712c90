import { sameKnot, type Knot } from "../core/index";

/**
 * Values per segment of a chain, kept between calls: segment i's value is reused while its two
 * knots are unchanged by value (t, p, v, a, compared in full) and the key is the same, so
 * dragging one knot of a long chain makes two values again, not all of them.
 */
export class SegmentCache<T> {
  #key = "";
  #cache: { a: Knot; b: Knot; value: T }[] = [];

  /** One value per segment of `knots` (segment i at index i), made by `make(i)` where not kept; a new `key` drops them all. */
  values(key: string, knots: readonly Knot[], make: (i: number) => T): T[] {
    const segs = Math.max(0, knots.length - 1);
    if (key !== this.#key) {
      this.#key = key;
      this.#cache = [];
    }
    this.#cache.length = Math.min(this.#cache.length, segs);
    const out: T[] = [];
    for (let i = 0; i < segs; i++) {
      const a = knots[i], b = knots[i + 1];
      let hit = this.#cache[i];
      if (!hit || !sameKnot(hit.a, a) || !sameKnot(hit.b, b)) hit = this.#cache[i] = { a, b, value: make(i) };
      out.push(hit.value);
    }
    return out;
  }
}
