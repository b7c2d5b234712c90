import type { KeyValueStore } from "../../../src/embed/work-store";

/** A Map-backed KeyValueStore; `quota` (total characters of keys and values) makes setItem throw like a full localStorage. */
export class MemoryStore implements KeyValueStore {
  readonly data = new Map<string, string>();
  constructor(private readonly quota = Infinity) {}
  getItem(key: string): string | null {
    return this.data.get(key) ?? null;
  }
  setItem(key: string, value: string): void {
    let used = key.length + value.length;
    for (const [k, v] of this.data) if (k !== key) used += k.length + v.length;
    if (used > this.quota) throw Object.assign(new Error("quota exceeded"), { name: "QuotaExceededError" });
    this.data.set(key, value);
  }
  removeItem(key: string): void {
    this.data.delete(key);
  }
  get length(): number {
    return this.data.size;
  }
  key(index: number): string | null {
    return [...this.data.keys()][index] ?? null;
  }
}

/** A store whose every call throws (storage blocked, e.g. cookies disabled). */
export const blockedStore: KeyValueStore = {
  getItem: () => { throw new Error("SecurityError"); },
  setItem: () => { throw new Error("SecurityError"); },
  removeItem: () => { throw new Error("SecurityError"); },
};
