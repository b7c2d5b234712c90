/**
 * Challenge progress as kept in a saved copy: the started challenges (by id), each with `own`:
 * whether the curve as saved counts for it (the reader changed it since Start, or it already met
 * the challenge at Start) — so a reload shows the same ticks and the same count.
 */
export type ChallengeMarks = Record<string, { own: boolean }>;

/** What the challenges section gives the relay once it is built. */
export interface ChallengeSource {
  /** The marks now. */
  read(): ChallengeMarks;
  /** Shows `marks` (a restored copy, or none): started challenges as saved, the others not started. */
  apply(marks: ChallengeMarks): void;
  /** The curve was replaced for the reader (Reset): started challenges start over from it. */
  rebase(): void;
}

/** Reads saved marks: only `{ id: { own: boolean } }` entries survive. */
export function readMarks(raw: unknown): ChallengeMarks {
  const marks: ChallengeMarks = {};
  if (typeof raw !== "object" || raw === null) return marks;
  for (const [id, m] of Object.entries(raw)) {
    if (typeof m === "object" && m !== null && typeof (m as { own?: unknown }).own === "boolean") marks[id] = { own: (m as { own: boolean }).own };
  }
  return marks;
}

/**
 * Relays challenge progress between the applet's memory (which saves and restores it) and the
 * challenges section, which is built only when the Exercises first open: until then the restored
 * marks wait here and are what is saved. `changed` asks the memory to save (Start is no edit).
 */
export class ChallengeProgress {
  #waiting: ChallengeMarks = {};
  #source: ChallengeSource | null = null;

  constructor(readonly changed: () => void) {}

  /** The marks to save. */
  marks(): ChallengeMarks {
    return this.#source?.read() ?? this.#waiting;
  }

  /** Whether a challenge is started (for the canvas's target before the section exists). */
  started(id: string): boolean {
    return id in this.marks();
  }

  /** Shows saved marks (a restore). */
  restore(marks: ChallengeMarks): void {
    this.#waiting = marks;
    this.#source?.apply(marks);
  }

  /** The curve was replaced for the reader: started challenges start over from it. */
  rebase(): void {
    if (this.#source) return this.#source.rebase();
    this.#waiting = Object.fromEntries(Object.keys(this.#waiting).map((id) => [id, { own: false }]));
  }

  /** The section, once built, takes over; it shows the marks waiting here. */
  attach(source: ChallengeSource): void {
    this.#source = source;
    source.apply(this.#waiting);
  }
}
