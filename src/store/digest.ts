/**
 * A 64-bit digest of `text` as 16 hex digits (two 32-bit FNV-1a-style hashes): a short, stable
 * name for a long string (a frame's URL, an applet's attributes). Not cryptographic.
 */
export function digest(text: string): string {
  let a = 0x811c9dc5, b = 0x01000193 ^ 0x5bd1e995;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    a = Math.imul(a ^ c, 0x01000193);
    b = Math.imul(b ^ c, 0x5bd1e995) ^ (b >>> 15);
  }
  return `${(a >>> 0).toString(16).padStart(8, "0")}${(b >>> 0).toString(16).padStart(8, "0")}`;
}
