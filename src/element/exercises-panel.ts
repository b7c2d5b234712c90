import type { Vec2 } from "../core/index";
import { h } from "../dom/elements";
import { CHALLENGE_TARGET } from "../model/challenges";
import { presetById } from "../model/presets";
import { ChallengesSection } from "./exercises/challenges-section";
import { FilesSection } from "./exercises/files-section";
import { IntervalSection } from "./exercises/interval-section";
import { LimitsSection } from "./exercises/limits-section";
import { PresetsSection } from "./exercises/presets-section";
import type { ExerciseSection } from "./exercises/section";
import { ShortestSection } from "./exercises/shortest-section";
import { SixPointsSection } from "./exercises/six-points-section";
import type { PanelHost } from "./panel-host";
import { followOutOfView } from "./out-of-view";

/**
 * The Exercises side panel: presets, the notes' exercises 1, 3 and 5, motion limits, the
 * challenges and file export/import, each a sub-section (see ./exercises/). Holds no state of
 * its own beyond what is shown; every change is a commit through the host.
 */
export class ExercisesPanel {
  readonly root = h("section", { class: "panel exercises", "aria-label": "Exercises" });
  /** Exercise 5's key readouts, for the side column to place beside the canvas (see ShortestSection). */
  readonly strip: HTMLElement;
  #sections: ExerciseSection[] | null = null;
  readonly #shortest: ShortestSection;

  constructor(private readonly host: PanelHost) {
    this.#shortest = new ShortestSection(host);
    this.strip = this.#shortest.strip;
  }

  /** The points the started challenges ask for, drawn on the canvas (restored ones too, before the section is built). */
  targets(): Vec2[] {
    return this.#challenges?.targets() ?? (this.host.progress?.started("target") ? [CHALLENGE_TARGET] : []);
  }

  #challenges: ChallengesSection | null = null;

  /** Whether the sections exist yet (they are built at the first update). */
  get built(): boolean {
    return this.#sections !== null;
  }

  /**
   * Cheap when nothing changed: each section recomputes only what its inputs changed. The
   * sections are built at the first update, when the Exercises section first opens (or a test's
   * flush(); see SidePanels), so the panel's few hundred elements cost nothing until wanted.
   * During a gesture the sections out of view wait (unless `full`).
   */
  update(full = false): void {
    if (this.#sections === null) {
      const host = this.host;
      const challenges = (this.#challenges = new ChallengesSection(host));
      // A preset or an imported file is not the student's work: started challenges start over from it.
      const given: PanelHost = { ...host, commit: (next, kind) => (host.commit(next, kind), challenges.rebase()) };
      this.#sections = [
        // exercise 5's preset turns its comparison on (a0 free), any other preset off
        new PresetsSection(given, (id) => (id === "exercise-5" ? this.#shortest.setTarget("a0", presetById(id)!.description) : this.#shortest.setTarget(null))),
        new SixPointsSection(host),
        new IntervalSection(host),
        this.#shortest,
        new LimitsSection(host),
        challenges,
        new FilesSection(given),
      ];
      this.root.append(...this.#sections.map((s) => s.root));
      // a waiting section that scrolls into view catches up
      followOutOfView(this.#sections.filter((s) => s !== challenges).map((s) => s.root), this.#offScreen, (t) => {
        for (const s of this.#stale) if (s.root === t) this.#stale.delete(s), s.update();
      });
    }
    // During a gesture a section scrolled out of view waits (the challenges are judged as the
    // curve moves, so they never do); it catches up when it scrolls into view or the gesture ends
    // (`full`: a flush() brings every section up to date).
    const live = !full && this.host.live();
    for (const s of this.#sections) live && this.#offScreen.has(s.root) ? this.#stale.add(s) : (this.#stale.delete(s), s.update());
  }

  /** Sections scrolled out of view (by the page or the side column), and those left waiting. */
  readonly #offScreen = new Set<Element>();
  readonly #stale = new Set<ExerciseSection>();
}
