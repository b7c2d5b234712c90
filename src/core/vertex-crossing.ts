/**
 * Self-crossings of a polyline through one of its vertices, which a test for proper crossings
 * of two pieces (strictly opposite sides both ways) cannot see: e.g. a figure-8 whose crossing
 * is exactly at a sample point (knots are sampled exactly, so this is not a rare case).
 */

/** Smallest angle (rad) between two directions at a vertex for their sides to count. */
const ANGLE_MARGIN = 1e-8;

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
 * grid cell holds (x, y). The polyline is treated as closed when its first and last points are
 * equal (they are then one vertex, with neighbours n − 2 and 1). At vertex v = P:
 * - if P lies strictly inside a non-adjacent piece k, it is a crossing when v's neighbours lie
 *   strictly on opposite sides of piece k's line;
 * - if P equals another vertex w (the start of a non-adjacent piece), it is a crossing when v's
 *   neighbours lie strictly in the two different sectors cut by w's two pieces.
 * Touching (both neighbours on one side) and degenerate contacts (a neighbour on the other path,
 * or within 1e-8 rad of its direction, as where a curve retraces itself and rounding alone
 * decides the side) are not crossings.
 */
export function vertexCrossing(
  pts: Float64Array, n: number, ts: Float64Array, candidates: (x: number, y: number) => readonly number[],
): VertexCrossing | null {
  const closed = n > 3 && pts[0] === pts[2 * n - 2] && pts[1] === pts[2 * n - 1];
  const prev = (v: number): number => (v > 0 ? v - 1 : closed ? n - 2 : -1);
  const next = (v: number): number => (v < n - 1 ? v + 1 : -1);
  const isVertex = (v: number): boolean => v > 0 && v < n - 1 ? true : closed && v === 0;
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
      const ax = pts[2 * k], ay = pts[2 * k + 1], bx = pts[2 * k + 2], by = pts[2 * k + 3];
      if (ax === px && ay === py) {
        if (!isVertex(k)) continue;
        if (sectorsDiffer(pts, k, prev(k), next(k), pv, nv)) offer(ts[v], ts[k], px, py);
        continue;
      }
      if ((bx === px && by === py) || orient(k, k + 1, v) !== 0) continue;
      const along = (px - ax) * (bx - ax) + (py - ay) * (by - ay);
      if (!(along > 0 && along < (bx - ax) ** 2 + (by - ay) ** 2)) continue;
      const ab = Math.hypot(bx - ax, by - ay);
      const clear = (q: number, o: number): boolean =>
        Math.abs(o) > ANGLE_MARGIN * ab * Math.hypot(pts[2 * q] - px, pts[2 * q + 1] - py);
      const s1 = orient(k, k + 1, pv), s2 = orient(k, k + 1, nv);
      if (s1 * s2 < 0 && clear(pv, s1) && clear(nv, s2)) {
        const f = along / ((bx - ax) ** 2 + (by - ay) ** 2);
        offer(ts[v], ts[k] + f * (ts[k + 1] - ts[k]), px, py);
      }
    }
  }
  return best;
}

/**
 * Whether points pts[c1] and pts[c2] lie strictly in different sectors around P = pts[w] cut
 * by the rays to pts[r1] and pts[r2] (false if a point's direction is within ANGLE_MARGIN of a
 * ray's or of its opposite, or the two rays nearly coincide: sides are then rounding noise).
 */
function sectorsDiffer(pts: Float64Array, w: number, r1: number, r2: number, c1: number, c2: number): boolean {
  const px = pts[2 * w], py = pts[2 * w + 1];
  const vx = (i: number): number => pts[2 * i] - px, vy = (i: number): number => pts[2 * i + 1] - py;
  const cr = (i: number, j: number): number => vx(i) * vy(j) - vy(i) * vx(j);
  // a direction within ANGLE_MARGIN of another (or of its opposite) makes the sides a matter of rounding
  const near = (i: number, j: number): boolean => !(Math.abs(cr(i, j)) > ANGLE_MARGIN * Math.hypot(vx(i), vy(i)) * Math.hypot(vx(j), vy(j)));
  if (near(r1, c1) || near(r1, c2) || near(r2, c1) || near(r2, c2) || (near(r1, r2) && vx(r1) * vx(r2) + vy(r1) * vy(r2) > 0)) return false;
  const turn = cr(r1, r2);
  // inside the counter-clockwise sweep from ray r1 to ray r2
  const inside = (q: number): boolean =>
    turn > 0 ? cr(r1, q) > 0 && cr(q, r2) > 0 : !(cr(r2, q) > 0 && cr(q, r1) > 0);
  return inside(c1) !== inside(c2);
}
