import type { CubicHermiteSpline, QuinticSpline } from "../core/index";
import type { AppState, HandleId } from "../model/state";
import type { CommitKind } from "../model/commit";
import type { Palette } from "../view/palette";
import type { ChallengeProgress } from "./challenge-progress";


/** What a panel may read from and ask of the applet; panels never hold state of their own. */
export interface PanelHost {
  state(): AppState;
  spline(): QuinticSpline;
  /** The curve as a function of the applet's time t: exercise 3's interval applied (knots at t0, t1), else spline(). */
  timeSpline(): QuinticSpline;
  /** The cubic comparison of spline() (same p, v; built once per knots, as the stage draws it). */
  cubic(): CubicHermiteSpline;
  commit(next: AppState, kind: CommitKind): void;
  palette(): Palette;
  readonly(): boolean;
  /** Whether a handle is locked (the `locked` attribute): it cannot be moved, not even by typing. */
  isLocked(id: HandleId): boolean;
  /** Whether a drag, scrub or playback is in progress (costly readouts wait for its end). */
  live(): boolean;
  /** Challenge progress as the applet's memory keeps it (absent: not kept). */
  progress?: ChallengeProgress;
}
