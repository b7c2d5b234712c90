// The landscape's shading: each pixel's band colour from the bilinear length, checked against
// the definition written out channel by channel (independently of the table the code uses).
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { BANDS, shadeLengths } from "../../../src/view/draw-length-map";
import { lightPalette as LIGHT } from "../../../src/view/palette";

/** The shading by its definition: per pixel and channel, as the doc comment of shadeLengths says. */
function reference(values: number[], n: number, w: number, h: number): Uint8ClampedArray {
  const finite = values.filter(Number.isFinite);
  const lo = Math.min(...finite), hi = Math.max(...finite), span = hi > lo ? hi - lo : 1;
  const hex = (s: string) => [1, 3, 5].map((i) => parseInt(s.slice(i, i + 2), 16));
  const low = hex(LIGHT.position), high = hex(LIGHT.background);
  const out = new Uint8ClampedArray(4 * w * h);
  for (let py = 0; py < h; py++) {
    for (let px = 0; px < w; px++) {
      const gy = (1 - (py + 0.5) / h) * (n - 1), gx = ((px + 0.5) / w) * (n - 1);
      const j = Math.min(n - 2, Math.floor(gy)), i = Math.min(n - 2, Math.floor(gx));
      const fy = gy - j, fx = gx - i;
      const v = (1 - fy) * ((1 - fx) * values[j * n + i] + fx * values[j * n + i + 1]) + fy * ((1 - fx) * values[(j + 1) * n + i] + fx * values[(j + 1) * n + i + 1]);
      const level = Number.isFinite(v) ? Math.min(1, Math.floor(Math.sqrt(Math.max(0, (v - lo) / span)) * BANDS) / (BANDS - 1)) : 1;
      for (let ch = 0; ch < 3; ch++) out[4 * (py * w + px) + ch] = low[ch] + (high[ch] - low[ch]) * (0.15 + 0.85 * level);
      out[4 * (py * w + px) + 3] = 255;
    }
  }
  return out;
}

describe("shadeLengths", () => {
  it("gives every pixel its band's colour, byte for byte as the definition", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 6 }),
        fc.integer({ min: 1, max: 17 }),
        fc.integer({ min: 1, max: 17 }),
        fc.array(fc.oneof({ weight: 9, arbitrary: fc.double({ min: 0, max: 100, noNaN: true }) }, { weight: 1, arbitrary: fc.constant(Infinity) }), { minLength: 36, maxLength: 36 }),
        (n, w, h, pool) => {
          const values = pool.slice(0, n * n);
          if (!values.some(Number.isFinite)) values[0] = 1;
          expect([...shadeLengths(values, n, w, h, LIGHT)]).toEqual([...reference(values, n, w, h)]);
        },
      ),
    );
  });

  it("shades a flat map evenly and opaquely (no pixel left black or clear by rounding)", () => {
    const flat = new Array(9).fill(123.456);
    const px = shadeLengths(flat, 3, 40, 40, LIGHT);
    const first = [...px.slice(0, 4)];
    expect(first[3]).toBe(255);
    for (let k = 0; k < px.length; k += 4) expect([...px.slice(k, k + 4)]).toEqual(first);
  });
});
