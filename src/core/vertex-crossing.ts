/**
 * Self-crossings of a polyline through one of its vertices, which a test for proper crossings
 * of two pieces (strictly opposite sides both ways) cannot see: e.g. a figure-8 whose crossing
 * is exactly at a sample point (knots are sampled exactly, so this is not a rare case).
 */

/** A crossing found at a vertex: the two times, t0 < t1, and the point. */
export interface VertexCrossing {
  t0: number;
  t1: number;
  x: number;
  y: number;
}

/**
 * The vertex crossing with the smallest (t0, t1), or null. `pts` holds n points x, y
 * interleaved at times `ts`; `candidates(x, y)` lists the pieces (k: pts[k] → pts[k+1]) whose
 * grid cell holds (x, y) (each piece's box grown by `delta`). `delta` is the rounding margin:
 * points closer than it are one point, and a side decided by less is no side. The polyline is
 * treated as closed when its first and last points are within `delta` (they are then one
 * vertex, with neighbours n − 2 and 1). At vertex v = P:
 * - if P lies within `delta` of the inside of a non-adjacent piece k, it is a crossing when v's
 *   neighbours lie on opposite sides of piece k's line, each farther than `delta`;
 * - if P is within `delta` of another vertex w (the start of a non-adjacent piece), it is a
 *   crossing when v's neighbours lie clearly in the two different sectors cut by w's two pieces.
 * Touching (both neighbours on one side) and degenerate contacts (a neighbour within `delta` of
 * the other path, as where a curve retraces itself and rounding alone decides the side) are
 * not crossings.
 */
export function vertexCrossing(
  pts: Float64Array, n: number, ts: Float64Array, candidates: (x: number, y: number) => readonly number[], delta: number,
): VertexCrossing | null {
  const near = (i: number, x: number, y: number): boolean => Math.abs(pts[2 * i] - x) <= delta && Math.abs(pts[2 * i + 1] - y) <= delta;
  const closed = n > 3 && near(0, pts[2 * n - 2], pts[2 * n - 1]);
  const prev = (v: number): number => (v > 0 ? v - 1 : closed ? n - 2 : -1);
  const next = (v: number): number => (v < n - 1 ? v + 1 : -1);
  const isVertex = (v: number): boolean => v > 0 && v < n - 1 ? true : closed && v === 0;
  // |ab| · (signed distance of c from line ab)
  const orient = (a: number, b: number, c: number): number =>
    (pts[2 * b] - pts[2 * a]) * (pts[2 * c + 1] - pts[2 * a + 1]) - (pts[2 * b + 1] - pts[2 * a + 1]) * (pts[2 * c] - pts[2 * a]);
  let best: VertexCrossing | null = null;
  const offer = (ta: number, tb: number, x: number, y: number): void => {
    const t0 = Math.min(ta, tb), t1 = Math.max(ta, tb);
    if (best === null || t0 < best.t0 || (t0 === best.t0 && t1 < best.t1)) best = { t0, t1, x, y };
  };
  for (let v = 0; v < n - 1; v++) {
    if (!isVertex(v)) continue;
    const pv = prev(v), nv = next(v);
    const px = pts[2 * v], py = pts[2 * v + 1];
    for (const k of candidates(px, py)) {
      // pieces touching v (k = pv, v; for the junction also n − 2 and 0) are adjacent
      if (k === v || k === pv || k + 1 === v || (closed && v === 0 && (k === 0 || k === n - 2))) continue;
      if (near(k, px, py)) {
        if (isVertex(k) && sectorsDiffer(pts, delta, k, prev(k), next(k), pv, nv)) offer(ts[v], ts[k], px, py);
        continue;
      }
      if (near(k + 1, px, py)) continue; // the start of piece k + 1: seen there
      const ax = pts[2 * k], ay = pts[2 * k + 1], bx = pts[2 * k + 2], by = pts[2 * k + 3];
      const ab = Math.hypot(bx - ax, by - ay), margin = delta * ab;
      if (Math.abs(orient(k, k + 1, v)) > margin) continue;
      const along = (px - ax) * (bx - ax) + (py - ay) * (by - ay);
      if (!(along > 0 && along < ab * ab)) continue;
      const s1 = orient(k, k + 1, pv), s2 = orient(k, k + 1, nv);
      if (s1 * s2 < 0 && Math.abs(s1) > margin && Math.abs(s2) > margin) {
        offer(ts[v], ts[k] + (along / (ab * ab)) * (ts[k + 1] - ts[k]), px, py);
      }
    }
  }
  return best;
}

/**
 * Whether points pts[c1] and pts[c2] lie clearly in different sectors around P = pts[w] cut by
 * the rays to pts[r1] and pts[r2]: false if a point lies within `delta` of a ray's line, or the
 * two rays nearly coincide (sides are then rounding noise).
 */
function sectorsDiffer(pts: Float64Array, delta: number, w: number, r1: number, r2: number, c1: number, c2: number): boolean {
  const px = pts[2 * w], py = pts[2 * w + 1];
  const vx = (i: number): number => pts[2 * i] - px, vy = (i: number): number => pts[2 * i + 1] - py;
  const cr = (i: number, j: number): number => vx(i) * vy(j) - vy(i) * vx(j);
  // point j within delta of the line along ray i; a ray shorter than delta has no direction
  const onLine = (i: number, j: number): boolean => !(Math.abs(cr(i, j)) > delta * Math.hypot(vx(i), vy(i)));
  if (!(Math.hypot(vx(r1), vy(r1)) > delta && Math.hypot(vx(r2), vy(r2)) > delta)) return false;
  if (onLine(r1, c1) || onLine(r1, c2) || onLine(r2, c1) || onLine(r2, c2) || (onLine(r1, r2) && vx(r1) * vx(r2) + vy(r1) * vy(r2) > 0)) return false;
  const turn = cr(r1, r2);
  // inside the counter-clockwise sweep from ray r1 to ray r2
  const inside = (q: number): boolean =>
    turn > 0 ? cr(r1, q) > 0 && cr(q, r2) > 0 : !(cr(r2, q) > 0 && cr(q, r1) > 0);
  return inside(c1) !== inside(c2);
}
