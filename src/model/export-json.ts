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

/**
 * The first syntax error of `text` as JSON (RFC 8259), or null if it is valid JSON. A small
 * iterative scanner (no recursion, so deep nesting is safe), independent of the engine's
 * JSON.parse messages, which differ between browsers. Line and column count from 1.
 */
export function jsonSyntaxError(text: string): JsonSyntaxError | null {
  let i = 0;
  const n = text.length;
  const fail = (message: string): JsonSyntaxError => {
    let line = 1, col = 1;
    for (let j = 0; j < i && j < n; j++) {
      if (text.charCodeAt(j) === 10) { line++; col = 1; } else col++;
    }
    const found = i >= n ? "end of text" : `${JSON.stringify(text[i])}`;
    return { offset: i, line, column: col, message: `${message}, found ${found}` };
  };
  const ws = (): void => {
    while (i < n) {
      const c = text.charCodeAt(i);
      if (c === 32 || c === 9 || c === 10 || c === 13) i++;
      else break;
    }
  };
  const literal = (word: string): boolean => {
    if (text.startsWith(word, i)) { i += word.length; return true; }
    return false;
  };
  const digits = (): boolean => {
    const s = i;
    while (i < n && text.charCodeAt(i) >= 48 && text.charCodeAt(i) <= 57) i++;
    return i > s;
  };
  /** Scans one scalar, or returns "open" after an opening bracket; an error object on failure. */
  const scalar = (): JsonSyntaxError | "open" | null => {
    const c = text[i];
    if (c === "{" || c === "[") return "open";
    if (c === '"') {
      i++;
      while (i < n) {
        const d = text.charCodeAt(i);
        if (d === 34) { i++; return null; }
        if (d < 32) return fail("control character in a string");
        if (d === 92) {
          i++;
          const e = text[i];
          if (e === "u") {
            if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 1, i + 5))) return fail("expected four hex digits after \\u");
            i += 5;
          } else if (e !== undefined && '"\\/bfnrt'.includes(e)) i++;
          else return fail("invalid escape in a string");
        } else i++;
      }
      return fail("unterminated string");
    }
    if (c === "-" || (c !== undefined && c >= "0" && c <= "9")) {
      if (c === "-") i++;
      if (text[i] === "0") i++;
      else if (!digits()) return fail("expected a digit");
      if (text[i] === ".") { i++; if (!digits()) return fail("expected a digit after the decimal point"); }
      if (text[i] === "e" || text[i] === "E") {
        i++;
        if (text[i] === "+" || text[i] === "-") i++;
        if (!digits()) return fail("expected a digit in the exponent");
      }
      return null;
    }
    if (literal("true") || literal("false") || literal("null")) return null;
    return fail("expected a value");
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
