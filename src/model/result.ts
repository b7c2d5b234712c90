/** The outcome of a parse or a validated command: a value, or an error message naming the field. */
export type Result<T> = { ok: true; value: T } | { ok: false; error: string };

/** A successful result. */
export function ok<T>(value: T): Result<T> {
  return { ok: true, value };
}

/** A failed result with a message for the user (field path first, then what was expected). */
export function err<T = never>(error: string): Result<T> {
  return { ok: false, error };
}

/** The result's value transformed by `f`; errors pass through unchanged. */
export function mapResult<T, U>(r: Result<T>, f: (value: T) => U): Result<U> {
  return r.ok ? ok(f(r.value)) : r;
}

/** The error message prefixed with `context: ` (for nesting a parser inside another). */
export function withContext<T>(r: Result<T>, context: string): Result<T> {
  return r.ok ? r : err(`${context}: ${r.error}`);
}
