import { parseState, serializeState } from "./parse-state";
import { err, type Result } from "./result";
import type { AppState } from "./state";

/** Longest hash decodeHash will read (a full 1000-knot chain needs well under this). */
export const MAX_HASH_LENGTH = 4_000_000;

/**
 * The state as URL-hash text (without the leading '#'): percent-encoded JSON. Numbers are written
 * by JSON.stringify, i.e. the shortest text that reads back to the same double, so
 * decodeHash(encodeHash(s)) equals s exactly.
 */
export function encodeHash(state: AppState): string {
  return encodeURIComponent(JSON.stringify(serializeState(state)));
}

/**
 * Reads a URL hash (with or without the leading '#') written by encodeHash, or hand-written JSON,
 * percent-encoded or not. Errors: "hash: empty", bad percent-encoding, bad JSON, or parseState's
 * message for an invalid state. Never throws.
 */
export function decodeHash(hash: string): Result<AppState> {
  const body = hash.startsWith("#") ? hash.slice(1) : hash;
  if (body.trim() === "") return err("hash: empty");
  if (body.length > MAX_HASH_LENGTH) return err(`hash: too long (${body.length} characters, at most ${MAX_HASH_LENGTH})`);
  let text: string;
  try {
    text = decodeURIComponent(body);
  } catch {
    return err("hash: bad percent-encoding (a '%' not followed by two hex digits of valid UTF-8)");
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    return err(`hash: not valid JSON (${e instanceof Error ? e.message : String(e)})`);
  }
  return parseState(json);
}
