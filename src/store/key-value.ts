/**
 * The part of the Web Storage API saved work needs (localStorage, or a Map in a test). `length`
 * and `key(i)` (optional) let a store be listed, to find copies a full store left unlisted.
 */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
  readonly length?: number;
  key?(index: number): string | null;
}

/** The page's localStorage, or null where reading it throws (blocked) or it is missing. */
export function localStore(): KeyValueStore | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

/** Every key of `store` that starts with `prefix` (none when the store can't be listed or throws). */
export function keysWithPrefix(store: KeyValueStore | null, prefix: string): string[] {
  const keys: string[] = [];
  try {
    const n = store?.length ?? 0;
    for (let i = 0; i < n; i++) {
      const k = store!.key?.(i) ?? null;
      if (k !== null && k.startsWith(prefix)) keys.push(k);
    }
  } catch {
    return [];
  }
  return keys;
}
