import type { QuinticSpline } from "../core/index";
import { setCursor } from "../model/commands";
import { fromAppTime, toAppTime } from "../model/interval-time";
import type { AppState } from "../model/state";
import { spokenNumber } from "../view/describe-text";
import { curveFacts, knownFacts } from "./curve-facts";
import type { PanelHost } from "./panel-host";
import { readerPref, setReaderPref } from "./reader-pref";

/** localStorage key of "speak speed and curvature on the t slider" (a reader's preference, for every applet). */
const SPEAK_MOTION_KEY = "qh-speak-motion";

/** Whether the t slider also speaks |c′(t)| and κ(t): a reader's preference, for every applet, remembered where storage allows (read when first asked, not at load). */
let speakMotion: boolean | null = null;

/** Whether the t slider speaks the speed and curvature too. */
export function speaksMotion(): boolean {
  return (speakMotion ??= readerPref(SPEAK_MOTION_KEY));
}

/** Sets (and remembers) whether the t slider speaks the speed and curvature too. */
export function setSpeaksMotion(on: boolean): void {
  speakMotion = on;
  setReaderPref(SPEAK_MOTION_KEY, on);
}

/**
 * What the t slider says (its aria-valuetext): `t` as shown, then c(t), the named point the
 * cursor is on (once the description is known) and, if the reader asked, the speed and the
 * curvature there. Cheap (a point, a derivative): called every frame the slider follows.
 */
export function spokenCursor(t: string, state: AppState, spline: QuinticSpline, timed: QuinticSpline): string {
  const [x, y] = spline.point(state.t);
  let out = `${t}: c(t) = (${spokenNumber(x, 3)}, ${spokenNumber(y, 3)})`;
  const at = toAppTime(state, state.t);
  const named = knownFacts(timed)?.named.find((p) => Math.abs(p.t - at) <= 1e-9 * Math.max(1, Math.abs(timed.end - timed.start)));
  if (named) out += `, ${named.name}`;
  if (speaksMotion()) {
    const [dx, dy] = timed.derivative(at, 1);
    const k = timed.curvature(at);
    out += `, speed ${spokenNumber(Math.hypot(dx, dy), 3)}, curvature ${Number.isFinite(k) ? spokenNumber(k, 3) : "undefined (stopped)"}`;
  }
  return out;
}

/**
 * PageDown / PageUp on the t slider: the cursor jumps to the next / previous named point (the
 * ends, knots, extremes, turning points, inflections, cusps, crossing; see namedPoints) instead
 * of a tenth of the range. Home and End (the ends) are the slider's own.
 */
export function exploreKeys(slider: HTMLInputElement, host: PanelHost): void {
  slider.addEventListener("keydown", (ev) => {
    if ((ev.key !== "PageDown" && ev.key !== "PageUp") || ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const s = host.state();
    const timed = host.timeSpline();
    const facts = curveFacts(timed, s.mode);
    if (!facts) return;
    ev.preventDefault();
    const now = toAppTime(s, s.t);
    const eps = 1e-9 * Math.max(1, Math.abs(timed.end - timed.start));
    const next = ev.key === "PageDown" ? facts.named.find((p) => p.t > now + eps) : [...facts.named].reverse().find((p) => p.t < now - eps);
    if (next) host.commit(setCursor(s, fromAppTime(s, next.t)), "change");
  });
}
