/** SVG numbers are clamped to this magnitude (px), so far-away data stay drawable. */
const MAX_SVG_PX = 1e7;

/** A number for SVG: finite (non-finite → 0), clamped to ±1e7, at most 2 decimals, no exponent, no "-0". */
export function svgNumber(x: number): string {
  if (!Number.isFinite(x)) return "0";
  const c = Math.max(-MAX_SVG_PX, Math.min(MAX_SVG_PX, x));
  const r = Math.round(c * 100) / 100;
  return r === 0 ? "0" : String(r);
}

/** Text escaped for SVG/XML content and attribute values: & < > " '. */
export function escapeXml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => (c === "&" ? "&amp;" : c === "<" ? "&lt;" : c === ">" ? "&gt;" : c === '"' ? "&quot;" : "&#39;"));
}
