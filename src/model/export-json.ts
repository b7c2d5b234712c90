import { parseState, serializeState } from "./parse-state";
import { err, type Result } from "./result";
import type { AppState } from "./state";

/** Largest text importJson reads, in UTF-16 code units (≈ bytes for JSON): 5 MB. */
export const MAX_IMPORT_LENGTH = 5_000_000;

/** The state as a pretty-printed JSON document (serializeState, two-space indent, final newline); importJson reads it back exactly. */
export function exportJson(state: AppState): string {
  return `${JSON.stringify(serializeState(state), null, 2)}\n`;
}

/** Where JSON text first goes wrong: offset and what was expected. */
export interface JsonSyntaxError {
  offset: number;
  line: number;
  column: number;
  message: string;
}

// The scanner's tokens (sticky: each matches exactly at its lastIndex).
const SPACE = /[ \t\n\r]*/y;
/** A string up to its closing quote or to what ends it wrongly (a control character, a bad escape, the end). */
const STRING_START = /"(?:[^"\\\u0000-\u001f]|\\(?:["\\/bfnrt]|u[0-9a-fA-F]{4}))*/y;
const DIGIT = /^[0-9]$/;
const MINUS = /-/y;
const INTEGER = /0|[0-9]+/y;
const POINT = /\./y;
const EXPONENT = /[eE][+-]?/y;
const DIGITS = /[0-9]+/y;
const LITERAL = /true|false|null/y;

/**
 * The first syntax error of `text` as JSON (RFC 8259), or null if it is valid JSON. A small
 * iterative scanner (no recursion, so deep nesting is safe), independent of the engine's
 * JSON.parse messages, which differ between browsers. Line and column count from 1.
 */
export function jsonSyntaxError(text: string): JsonSyntaxError | null {
  let i = 0;
  const n = text.length;
  const fail = (message: string): JsonSyntaxError => {
    const lines = text.slice(0, i).split("\n");
    const found = i >= n ? "end of text" : `${JSON.stringify(text[i])}`;
    return { offset: i, line: lines.length, column: lines[lines.length - 1].length + 1, message: `${message}, found ${found}` };
  };
  /** Whether `re` (sticky) matches at i; if so, i moves past the match. */
  const eat = (re: RegExp): boolean => {
    re.lastIndex = i;
    if (!re.test(text)) return false;
    i = re.lastIndex;
    return true;
  };
  const ws = (): void => void eat(SPACE);
  /** Scans one scalar, or returns "open" at an opening bracket; an error object on failure. */
  const scalar = (): JsonSyntaxError | "open" | null => {
    const c = text[i];
    if (c === "{" || c === "[") return "open";
    if (eat(STRING_START)) {
      // stopped at the closing quote, or at what is wrong: the end, a control character or a bad escape
      if (text[i] === '"') { i++; return null; }
      if (i >= n) return fail("unterminated string");
      if (text.charCodeAt(i) < 32) return fail("control character in a string");
      i++; // past the backslash
      return fail(text[i] === "u" ? "expected four hex digits after \\u" : "invalid escape in a string");
    }
    if (c === "-" || DIGIT.test(c ?? "")) {
      eat(MINUS);
      if (!eat(INTEGER)) return fail("expected a digit");
      if (eat(POINT) && !eat(DIGITS)) return fail("expected a digit after the decimal point");
      if (eat(EXPONENT) && !eat(DIGITS)) return fail("expected a digit in the exponent");
      return null;
    }
    return eat(LITERAL) ? null : fail("expected a value");
  };
  /** A property name and its colon, at i; an error, or null when read. */
  const propertyName = (): JsonSyntaxError | null => {
    if (text[i] !== '"') return fail("expected a property name in double quotes");
    const k = scalar();
    if (k !== null) return k as JsonSyntaxError;
    ws();
    if (text[i] !== ":") return fail("expected ':' after the property name");
    i++;
    return null;
  };
  const stack: string[] = []; // "{" or "["
  ws();
  for (;;) {
    // expecting a value
    const r = scalar();
    if (r !== null && r !== "open") return r;
    if (r === "open") {
      const open = text[i++];
      ws();
      const close = open === "{" ? "}" : "]";
      if (text[i] === close) {
        i++;
      } else {
        stack.push(open);
        if (open === "{") {
          const bad = propertyName();
          if (bad) return bad;
        }
        ws();
        continue;
      }
    }
    // after a value: close containers or take the next item
    for (;;) {
      ws();
      const top = stack[stack.length - 1];
      if (top === undefined) {
        return i < n ? fail("unexpected text after the JSON value") : null;
      }
      const close = top === "{" ? "}" : "]";
      if (text[i] === close) { i++; stack.pop(); continue; }
      if (text[i] !== ",") return fail(`expected ',' or '${close}'`);
      i++;
      ws();
      if (top === "{") {
        const bad = propertyName();
        if (bad) return bad;
        ws();
      }
      break;
    }
  }
}

/**
 * Reads a file written by exportJson (or any JSON state): at most MAX_IMPORT_LENGTH characters, a
 * leading byte-order mark ignored. Errors: `import: empty file`, `import: file too large …`,
 * `import: not valid JSON at line L, column C (offset N): expected …`, or parseState's message
 * (field path first). Never throws.
 */
export function importJson(text: string): Result<AppState> {
  if (typeof text !== "string") return err("import: expected text");
  if (text.length > MAX_IMPORT_LENGTH) {
    return err(`import: file too large (${text.length} characters, at most ${MAX_IMPORT_LENGTH})`);
  }
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  if (body.trim() === "") return err("import: empty file");
  let json: unknown;
  try {
    json = JSON.parse(body);
  } catch (e) {
    const s = jsonSyntaxError(body);
    if (s !== null) return err(`import: not valid JSON at line ${s.line}, column ${s.column} (offset ${s.offset}): ${s.message}`);
    return err(`import: not valid JSON (${e instanceof Error ? e.message : String(e)})`);
  }
  return parseState(json);
}
