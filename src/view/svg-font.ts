import { escapeXml, svgNumber } from "./svg-text";

/** The parts of a CSS font shorthand an SVG text element takes as attributes. */
export interface SvgFont {
  /** Font size in CSS px (> 0). */
  size: number;
  family: string;
  /** "bold", "600", … or "" for normal. */
  weight: string;
}

const FONT = /^\s*((?:(?:normal|italic|oblique|small-caps|bold|bolder|lighter|[1-9]00)\s+)*)(\d*\.?\d+)px(?:\s*\/\s*\S+)?\s+(.+?)\s*$/;

/**
 * Parses a canvas font ("600 12.5px system-ui, sans-serif"); px sizes only, else 10px sans-serif
 * (the canvas default). Style and variant words are read past, not kept (the view draws upright text only).
 */
export function parseFont(font: string): SvgFont {
  const m = FONT.exec(font);
  if (!m || !(Number(m[2]) > 0)) return { size: 10, family: "sans-serif", weight: "" };
  const words = m[1].trim().split(/\s+/);
  const weight = words.find((w) => /^(bold|bolder|lighter|[1-9]00)$/.test(w)) ?? "";
  return { size: Number(m[2]), family: m[3], weight: weight === "400" ? "" : weight };
}

/** The font as SVG attributes (leading space; no font-family when it is `inherited`), every value escaped and the size through svgNumber. */
export function fontAttributes(f: SvgFont, inherited = ""): string {
  let out = ` font-size="${svgNumber(f.size)}"`;
  if (f.family !== inherited) out += ` font-family="${escapeXml(f.family)}"`;
  if (f.weight) out += ` font-weight="${escapeXml(f.weight)}"`;
  return out;
}

/** An approximate advance width (px) of `text` in font `f`: 0.6 em per character (no font metrics outside a browser). */
export function approximateTextWidth(text: string, f: SvgFont): number {
  return 0.6 * f.size * [...text].length;
}
