import { describe, expect, it } from "vitest";
import { basisRole, cubicBasisRole, darkPalette, forcedPalette, lightPalette, roleColor, type Palette } from "../../../src/view/palette";

/** WCAG 2 relative luminance of #rrggbb. */
function luminance(hex: string): number {
  const c = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  const lin = c.map((v) => (v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4)));
  return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
}
function contrast(a: string, b: string): number {
  const [l1, l2] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (l1 + 0.05) / (l2 + 0.05);
}

describe.each([
  ["light", lightPalette],
  ["dark", darkPalette],
] as [string, Palette][])("%s palette", (_name, p) => {
  it("has text (and role-coloured labels) at ≥ 4.5:1 on the background", () => {
    for (const c of [p.text, p.textMuted, p.position, p.velocity, p.acceleration, p.cursor, p.curve, p.warning]) {
      expect(contrast(c, p.background)).toBeGreaterThanOrEqual(4.5);
    }
  });
  it("has graphics (axis, cubic, focus ring) at ≥ 3:1", () => {
    for (const c of [p.axis, p.cubic, p.septic, p.focus]) expect(contrast(c, p.background)).toBeGreaterThanOrEqual(3);
  });
  it("uses #rrggbb colours and distinct role hues", () => {
    for (const c of Object.values(p)) expect(c).toMatch(/^#[0-9a-f]{6}$/);
    expect(new Set([p.position, p.velocity, p.acceleration]).size).toBe(3);
  });
});

describe("roles", () => {
  it("maps H0,H5 → p, H1,H4 → v, H2,H3 → a, and cubic H0,H3 → p, H1,H2 → v", () => {
    expect([0, 1, 2, 3, 4, 5].map(basisRole)).toEqual(["p", "v", "a", "a", "v", "p"]);
    expect([0, 1, 2, 3].map(cubicBasisRole)).toEqual(["p", "v", "v", "p"]);
    expect(roleColor(lightPalette, "v")).toBe(lightPalette.velocity);
    expect(roleColor(darkPalette, "a")).toBe(darkPalette.acceleration);
    expect(roleColor(darkPalette, "p")).toBe(darkPalette.position);
  });
});

describe("forced colours", () => {
  it("uses only the user's system colours: Canvas behind, CanvasText for curve and text, Highlight for positions and focus, LinkText for velocities", () => {
    const sys = { canvas: "#000001", canvasText: "#fffff2", grayText: "#333333", highlight: "#00ffff", linkText: "#ffff00", activeText: "#ff00ff" };
    const p = forcedPalette(sys);
    expect(p.background).toBe(sys.canvas);
    expect([p.curve, p.text, p.textMuted, p.acceleration]).toEqual(Array(4).fill(sys.canvasText));
    expect([p.position, p.cursor, p.focus]).toEqual(Array(3).fill(sys.highlight));
    expect(p.velocity).toBe(sys.linkText);
    expect(p.warning).toBe(sys.activeText);
    for (const c of Object.values(p)) expect(Object.values(sys)).toContain(c);
  });
});
