/**
 * Colours for one theme. One hue per role, shared by handle, arrow, basis function and toggle:
 * position (p0, p1; H0, H5), velocity (v0, v1; H1, H4), acceleration (a0, a1; H2, H3).
 * Role hues follow Okabe & Ito's colour-blind-safe set (blue, vermillion, bluish green),
 * darkened/lightened so text in them is ≥ 4.5:1 on the background (tests/unit/view/palette.test.ts).
 */
export interface Palette {
  background: string;
  grid: string;
  gridMajor: string;
  axis: string;
  text: string;
  textMuted: string;
  curve: string;
  cubic: string;
  /** The septic (degree 7, C³) comparison curve. */
  septic: string;
  position: string;
  velocity: string;
  acceleration: string;
  cursor: string;
  focus: string;
  warning: string;
}

/** Light theme (white background). */
export const lightPalette: Readonly<Palette> = Object.freeze({
  background: "#ffffff",
  grid: "#eef1f4",
  gridMajor: "#d5dbe1",
  axis: "#7d8590",
  text: "#1f2328",
  textMuted: "#59636e",
  curve: "#1f2328",
  cubic: "#6e7781",
  septic: "#1f6f8b",
  position: "#0b63b6",
  velocity: "#b84a00",
  acceleration: "#00775a",
  cursor: "#b3267a",
  focus: "#6e3fd1",
  warning: "#8a5a00",
});

/** Dark theme (near-black background). */
export const darkPalette: Readonly<Palette> = Object.freeze({
  background: "#0d1117",
  grid: "#171c23",
  gridMajor: "#2a313a",
  axis: "#6e7681",
  text: "#e6edf3",
  textMuted: "#9aa4ae",
  curve: "#e6edf3",
  cubic: "#9aa4ae",
  septic: "#5cc8e6",
  position: "#58a6ff",
  velocity: "#ff8c4a",
  acceleration: "#2fc79b",
  cursor: "#f778ba",
  focus: "#c8a6ff",
  warning: "#e3b341",
});

/** The user's system colours (CSS system colours as the browser resolves them) in forced-colours mode. */
export interface SystemColors {
  canvas: string;
  canvasText: string;
  grayText: string;
  highlight: string;
  linkText: string;
  activeText: string;
}

/**
 * The palette in forced-colours mode (Windows High Contrast and the like): only the user's
 * colours, which they chose to contrast with Canvas. Curve, text and accelerations in
 * CanvasText, positions, the cursor and focus in Highlight, velocities in LinkText (the shapes
 * tell the roles apart), the axes in GrayText, no grid (in a high-contrast theme it outshouts the curve).
 */
export function forcedPalette(c: SystemColors): Palette {
  return {
    background: c.canvas,
    grid: c.canvas,
    gridMajor: c.canvas,
    axis: c.grayText,
    text: c.canvasText,
    textMuted: c.canvasText,
    curve: c.canvasText,
    cubic: c.grayText,
    septic: c.grayText, // told from the cubic by its dash-dot line, as in the legend
    position: c.highlight,
    velocity: c.linkText,
    acceleration: c.canvasText,
    cursor: c.highlight,
    focus: c.highlight,
    warning: c.activeText,
  };
}

/** A handle role: position, velocity or acceleration. */
export type Role = "p" | "v" | "a";

/** The colour of a role in palette `p`. */
export function roleColor(p: Palette, kind: Role): string {
  return kind === "p" ? p.position : kind === "v" ? p.velocity : p.acceleration;
}

/** The role of quintic basis function H_i (notes' order p0, v0, a0, a1, v1, p1): H0,H5 → p; H1,H4 → v; H2,H3 → a. */
export function basisRole(i: number): Role {
  return i === 0 || i === 5 ? "p" : i === 1 || i === 4 ? "v" : "a";
}

/** The role of cubic basis function H_i³ (order p0, v0, v1, p1): H0,H3 → p; H1,H2 → v. */
export function cubicBasisRole(i: number): Role {
  return i === 0 || i === 3 ? "p" : "v";
}
